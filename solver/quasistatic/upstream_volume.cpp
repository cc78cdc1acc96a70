#include "solver/quasistatic/upstream_volume.hpp"

#include <cmath>

namespace pcrit {

namespace {
// φ(x) = x_s − w ln(1 + e^{(x_s − x)/w}) → min(x, x_s) as w → 0; φ' = σ((x_s − x)/w).
double phi(double x, double xs, double w) {
  const double u = (xs - x) / w;
  return xs - w * (u > 30 ? u : std::log1p(std::exp(u)));
}
double phi_prime(double x, double xs, double w) {
  const double u = (xs - x) / w;
  return 1.0 / (1.0 + std::exp(-u));
}
}  // namespace

double upstream_volume_m3(const MembraneMesh& mesh, const Vec3List& x, double xs, double w, Vec3List* grad,
                          double* d_dxs) {
  if (grad) grad->assign(x.size(), Vec3::Zero());
  if (d_dxs) *d_dxs = 0.0;
  const Vec3 ex(1, 0, 0);
  double v = 0.0;
  for (const auto& t : mesh.triangles) {
    const Vec3 &a = x[t[0]], &b = x[t[1]], &c = x[t[2]];
    const double nx = 0.5 * (b - a).cross(c - a).x();  // outward area vector, x component
    const double xc = (a.x() + b.x() + c.x()) / 3.0;
    const double ph = phi(xc, xs, w);
    v += ph * nx;
    if (d_dxs) *d_dxs += (1.0 - phi_prime(xc, xs, w)) * nx;  // ∂φ/∂x_s = 1 − σ((x_s − x)/w)
    if (grad) {
      // ∂(φ n_x)/∂a = φ'/3 · n_x e_x + φ · ½ (b − c) × e_x, and cyclically.
      const Vec3 common = phi_prime(xc, xs, w) / 3.0 * nx * ex;
      (*grad)[t[0]] += common + 0.5 * ph * (b - c).cross(ex);
      (*grad)[t[1]] += common + 0.5 * ph * (c - a).cross(ex);
      (*grad)[t[2]] += common + 0.5 * ph * (a - b).cross(ex);
    }
  }
  return v;
}

}  // namespace pcrit
