#pragma once
// A scene: everything one forward-model run depends on. SI units; each part lives in
// the module that uses it, so the membrane never sees fluid constants and vice versa.
#include "solver/geometry/geometry_params.hpp"
#include "solver/membrane/membrane_params.hpp"
#include "solver/sph/fluid_params.hpp"

namespace pcrit {

struct Scene {
  GeometryParams geometry;
  MembraneParams membrane;
  FluidParams fluid;
  double d_over_r0 = 0.15;  // particle spacing d / R0 (fluid lattice and mesh edge length)
  double dp_pa = 6.0;       // pressure drop over one periodic unit, ΔP = ρ g L
  // The cell's mesh turned about its axis of symmetry (z) before the run [degrees]: the same cell
  // with its vertices elsewhere against the walls. A grid axis, so that a sweep averages ΔP_c over
  // the mesh's orientations (solver/critical/replicas.hpp).
  double cell_turn_deg = 0.0;

  double spacing_m() const { return d_over_r0 * membrane.shape.r0_m; }
};

}  // namespace pcrit
