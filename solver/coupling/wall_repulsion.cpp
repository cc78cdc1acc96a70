#include "solver/coupling/wall_repulsion.hpp"

#include <algorithm>
#include <cmath>

namespace pcrit {

double MembraneWallRule::range_m(double d) const {
  return std::max(min_range_over_d * d, std::min(range_over_d * d, max_range_m));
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
  double gx = 0, gy = 0;
  const double s_side = -funnel.side_sdf_m(p.x(), p.y(), &gx, &gy);
  if (s_side < w.range_m) {
    const double overlap = w.range_m - s_side;
    if (energy) *energy += 0.5 * w.stiffness_n_per_m * overlap * overlap;
    // −∇E = k (r_c − s) ∇s = −k (r_c − s) ∇sdf: away from the wall.
    f.x() -= w.stiffness_n_per_m * overlap * gx;
    f.y() -= w.stiffness_n_per_m * overlap * gy;
  }
  const double s_z = 0.5 * funnel.thickness_m() - std::abs(p.z());
  if (s_z < w.range_m) {
    const double overlap = w.range_m - s_z;
    if (energy) *energy += 0.5 * w.stiffness_n_per_m * overlap * overlap;
    f.z() -= w.stiffness_n_per_m * overlap * (p.z() < 0 ? -1.0 : 1.0);
  }
  return f;
}

double WallRepulsion::operator()(const Vec3List& x, Vec3List& f) const {
  double e = 0.0;
  for (std::size_t k = 0; k < x.size(); ++k) f[k] += wall_repulsion_force(funnel_, p_, x[k], &e);
  return e;
}

}  // namespace pcrit
