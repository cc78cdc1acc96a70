#pragma once
// The side walls' repulsion at points along the membrane's edges, beside the vertices' own
// (coupling/wall_repulsion.hpp): E = Σ ½ k_w (r_c − s)² over n points of each edge at t = k/(n + 1),
// s their distance to the funnel's outline, the force on a point shared by its edge's two vertices
// as (1 − t, t). Why: where the membrane wraps the tip's convex corner, the chord between two
// vertices that stay outside the wall cuts e²/(8ρ) into it (76 nm for d = 0.2 R0 against the 5 nm
// film), so the corner settles between two rows of vertices and a row must climb over it before the
// cell can slide on. Points along the edges shrink that notch by (n + 1)². The z walls are flat: a
// chord between two points outside a half-space stays outside, so they need no edge points.
#include "solver/common/types.hpp"
#include "solver/coupling/wall_repulsion.hpp"
#include "solver/geometry/funnel.hpp"
#include "solver/membrane/mesh.hpp"

#include <vector>

namespace pcrit {

class EdgeWallContact {
 public:
  EdgeWallContact(const Funnel& funnel, const MembraneMesh& mesh, const WallRepulsionParams& wall, int points_per_edge)
      : funnel_(funnel), mesh_(mesh), wall_(wall), n_(points_per_edge) {}
  // Adds −∇E to f (x unwrapped). Returns E [J]; 0 with no points per edge.
  double operator()(const Vec3List& x, Vec3List& f) const;
  int points_per_edge() const { return n_; }

 private:
  const Funnel& funnel_;
  const MembraneMesh& mesh_;
  WallRepulsionParams wall_;
  int n_;
  mutable std::vector<double> gap_;  // each vertex's distance to the outline (scratch of one call)
};

}  // namespace pcrit
