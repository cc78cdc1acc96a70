#pragma once
// Analytic stand-in for F(T/R0, w/R0, κ̂) — SYNTHETIC, for tests and the worked example. It is
// not physics and not a fit to anything but one point: it has the qualitative behaviour the
// paper reports (Fig. 5: ΔP_c falls with w and T, rises steeply as w
// shrinks, the w-trend is milder at larger T) and a weak, geometry-dependent κ effect
// (bending matters more in tighter pores), and it passes through the paper's point
// F(3/3.9, 2.4/3.9, 0.0026) = 3.56 (ΔP_c = 4.56 Pa at G_s = 5 µN/m):
//   F = A exp(a / (t̂ ŵ)) (1 + b κ̂ / (t̂ ŵ)²),  a = 1.33, b = 1, A from the paper's point.
#include "calibration/surrogate_table.hpp"

namespace pcrit::calib {

double standin_f(double t_hat, double w_hat, double kappa_hat);

// The stand-in sampled on a grid covering T 2.6–4.0 µm, w 1.7–3.2 µm (R0 = 3.9 µm) and
// κ̂ 2e-4–1e-2, with provenance lines that say it is synthetic.
SurrogateTable make_standin_table();

}  // namespace pcrit::calib
