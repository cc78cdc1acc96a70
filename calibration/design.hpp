#pragma once
// Design of the constriction: choose (T, w) within fabrication bounds that best
// separates a healthy from a stiffened population.
//
// Separation measure (a signal-to-noise ratio, d′ in signal-detection terms):
//   S(T, w) = (μ_s − μ_h) / √(σ_h² + σ_s² + σ_res²)
//   μ_p   = ΔP_c(T, w, G_p, κ) of population p's mean modulus G_p;
//   σ_p   = cell-to-cell spread: G_s has coefficient of variation CV within a population,
//           propagated through the model by a central difference,
//           σ_p = |ΔP_c(G_p(1 + CV)) − ΔP_c(G_p(1 − CV))| / 2;
//   σ_res = r/√12, the SD of rounding ΔP_c to the controller's pressure step r (0.3 Pa in the
//           Ma lab devices): a measured ΔP_c is known only to within one step.
// Constraint: the stiff population must be measurable, μ_s + 2σ_s ≤ ΔP_max (≈ 98 % of stiff
// cells pass below the largest pressure the device applies). A design where any of the model's
// answers is censored (a lower bound: cells there may not pass without lysis) is infeasible.
// Optimiser: NLopt GN_DIRECT_L on the box with a penalty for the constraint, then LN_COBYLA
// with the constraint itself from the global result.
#include <functional>
#include <string>
#include <vector>

#include "calibration/critical_pressure_model.hpp"

namespace pcrit::calib {

struct DesignOptions {
  double healthy_gs_n_per_m = 5.3e-6;
  double stiff_gs_n_per_m = 16e-6;
  double spread_cv = 0.1;  // CV of G_s within each population
  double kappa_j = 2e-19;  // both populations
  double t_lo_m = 2.6e-6, t_hi_m = 4.0e-6;
  double w_lo_m = 1.7e-6, w_hi_m = 3.2e-6;
  double max_dp_pa = 50.0;
  double dp_resolution_pa = 0.3;
  int map_n = 41;  // map grid per axis
};

struct DesignEvaluation {
  double t_m = 0.0, w_m = 0.0;
  double dp_c_healthy_pa = 0.0, dp_c_stiff_pa = 0.0;
  double sd_healthy_pa = 0.0, sd_stiff_pa = 0.0, sd_resolution_pa = 0.0;
  double separation = 0.0;
  double constraint_pa = 0.0;  // μ_s + 2σ_s − ΔP_max (≤ 0 feasible); raised where censored
  bool censored = false;       // some ΔP_c above is only a lower bound (CriticalPressureModel)
  bool feasible() const { return constraint_pa <= 1e-9 && !censored; }
};

DesignEvaluation evaluate_design(const CriticalPressureModel& model, const DesignOptions& options, double t_m,
                                 double w_m);

struct DesignResult {
  DesignEvaluation optimum;
  bool found_feasible = false;
  int evaluations = 0;
  std::vector<DesignEvaluation> map;  // map_n × map_n grid, T outer, w inner
  // Corners of the box (and moduli ± CV) outside the model's domain, and the optimum if it is:
  // there the model clamps.
  std::vector<std::string> warnings;
  // The fabrication bounds the optimum lies on ("--t-range high bound"), each with ", which is the
  // model's edge" where the model's domain ends there too: an optimum there would move with the bound.
  std::vector<std::string> on_bounds;
};

// Throws InputError for inconsistent options (bounds, CV, pressures) naming the option.
void validate_design_options(const DesignOptions& options);
DesignResult optimise_design(const CriticalPressureModel& model, const DesignOptions& options);

}  // namespace pcrit::calib
