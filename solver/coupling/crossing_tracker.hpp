#pragma once
// The wrong-side fluid particles at every fluid step (crossings counted at every step, not only at samples),
// exact, for 4 % of a fluid step at d = 0.15 R0, where the winding-number scan of crossing_counter
// costs 1.6 fluid steps (bench_coupling, docs/results.md).
//
// Why it is exact: a particle changes side only by passing through the membrane, and its distance
// s to the membrane changes over a step by at most its own displacement plus the largest vertex
// displacement (each point of the surface is a convex combination of its triangle's vertices). So
// only a particle within that bound D of the surface can have changed side since the last call; it
// has a vertex within D + L_max/√3 (every point of a triangle lies within L_max/√3 of a vertex),
// and is in that vertex's SPH neighbour list. Each such particle is judged again by the side of
// its closest surface point's angle-weighted pseudonormal (Bærentzen & Aanæs, IEEE TVCG 11, 243,
// 2005: the sign of (p − c)·n is exact for a closed mesh at the closest point c; pseudonormals.hpp),
// the closest point taken over the triangles around the vertices within r_v + L_max/√3 of it, r_v
// its nearest vertex's distance (every triangle as close as that vertex has such a vertex); where
// its neighbour list cannot vouch for all those vertices (r_v + L_max/√3 > cutoff) or it sits on
// the surface, by the winding number. Every other particle keeps its side.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "solver/common/types.hpp"
#include "solver/membrane/mesh.hpp"
#include "solver/membrane/pseudonormals.hpp"
#include "solver/sph/fluid_solver.hpp"

namespace pcrit {

class CrossingTracker {
 public:
  // vertex_id[k]: SPH particle id of membrane vertex k; particle_ids: number of SPH ids.
  CrossingTracker(const MembraneMesh& mesh, const std::vector<std::uint32_t>& vertex_id, std::size_t particle_ids);

  // Every particle judged afresh by the winding number (the state at the start, or after the
  // cell was moved by hand). x_m unwrapped; length_m the period in x.
  void reset(const Vec3List& x_m, const sph::Particles& p, double length_m);

  // The membrane at x_m now and the fluid's neighbour list current for its positions (call
  // after update_neighbours). fluid_step_m: a bound on any fluid particle's displacement since
  // the last call (reset or update). Returns the number of wrong-side particles.
  std::size_t update(const Vec3List& x_m, const sph::FluidSolver& fluid, double fluid_step_m);

  std::size_t count() const { return count_; }
  std::size_t ever() const { return ever_count_; }  // particles on the wrong side at any call
  std::vector<std::uint32_t> wrong_ids() const;  // sorted

  struct Stats {
    long updates = 0;     // calls of update
    long judged = 0;      // particles judged again, summed over the calls
    long by_winding = 0;  // of them, by the winding number
    long rescans = 0;     // calls where the band was wider than the neighbour lists: reset instead
  };
  const Stats& stats() const { return stats_; }

 private:
  void set(std::uint32_t id, bool wrong);

  MembraneMesh mesh_;
  Pseudonormals normals_;
  std::vector<std::vector<int>> vertex_triangles_;
  std::vector<std::int32_t> vertex_of_id_;     // SPH id → membrane vertex (−1: not a vertex)
  std::vector<std::uint32_t> vertex_id_;
  std::vector<char> wrong_, ever_;             // by SPH id
  Vec3List x_prev_;                            // membrane at the last call
  double length_m_ = 0;
  std::size_t count_ = 0, ever_count_ = 0;
  Stats stats_;
};

}  // namespace pcrit
