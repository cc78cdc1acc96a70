#pragma once
// The pressure work on a cell that seals the channel, as one potential (the static threshold's load).
//
// Upstream of the seal line x = s the plasma is at ΔP, downstream at 0. The work the upstream
// reservoir has done is ΔP times the volume of plasma upstream of the seal, so the potential is
//   Π_p(x) = ΔP [V_up(x; s) − V_ch(s)],   s = s(x),
// V_up the cell's volume upstream of the plane x = s (upstream_volume.hpp) and V_ch the volume of the
// channel that the membrane can reach (the pore less the film r_c on each wall) upstream of it. Its
// gradient is the familiar follower load −ΔP ∇V_up|_s plus ΔP (A_cell(s) − A_ch(s)) ∇s: the fluid in
// the part of the cross-section the cell does not fill (the pore's corners) pushes the seal line on.
// With a perfect seal (A_cell = A_ch) that term vanishes and the follower load is conservative.
//
// s(x): on each side wall the most downstream vertex in contact (weight 1 within r_c, 0 beyond
// r_c + margin, smoothstep between, measured by the continuous distance to the side walls), a vertex
// counted back by (1 − weight) · 2d; the seal needs both sides, so s is the smaller of the two. The
// maxima and the minimum are taken smoothly (log-sum-exp over `softness`), so Π_p is C¹.
#include "solver/common/types.hpp"
#include "solver/geometry/funnel.hpp"
#include "solver/membrane/mesh.hpp"

#include <vector>

namespace pcrit {

struct SealedPressureParams {
  double range_m = 0.0;       // r_c: contact weight 1 within it
  double margin_m = 0.0;      // weight 0 beyond r_c + margin
  double spacing_m = 0.0;     // d: a vertex at weight c counts (1 − c) · 2d back
  double step_width_m = 0.0;  // smoothing of the pressure step at s (upstream_volume.hpp)
  double softness_m = 0.0;    // of the smooth maximum and minimum in s(x)
};

class SealedPressure {
 public:
  SealedPressure(const Funnel& funnel, const SealedPressureParams& p);

  // Contact weight of a vertex with a side wall, and its gradient if asked.
  double contact_weight(const Vec3& p, Vec3* grad = nullptr) const;
  // The seal line s(x) and ∂s/∂x_k; false when a side has no contact (then there is no seal).
  bool seal_m(const Vec3List& x, double& s, Vec3List* grad = nullptr) const;
  // V_ch(s) [m³] and A_ch(s) = dV_ch/ds [m²].
  double channel_volume_m3(double s, double* area_m2 = nullptr) const;
  // Where the seal line is put when a side has no contact: far upstream, where Π_p = 0.
  double unsealed_line_m() const { return x0_; }
  // Π_p [J] at ΔP; adds −∇Π_p to f (less the seal line's push where `seal_push` is false: then f is not
  // a gradient). Without a seal Π_p = 0 (nothing holds the pressure step).
  double operator()(const MembraneMesh& mesh, double dp_pa, const Vec3List& x, Vec3List& f,
                    double* seal_out = nullptr, double* loaded_volume_m3 = nullptr, bool seal_push = true) const;

 private:
  Funnel funnel_;
  SealedPressureParams p_;
  double x0_ = 0.0, dx_ = 0.0;        // the grid of A_ch
  std::vector<double> area_, volume_;  // A_ch and V_ch at x0 + i dx
  // Scratch of one evaluation (no allocation per call; one SealedPressure per thread).
  mutable Vec3List grad_v_, grad_s_;
  mutable std::vector<double> c_, q_, e_;  // contact weights, counted-back positions, e^{(q − m)/τ}
  mutable std::vector<Vec3> dc_;           // ∇c
};

}  // namespace pcrit
