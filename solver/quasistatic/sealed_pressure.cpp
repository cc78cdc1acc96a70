#include "solver/quasistatic/sealed_pressure.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "solver/quasistatic/upstream_volume.hpp"

namespace pcrit {

SealedPressure::SealedPressure(const Funnel& funnel, const SealedPressureParams& p) : funnel_(funnel), p_(p) {
  // A_ch on a grid one unit up- and downstream of the cell's unit: the reachable width 2 (h − r_c)
  // times the reachable thickness T − 2 r_c, with h the taper's half-width held at w/2 past the
  // narrowest section and continued linearly upstream of the taper's start. A seal is a contact with
  // the taper's walls; a vertex rounding the tip's corner may still count as one, but the fluid beyond
  // the narrowest section is downstream of it, so the sealed cross-section there is the narrowest one.
  const double length = funnel_.length_m();
  x0_ = -length;
  const double x1 = 2.0 * length;
  dx_ = 0.005 * p_.spacing_m;
  const auto n = static_cast<std::size_t>(std::ceil((x1 - x0_) / dx_)) + 1;
  const double thickness = std::max(0.0, funnel_.thickness_m() - 2.0 * p_.range_m);
  area_.resize(n);
  volume_.assign(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const double x = x0_ + static_cast<double>(i) * dx_;
    const double h = funnel_.taper_half_width_m(x);
    area_[i] = 2.0 * std::max(0.0, h - p_.range_m) * thickness;
    if (i > 0) volume_[i] = volume_[i - 1] + 0.5 * dx_ * (area_[i - 1] + area_[i]);
  }
}

double SealedPressure::channel_volume_m3(double s, double* area) const {
  // Linear in A between grid points, so dV/ds = A exactly; beyond the grid A is held.
  const std::size_t last = area_.size() - 1;
  if (s <= x0_) {
    if (area) *area = area_.front();
    return area_.front() * (s - x0_);
  }
  const double u = (s - x0_) / dx_;
  if (u >= static_cast<double>(last)) {
    if (area) *area = area_.back();
    return volume_.back() + area_.back() * (s - (x0_ + static_cast<double>(last) * dx_));
  }
  const auto i = static_cast<std::size_t>(u);
  const double t = s - (x0_ + static_cast<double>(i) * dx_);
  const double slope = (area_[i + 1] - area_[i]) / dx_;
  if (area) *area = area_[i] + slope * t;
  return volume_[i] + area_[i] * t + 0.5 * slope * t * t;
}

double SealedPressure::contact_weight(const Vec3& p, Vec3* grad) const {
  double gx = 0.0, gy = 0.0;
  const double gap = -funnel_.side_sdf_m(p.x(), p.y(), &gx, &gy);
  const double g0 = p_.range_m, g1 = p_.range_m + p_.margin_m;
  if (grad) grad->setZero();
  if (gap <= g0) return 1.0;
  if (gap >= g1) return 0.0;
  const double u = (g1 - gap) / (g1 - g0);
  if (grad) *grad = 6.0 * u * (1.0 - u) / (g1 - g0) * Vec3(gx, gy, 0.0);  // dc/dgap · ∇gap, ∇gap = −∇sdf
  return u * u * (3.0 - 2.0 * u);
}

bool SealedPressure::seal_m(const Vec3List& x, double& s, Vec3List* grad) const {
  const double tau = p_.softness_m, back = 2.0 * p_.spacing_m;
  const std::size_t n = x.size();
  // Per side: q_k = x_k − (1 − c_k) 2d and the largest q; then the smooth maximum
  // M = m + τ ln Σ c_k e^{(q_k − m)/τ}, whose weights c_k make a vertex enter and leave continuously.
  struct Side { double m = std::numeric_limits<double>::lowest(), sum = 0.0, value = 0.0; };
  Side side[2];
  c_.assign(n, 0.0);
  q_.resize(n);
  dc_.resize(n);
  e_.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    c_[k] = contact_weight(x[k], &dc_[k]);
    if (c_[k] <= 0.0) continue;
    q_[k] = x[k].x() - (1.0 - c_[k]) * back;
    Side& sd = side[x[k].y() > 0 ? 0 : 1];
    sd.m = std::max(sd.m, q_[k]);
  }
  for (std::size_t k = 0; k < n; ++k)
    if (c_[k] > 0.0) {
      Side& sd = side[x[k].y() > 0 ? 0 : 1];
      e_[k] = std::exp((q_[k] - sd.m) / tau);
      sd.sum += c_[k] * e_[k];
    }
  if (side[0].sum <= 0.0 || side[1].sum <= 0.0) {
    // No seal: the line is taken at the grid's upstream end, where Π_p = 0, so that losing the seal
    // costs the work the reservoir had done and is never a downhill step.
    s = x0_;
    if (grad) grad->assign(n, Vec3::Zero());
    return false;
  }
  for (Side& sd : side) sd.value = sd.m + tau * std::log(sd.sum);
  // The smaller side, and never past the narrowest section: a vertex rounding the tip's corner
  // touches it, but the pressure step sits at the narrowest section the walls close.
  const double narrowest = funnel_.narrowest_x_m();
  const double low = std::min({side[0].value, side[1].value, narrowest});
  const double e0 = std::exp(-(side[0].value - low) / tau), e1 = std::exp(-(side[1].value - low) / tau),
               e2 = std::exp(-(narrowest - low) / tau);
  s = low - tau * std::log(e0 + e1 + e2);
  bool clamped = false;
  if (s < x0_) {
    s = x0_;
    clamped = true;
  }
  if (grad) {
    grad->assign(n, Vec3::Zero());
    if (clamped) return true;
    const double w[2] = {e0 / (e0 + e1 + e2), e1 / (e0 + e1 + e2)};  // ∂s/∂M_side
    for (std::size_t k = 0; k < n; ++k) {
      if (c_[k] <= 0.0) continue;
      const int i = x[k].y() > 0 ? 0 : 1;
      const Vec3 dq = Vec3(1.0, 0.0, 0.0) + back * dc_[k];
      // ∂M/∂x_k = (c_k ∇q_k + τ ∇c_k) e^{(q_k − m)/τ} / Σ
      (*grad)[k] = w[i] * (c_[k] * dq + tau * dc_[k]) * (e_[k] / side[i].sum);
    }
  }
  return true;
}

double SealedPressure::operator()(const MembraneMesh& mesh, double dp_pa, const Vec3List& x, Vec3List& f,
                                  double* seal_out, double* loaded_volume, bool seal_push) const {
  double s = 0.0;
  seal_m(x, s, &grad_s_);
  double dv_ds = 0.0, a_ch = 0.0;
  const double v_up = upstream_volume_m3(mesh, x, s, p_.step_width_m, &grad_v_, &dv_ds);
  const double v_ch = channel_volume_m3(s, &a_ch);
  // A_cell(s) − A_ch(s) ≤ 0: the cross-section the cell leaves open, whose fluid pushes on the seal line
  const double leak = seal_push ? dv_ds - a_ch : 0.0;
  for (std::size_t k = 0; k < x.size(); ++k) f[k] -= dp_pa * (grad_v_[k] + leak * grad_s_[k]);
  if (seal_out) *seal_out = s;
  if (loaded_volume) *loaded_volume = v_up;
  return dp_pa * (v_up - v_ch);
}

}  // namespace pcrit
