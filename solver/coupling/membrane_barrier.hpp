#pragma once
// Fluid–membrane barrier (not in the paper, which relies on the volume penalty; crossings are
// measured rather than trusted, crossing_tracker.hpp). Membrane vertices are as far apart as the
// fluid spacing and stretch by up to ~60 % in the funnel, so a fluid particle pushed by the
// pressure can slip between them. Each plasma / cytoplasm particle closer than r_b to its
// nearest membrane triangle feels E = ½ k_b (r_b − s)², s its distance to the triangle counted
// positive on its own side (plasma outside, cytoplasm inside); the opposite force goes to the
// triangle's vertices in the barycentric weights of the closest point, so momentum is conserved.
// The side is the pseudonormal's at the closest point (pseudonormals.hpp), not the closest
// triangle's face normal: next to a sharp edge or vertex the face normal can call a particle on
// its own side wrong (and push it through) or one on the wrong side right (and push it deeper).
#include <cstddef>
#include <cstdint>
#include <vector>

#include "solver/common/types.hpp"
#include "solver/membrane/mesh.hpp"
#include "solver/membrane/pseudonormals.hpp"
#include "solver/sph/fluid_solver.hpp"

namespace pcrit {

struct MembraneBarrierParams {
  double range_m = 0.0;            // r_b
  double stiffness_n_per_m = 0.0;  // k_b
};

class MembraneBarrier {
 public:
  // vertex_id[k]: SPH particle id of membrane vertex k.
  MembraneBarrier(const MembraneMesh& mesh, const std::vector<std::uint32_t>& vertex_id, std::size_t particle_ids);
  // Adds the barrier forces to fluid.particles().fx_ext etc. (membrane positions x_m unwrapped
  // in x). Uses the solver's current neighbour list. Returns the number of fluid particles
  // inside the range.
  std::size_t apply(const MembraneBarrierParams& params, const Vec3List& x_m, sph::FluidSolver& fluid);
  // Particle-steps where the closest face's normal would have given the other side (a face-normal barrier).
  long face_side_disagreements() const { return face_side_disagreements_; }

 private:
  std::vector<std::array<int, 3>> triangles_;
  std::vector<std::vector<int>> vertex_triangles_;
  std::vector<std::int32_t> vertex_of_id_;  // SPH id → membrane vertex (−1: not a vertex)
  std::vector<std::uint32_t> vertex_id_;
  Pseudonormals normals_;
  long face_side_disagreements_ = 0;
};

}  // namespace pcrit
