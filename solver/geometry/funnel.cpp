#include "solver/geometry/funnel.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace pcrit {

namespace {
// The angle with the x axis of the taper wall drawn from the entry, `rise` above the tip and l2 upstream
// of it, tangent to the circle of radius ρ about (L − ρ, w/2 + ρ), whose lowest point is w/2 and which
// touches the face x = L at its top: θ plus the angle the circle subtends from the entry (ρ = 0: θ).
// NaN where the entry lies inside the circle or not upstream of it.
double tangent_wall_angle(double l2, double rise, double rho) {
  const double dx = l2 - rho, dy = rho - rise, dist = std::hypot(dx, dy);
  if (dx <= 0.0 || dist <= rho) return std::numeric_limits<double>::quiet_NaN();
  return std::asin(rho / dist) - std::atan2(dy, dx);
}
}  // namespace

Funnel::Funnel(const GeometryParams& p) : p_(p) {
  length_ = p.l1_m + p.l2_m + p.l3_m;
  chamber_width_ = p.w_m + p.chamber_extra_m;
  taper_start_x_ = p.l3_m + p.l1_m;
  const double rho = p.tip_radius_m;
  const double entry_y = 0.5 * p.w_m + p.l2_m * std::tan(p.taper_angle_deg * M_PI / 180.0);
  // The taper starts at the paper's width w + 2 l2 tanθ and runs tangent to the tip's arc.
  taper_start_width_ = 2.0 * entry_y;
  wall_angle_ = tangent_wall_angle(p.l2_m, entry_y - 0.5 * p.w_m, rho);
  tan_angle_ = std::tan(wall_angle_);
  sin_angle_ = std::sin(wall_angle_);
  cos_angle_ = std::cos(wall_angle_);
  arc_start_x_ = length_ - rho * (1.0 + sin_angle_);
  taper_at_tip_ = entry_y - p.l2_m * tan_angle_;
  arc_start_y_ = taper_profile(arc_start_x_);
}

double Funnel::max_tip_radius_m(const GeometryParams& p) {
  const double rise = p.l2_m * std::tan(p.taper_angle_deg * M_PI / 180.0);
  auto fits = [&](double rho) {
    const double angle = tangent_wall_angle(p.l2_m, rise, rho);
    return std::isfinite(angle) && rho * (1.0 + std::sin(angle)) < p.l2_m;  // the arc starts in the taper
  };
  double lo = 0.0, hi = 0.5 * p.chamber_extra_m;  // the arc's top w/2 + ρ below the chamber's wall
  if (fits(hi)) return hi;
  for (int k = 0; k < 60; ++k) (fits(0.5 * (lo + hi)) ? lo : hi) = 0.5 * (lo + hi);
  return lo;
}

double Funnel::taper_profile(double x) const {
  if (x < arc_start_x_) return taper_at_tip_ + (length_ - x) * tan_angle_;
  const double rho = p_.tip_radius_m, u = x - (length_ - rho);
  return 0.5 * p_.w_m + rho - std::sqrt(std::max(0.0, rho * rho - u * u));
}

double Funnel::taper_half_width_m(double x) const {
  return x < narrowest_x_m() ? taper_profile(x) : 0.5 * p_.w_m;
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
  return taper_profile(xw);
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
  // The polyline from the chamber to the tip, the tip's arc (v[3] to v[4]; one point when ρ = 0),
  // and the expansion face.
  const double rho = p_.tip_radius_m, cx = length_ - rho, cy = 0.5 * p_.w_m + rho;
  const std::array<std::array<double, 2>, 6> v = {{{0.0, half_w},
                                                   {taper_start_x_, half_w},
                                                   {taper_start_x_, 0.5 * taper_start_width_},
                                                   {arc_start_x_, arc_start_y_},
                                                   {length_, cy},
                                                   {length_, half_w}}};
  double dist = std::numeric_limits<double>::max(), ux = 0, uy = 1;
  // The nearest point of the unit shifted by `off`; the first of equals wins, as in one pass over
  // the copies −L, 0, +L.
  auto scan = [&](double off) {
    for (std::size_t i = 0; i + 1 < v.size(); ++i) {
      if (i == 3) continue;  // the arc, below
      double sx, sy;
      const double di = segment_distance(xw, ay, v[i][0] + off, v[i][1], v[i + 1][0] + off, v[i + 1][1], sx, sy);
      if (di < dist) {
        dist = di;
        ux = sx;
        uy = sy;
      }
    }
    if (rho > 0.0) {
      const double rx = xw - (cx + off), ry = ay - cy;
      // The closest point lies on the arc: r below the centre and counter-clockwise of the direction
      // (−sin, −cos) of the wall angle, in which the centre sees v[3].
      if (ry <= 0.0 && cos_angle_ * rx - sin_angle_ * ry >= 0.0) {
        const double rn = std::hypot(rx, ry), di = std::abs(rn - rho);
        if (di < dist && rn > 0.0) {
          const double sign = rn > rho ? 1.0 : -1.0;
          dist = di;
          ux = sign * rx / rn;
          uy = sign * ry / rn;
        }
      }
    }
  };
  // The copies at ±L lie beyond x = 0 and x = L, at least xw and L − xw away: only a point nearer an end
  // than to its own unit's wall needs them (then all three, in order, for the same tie-break).
  scan(0.0);
  if (xw <= dist || length_ - xw <= dist) {
    dist = std::numeric_limits<double>::max();
    ux = 0;
    uy = 1;
    for (int k = -1; k <= 1; ++k) scan(k * length_);
  }
  const bool inside = ay < (xw < taper_start_x_ ? half_w : taper_profile(xw));  // half_width_m, xw wrapped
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
  // Twice the area under the upper wall: the chambers, the straight taper and the arc, where
  // ∫ √(ρ² − u²) du = (u √(ρ² − u²) + ρ² asin(u/ρ)) / 2.
  const double rho = p_.tip_radius_m;
  const double straight = arc_start_x_ - taper_start_x_;
  const double taper = straight * taper_at_tip_ +
                       0.5 * tan_angle_ * ((length_ - taper_start_x_) * (length_ - taper_start_x_) -
                                           (length_ - arc_start_x_) * (length_ - arc_start_x_));
  const double circle = 0.5 * rho * rho * (0.5 * M_PI + sin_angle_ * cos_angle_ + wall_angle_);
  const double arc = (0.5 * p_.w_m + rho) * (length_ - arc_start_x_) - circle;
  return p_.t_m * (taper_start_x_ * chamber_width_ + 2.0 * (taper + arc));
}

}  // namespace pcrit
