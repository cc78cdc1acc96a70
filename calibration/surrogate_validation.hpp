#pragma once
// Interpolation error of a surrogate table against points it did not see: along one axis at a
// time, drop every interior node of odd index, rebuild the interpolant from the rest and
// compare with the dropped nodes. The result is an upper estimate for the full table (the
// spacing is doubled along that axis); run it on the SPH table to quote its error.
#include <string>
#include <vector>

#include "calibration/surrogate_table.hpp"

namespace pcrit::calib {

struct HoldoutError {
  std::string axis;  // "t_over_r0", "w_over_r0" or "kappa_hat"
  int n_held_out = 0;
  int n_censored_skipped = 0;  // dropped nodes not scored: censored, or re-predicted as only a bound
  double max_rel = 0.0, rms_rel = 0.0;  // |F_interp / F_table − 1|
  double worst_t_hat = 0.0, worst_w_hat = 0.0, worst_kappa_hat = 0.0;
};

// One entry per axis that has at least 3 nodes (the thinned axis keeps both ends and drops ≥ 1).
// On a 3-node axis, as in the coupled SPH table, the middle node is re-predicted from the ends
// alone: the interpolant falls back to linear in ln F along that axis (bilinear in (t̂, ŵ), linear in
// ln κ̂), so the error is that of the table's coarsest spacing doubled. Censored nodes stay in
// every thinned table but are never scored, nor is a dropped node whose re-prediction is censored.
std::vector<HoldoutError> holdout_errors(const SurrogateTable& table, double r0_m);

}  // namespace pcrit::calib
