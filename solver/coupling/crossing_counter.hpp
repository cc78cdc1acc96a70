#pragma once
// Fluid particles on the wrong side of the membrane (cytoplasm outside, plasma inside): nothing
// in the paper's model stops a fluid particle from slipping between membrane particles, so
// crossings are measured, not trusted. A cytoplasm particle outside the cell's bounding box is
// outside; every particle inside it is judged by the exact winding number of the closed
// membrane (sum of solid angles / 4π, Van Oosterom & Strackee 1983).
#include <cstddef>
#include <cstdint>
#include <vector>

#include "solver/common/types.hpp"
#include "solver/geometry/funnel.hpp"
#include "solver/membrane/mesh.hpp"
#include "solver/sph/particles.hpp"

namespace pcrit {

// Winding number of the closed, outward-oriented mesh around p (≈ 1 inside, ≈ 0 outside).
double winding_number(const MembraneMesh& mesh, const Vec3List& x, const Vec3& p);

// One fluid particle on the wrong side, with where it sits: how far past the membrane (distance
// to the nearest triangle) and how far from the nearest wall (−sdf; side and z walls alike). One
// within the fluid–membrane barrier's range sits at the membrane and is pushed back (unless a wall
// holds it in the film between membrane and wall); one deeper has left or entered the cell.
struct Crossing {
  std::uint32_t id = 0;  // the particle's stable SPH id
  sph::Phase phase = sph::Phase::Plasma;
  Vec3 position_m = Vec3::Zero();  // at the periodic image nearest the cell
  double depth_m = 0;              // distance to the nearest membrane triangle
  double wall_gap_m = 0;           // distance to the nearest wall
};

// The plasma/cytoplasm particles on the wrong side. Membrane positions are unwrapped; fluid
// positions are taken at the periodic image (period funnel.length_m() in x) nearest the cell.
std::vector<Crossing> find_crossings(const MembraneMesh& mesh, const Vec3List& x, const sph::Particles& p,
                                     const Funnel& funnel);

// Their SPH ids, sorted (find_crossings without the geometry of each).
std::vector<std::uint32_t> wrong_side_ids(const MembraneMesh& mesh, const Vec3List& x, const sph::Particles& p,
                                          double length_m);

// Their number (find_crossings without the geometry of each).
std::size_t count_crossings(const MembraneMesh& mesh, const Vec3List& x, const sph::Particles& p, double length_m);

}  // namespace pcrit
