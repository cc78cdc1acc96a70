#pragma once
// Everything `pcrit fit` reports for one group of measurements: Ceres and/or NLopt estimates
// of (G_s, κ) with 95 % intervals, whether κ is identified, the Young–Laplace fit on the same
// data, residuals and information criteria side by side.
#include <array>
#include <nlohmann/json.hpp>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "calibration/critical_pressure_model.hpp"
#include "calibration/fit_ceres.hpp"
#include "calibration/fit_nlopt.hpp"
#include "calibration/fit_objective.hpp"
#include "calibration/fit_profile.hpp"
#include "calibration/measurements.hpp"
#include "calibration/young_laplace.hpp"

namespace pcrit::calib {

enum class FitMethod { Ceres, Nlopt, Both };

struct GroupFitOptions {
  FitMethod method = FitMethod::Both;
  double r0_m = 3.9e-6;           // R0 of the dimensionless form (scene key r0-um)
  double rear_radius_m = 3.9e-6;  // Young–Laplace rear radius (default R0)
};

using Interval = std::array<double, 2>;

struct GroupFit {
  std::string group;
  int n_points = 0;
  std::string primary_method;  // "ceres" or "nlopt": the one gs_n_per_m / kappa_j come from
  double gs_n_per_m = 0.0, kappa_j = 0.0, kappa_hat = 0.0;
  Interval gs_ci95_n_per_m{0.0, 0.0};
  std::string gs_ci_method;  // "covariance" or "profile"
  bool kappa_identified = false;
  std::optional<Interval> kappa_ci95_j;  // only where identified
  Interval kappa_profile_ci95_j{0.0, 0.0};
  bool kappa_profile_lo_open = false, kappa_profile_hi_open = false;
  std::string kappa_note;
  double kappa_sensitivity = 0.0;  // max over points of |∂ ln ΔP_c / ∂ ln κ| at fixed G_s

  bool has_ceres = false, has_nlopt = false;
  CeresFit ceres;
  NloptFit nlopt;
  double nlopt_gs_n_per_m = 0.0, nlopt_kappa_j = 0.0;
  double nlopt_vs_ceres_gs_rel = 0.0, nlopt_vs_ceres_kappa_rel = 0.0, nlopt_vs_ceres_chi2 = 0.0;

  YoungLaplaceFit young_laplace;
  InformationCriteria model_ic, young_laplace_ic;
  std::vector<double> model_dp_pa, young_laplace_dp_pa;
  std::vector<Measurement> data;  // the points fitted
  std::vector<int> excluded_lines;  // data lines left out: the model is censored there
  // Points per part of a model made of several (CriticalPressureModel::source_at, e.g. tables of
  // different resolution); empty for a model of one part.
  std::map<std::string, int> points_per_table;
  std::vector<std::string> warnings;
  double wall_s = 0.0;
};

// Measurements at a (T, w) where the model is censored (CriticalPressureModel::censored_at) are
// left out, with a warning naming the line; InputError if fewer than 2 remain.
GroupFit fit_group(const CriticalPressureModel& model, const std::vector<Measurement>& data,
                   const GroupFitOptions& options);

nlohmann::json to_json(const GroupFit& fit);

}  // namespace pcrit::calib
