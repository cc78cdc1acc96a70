#pragma once
// The points of a .vtp file written by write_vtp (vtk_writer.hpp), or any VTK
// XML PolyData whose <Points> array is ASCII: a coupled run's membrane frame
// read back as a start shape.
#include <string>

#include "solver/common/types.hpp"

namespace pcrit {

// Throws InputError naming the file if it cannot be read or holds no ASCII
// point triples.
Vec3List read_vtp_points_m(const std::string& path);

}  // namespace pcrit
