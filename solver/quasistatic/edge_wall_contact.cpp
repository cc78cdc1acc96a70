#include "solver/quasistatic/edge_wall_contact.hpp"

#include <algorithm>

namespace pcrit {

double EdgeWallContact::operator()(const Vec3List& x, Vec3List& f) const {
  if (n_ <= 0) return 0.0;
  gap_.resize(x.size());
  for (std::size_t k = 0; k < x.size(); ++k) gap_[k] = -funnel_.side_sdf_m(x[k].x(), x[k].y());
  const double rc = wall_.range_m, kw = wall_.stiffness_n_per_m;
  double e = 0.0;
  for (const auto& edge : mesh_.edges) {
    const int i = edge[0], j = edge[1];
    const Vec3 chord = x[j] - x[i];
    const double len = chord.norm();
    // The distance is 1-Lipschitz: a point at t lies at least max(gap_i − t ℓ, gap_j − (1 − t) ℓ) from
    // the outline, so an edge whose nearer end is farther than r_c + ℓ/2 has no point in range.
    if (std::min(gap_[i], gap_[j]) - 0.5 * len >= rc) continue;
    for (int k = 1; k <= n_; ++k) {
      const double t = static_cast<double>(k) / (n_ + 1);
      if (std::max(gap_[i] - t * len, gap_[j] - (1.0 - t) * len) >= rc) continue;
      const Vec3 p = x[i] + t * chord;
      double gx = 0.0, gy = 0.0;
      const double overlap = rc + funnel_.side_sdf_m(p.x(), p.y(), &gx, &gy);
      if (overlap <= 0.0) continue;
      e += 0.5 * kw * overlap * overlap;
      // −∂E/∂p = −k_w (r_c − s) ∇(−s) with ∇(side_sdf) = (gx, gy) pointing into the solid.
      const Vec3 fp = -kw * overlap * Vec3(gx, gy, 0.0);
      f[i] += (1.0 - t) * fp;
      f[j] += t * fp;
    }
  }
  return e;
}

}  // namespace pcrit
