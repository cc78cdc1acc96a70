#include "solver/coupling/wall_repulsion.hpp"

#include <algorithm>

namespace pcrit {

double MembraneWallRule::range_m(double d, const Funnel& funnel, const Vec3List& cell_m) const {
  double z_lo = 0, z_hi = 0;
  for (const auto& p : cell_m) {
    z_lo = std::min(z_lo, p.z());
    z_hi = std::max(z_hi, p.z());
  }
  const double rest_gap = 0.5 * (funnel.thickness_m() - (z_hi - z_lo));
  return std::max(min_range_over_d * d, std::min(range_over_d * d, rest_gap_fraction * rest_gap));
}

double MembraneWallRule::stiffness_n_per_m(double ks_n_per_m, double dp_pa, double d, double range_m) const {
  return std::max(stiffness_over_ks * ks_n_per_m, stiffness_over_load * dp_pa * d * d / range_m);
}

Vec3 wall_repulsion_force(const Funnel& funnel, const WallRepulsionParams& w, const Vec3& p, double* energy) {
  const double s = -funnel.sdf(p);
  if (s >= w.range_m) return Vec3::Zero();
  const double overlap = w.range_m - s;
  if (energy) *energy += 0.5 * w.stiffness_n_per_m * overlap * overlap;
  // −∇E = k (r_c − s) ∇s = −k (r_c − s) ∇sdf: away from the wall.
  return -w.stiffness_n_per_m * overlap * funnel.normal(p);
}

double WallRepulsion::operator()(const Vec3List& x, Vec3List& f) const {
  double e = 0.0;
  for (std::size_t k = 0; k < x.size(); ++k) f[k] += wall_repulsion_force(funnel_, p_, x[k], &e);
  return e;
}

}  // namespace pcrit
