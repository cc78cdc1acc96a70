#pragma once
// The funnel (paper Fig. 3; docs/model.md, "Funnel geometry") as an exact signed distance function, periodic in x.
//
// Coordinates: x along the flow, y across the width (centred), z across the thickness
// (z in [-T/2, T/2]). One unit is laid out so that the chamber where the cell starts is
// contiguous:  [0, l3) exit chamber of the previous unit, [l3, l3+l1) entrance chamber,
// [l3+l1, L) taper narrowing from w + 2 l2 tanθ to w; the tip (sudden expansion) is at x = L ≡ 0.
// With a tip radius ρ > 0 the tip's corner is a circular arc tangent to the taper wall and to the
// expansion face, whose lowest point is w/2 at x = L − ρ; the taper wall still starts at the width
// w + 2 l2 tanθ and meets the arc, so its angle is slightly steeper than θ (15.4° for ρ = 1 µm).
#include <cmath>

#include "solver/common/types.hpp"
#include "solver/geometry/geometry_params.hpp"

namespace pcrit {

class Funnel {
 public:
  explicit Funnel(const GeometryParams& p);
  // The largest tip radius whose arc fits: below the top of the expansion face, and meeting the taper
  // wall (drawn from the taper's entry) downstream of the taper's start.
  static double max_tip_radius_m(const GeometryParams& p);

  const GeometryParams& params() const { return p_; }
  double length_m() const { return length_; }                 // L = l1 + l2 + l3
  double thickness_m() const { return p_.t_m; }                // T
  double chamber_width_m() const { return chamber_width_; }    // W = w + chamber_extra
  double tip_width_m() const { return p_.w_m; }                // w
  double taper_start_width_m() const { return taper_start_width_; }  // w + 2 l2 tanθ
  double taper_wall_angle_deg() const { return wall_angle_ * 180.0 / M_PI; }  // θ, or steeper with ρ > 0
  double tip_radius_m() const { return p_.tip_radius_m; }
  double narrowest_x_m() const { return length_ - p_.tip_radius_m; }  // where the half-width is w/2
  double upstream_shoulder_m() const { return 0.5 * (chamber_width_ - taper_start_width_); }
  double downstream_shoulder_m() const { return 0.5 * (chamber_width_ - p_.w_m); }
  double taper_start_x_m() const { return taper_start_x_; }    // l3 + l1
  double tip_x_m() const { return length_; }                   // funnel tip, x = L (≡ 0)
  double chamber_centre_x_m() const { return 0.5 * taper_start_x_; }

  // x mapped into [0, L).
  double wrap_x(double x) const;
  // Half of the channel width at x (any x; wrapped).
  double half_width_m(double x) const;
  // The taper's half-width at an unwrapped x: continued straight upstream of the taper's start and
  // held at w/2 downstream of the narrowest section (the profile the sealed cross-section follows).
  double taper_half_width_m(double x) const;
  // Signed distance to the wall: < 0 in the fluid, > 0 in the solid. Exact (Euclidean).
  // With `grad`, also its gradient (unit length except on the medial axis and the slab's
  // edges, where it is that of the nearest piece).
  double sdf(const Vec3& p, Vec3* grad = nullptr) const;
  // Unit gradient of the sdf (points into the solid).
  Vec3 normal(const Vec3& p) const;
  // Signed distance to the side walls in the (x, y) plane (< 0 in the fluid), and its gradient
  // if asked (the unit vector from the nearest wall point).
  double side_sdf_m(double x, double y, double* gx = nullptr, double* gy = nullptr) const;
  // Fluid volume of one unit: T · (a W + l2 (w + l2 tanθ)), a = l1 + l3.
  double fluid_volume_m3() const;

 private:
  GeometryParams p_;
  // The taper wall, at wall_angle_ to the x axis, continued to x = L has half-width taper_at_tip_; the
  // arc has its centre at (length_ − ρ, w/2 + ρ) and meets the taper wall at (arc_start_x_, arc_start_y_).
  double taper_profile(double x) const;
  double length_, chamber_width_, taper_start_width_, taper_start_x_, wall_angle_, tan_angle_, sin_angle_, cos_angle_;
  double taper_at_tip_, arc_start_x_, arc_start_y_;
};

}  // namespace pcrit
