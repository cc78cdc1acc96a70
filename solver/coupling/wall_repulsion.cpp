#include "solver/coupling/wall_repulsion.hpp"

#include <algorithm>
#include <cmath>

namespace pcrit {

double MembraneWallRule::range_m(double d) const {
  return std::min(range_over_d * d, max_range_m);
}

double MembraneWallRule::stiffness_n_per_m(double ks_n_per_m, double dp_pa, double d, double range_m) const {
  return std::max(stiffness_over_ks * ks_n_per_m, stiffness_over_load * dp_pa * d * d / range_m);
}

Vec3 wall_repulsion_force(const Funnel& funnel, const WallRepulsionParams& w, const Vec3& p, double* energy) {
  // Side walls (the 2D outline) and z walls (the slab) repel separately, as the wall particles
  // of each would: in a corner both push. E = ½ k (r_c − s_side)²₊ + ½ k (r_c − s_z)²₊ is C¹, and
  // the force is its exact gradient (a single min-distance would jump across the corner's
  // bisector and make a vertex there chatter).
  Vec3 f = Vec3::Zero();
  // One wall at distance s with unit sdf gradient g (into the solid): −∇E = −k (r_c − s) g.
  auto repel = [&](double s, const Vec3& g) {
    if (s >= w.range_m) return;
    const double overlap = w.range_m - s;
    if (energy) *energy += 0.5 * w.stiffness_n_per_m * overlap * overlap;
    f -= w.stiffness_n_per_m * overlap * g;
  };
  double gx = 0, gy = 0;
  const double s_side = -funnel.side_sdf_m(p.x(), p.y(), &gx, &gy);
  repel(s_side, Vec3(gx, gy, 0));
  repel(0.5 * funnel.thickness_m() - std::abs(p.z()), Vec3(0, 0, p.z() < 0 ? -1.0 : 1.0));
  return f;
}

double WallRepulsion::operator()(const Vec3List& x, Vec3List& f) const {
  double e = 0.0;
  for (std::size_t k = 0; k < x.size(); ++k) f[k] += wall_repulsion_force(funnel_, p_, x[k], &e);
  return e;
}

}  // namespace pcrit
