#include "solver/geometry/funnel.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace pcrit {

Funnel::Funnel(const GeometryParams& p) : p_(p) {
  length_ = p.l1_m + p.l2_m + p.l3_m;
  chamber_width_ = p.w_m + p.chamber_extra_m;
  tan_angle_ = std::tan(p.taper_angle_deg * M_PI / 180.0);
  taper_start_width_ = p.w_m + 2.0 * p.l2_m * tan_angle_;
  taper_start_x_ = p.l3_m + p.l1_m;
}

double Funnel::wrap_x(double x) const {
  double r = std::fmod(x, length_);
  if (r < 0) r += length_;
  if (r >= length_) r -= length_;
  return r;
}

double Funnel::half_width_m(double x) const {
  const double xw = wrap_x(x);
  if (xw < taper_start_x_) return 0.5 * chamber_width_;
  return 0.5 * p_.w_m + (length_ - xw) * tan_angle_;
}

namespace {
// Distance from p to the segment ab and the unit vector from its closest point to p.
double segment_distance(double px, double py, double ax, double ay, double bx, double by, double& ux, double& uy) {
  const double ex = bx - ax, ey = by - ay;
  const double l2 = ex * ex + ey * ey;
  double t = l2 > 0 ? ((px - ax) * ex + (py - ay) * ey) / l2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  const double dx = px - (ax + t * ex), dy = py - (ay + t * ey);
  const double dist = std::sqrt(dx * dx + dy * dy);
  if (dist > 0) {
    ux = dx / dist;
    uy = dy / dist;
  } else {  // on the segment: its normal (either side; the sign is fixed by the caller)
    const double l = std::sqrt(l2);
    ux = l > 0 ? -ey / l : 0.0;
    uy = l > 0 ? ex / l : 1.0;
  }
  return dist;
}
}  // namespace

double Funnel::side_sdf_m(double x, double y, double* gx, double* gy) const {
  // The region is symmetric in y and contains y = 0, so the distance to the whole boundary
  // equals the distance from (x, |y|) to the upper wall polyline (mirroring only shortens).
  // The gradient is the unit vector from the closest wall point (exact away from the medial axis).
  const double xw = wrap_x(x);
  const double ay = std::abs(y);
  const double half_w = 0.5 * chamber_width_;
  const std::array<std::array<double, 2>, 5> v = {{{0.0, half_w},
                                                   {taper_start_x_, half_w},
                                                   {taper_start_x_, 0.5 * taper_start_width_},
                                                   {length_, 0.5 * p_.w_m},
                                                   {length_, half_w}}};
  double dist = std::numeric_limits<double>::max(), ux = 0, uy = 1;
  for (int k = -1; k <= 1; ++k) {
    const double off = k * length_;
    for (std::size_t i = 0; i + 1 < v.size(); ++i) {
      double sx, sy;
      const double di = segment_distance(xw, ay, v[i][0] + off, v[i][1], v[i + 1][0] + off, v[i + 1][1], sx, sy);
      if (di < dist) {
        dist = di;
        ux = sx;
        uy = sy;
      }
    }
  }
  const bool inside = ay < half_width_m(xw);
  // Inside, the sdf is −dist: its gradient points from p towards the wall; outside, away from it.
  const double sign = inside ? -1.0 : 1.0;
  if (dist == 0.0) {  // on the wall: the outward normal, into the solid, with uy > 0
    if (uy < 0 || (uy == 0 && ux < 0)) { ux = -ux; uy = -uy; }
    if (gx) *gx = ux;
    if (gy) *gy = (y < 0 ? -uy : uy);
    return 0.0;
  }
  if (gx) *gx = sign * ux;
  if (gy) *gy = sign * uy * (y < 0 ? -1.0 : 1.0);
  return sign * dist;
}

double Funnel::sdf(const Vec3& p, Vec3* grad) const {
  // The fluid is the product A × [-T/2, T/2] of the 2D outline A and the slab, for which
  // the distance to the boundary separates exactly.
  double gx = 0, gy = 0;
  const double da = side_sdf_m(p.x(), p.y(), grad ? &gx : nullptr, grad ? &gy : nullptr);
  const double dz = std::abs(p.z()) - 0.5 * p_.t_m;
  const double gz = p.z() < 0 ? -1.0 : 1.0;
  if (da <= 0.0 && dz <= 0.0) {
    if (grad) *grad = da > dz ? Vec3(gx, gy, 0) : Vec3(0, 0, gz);
    return std::max(da, dz);
  }
  const double a = std::max(da, 0.0), b = std::max(dz, 0.0);
  const double r = std::sqrt(a * a + b * b);
  if (grad) *grad = Vec3(a * gx, a * gy, b * gz) / r;
  return r;
}

Vec3 Funnel::normal(const Vec3& p) const {
  Vec3 g;
  sdf(p, &g);
  const double n = g.norm();
  return n > 0 ? Vec3(g / n) : Vec3(Vec3::UnitZ());
}

double Funnel::fluid_volume_m3() const {
  const double a = taper_start_x_;
  return p_.t_m * (a * chamber_width_ + p_.l2_m * (p_.w_m + p_.l2_m * tan_angle_));
}

}  // namespace pcrit
