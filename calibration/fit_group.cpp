#include "calibration/fit_group.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>

#include "solver/common/errors.hpp"

namespace pcrit::calib {

namespace {
constexpr double kZ95 = 1.959964;
// κ counts as identified only if its 95 % interval stays within a factor 10 of the estimate.
const double kMaxLnHalfWidth = std::log(10.0);

Interval exp_interval(double centre, double half_width) {
  return {std::exp(centre - half_width), std::exp(centre + half_width)};
}
}  // namespace

GroupFit fit_group(const CriticalPressureModel& model, const std::vector<Measurement>& all_data,
                   const GroupFitOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  if (!model.depends_on_moduli()) throw InputError("--model: the Young–Laplace model has no G_s or κ to fit");
  GroupFit out;
  // A measurement where the model is censored (only a lower bound, for some κ̂ the fit may try)
  // carries no residual: it is left out, and said so. Young–Laplace is fitted on the same points.
  std::vector<Measurement> data;
  for (const auto& m : all_data) {
    const std::string why = model.censored_at(m.t_m, m.w_m);
    if (why.empty()) {
      data.push_back(m);
      continue;
    }
    out.excluded_lines.push_back(m.line);
    char where[96];
    std::snprintf(where, sizeof where, "data line %d (T %.4g µm, w %.4g µm): ", m.line, m.t_m * 1e6, m.w_m * 1e6);
    out.warnings.push_back(where + std::string("left out of the fit, the model has only a lower bound there: ") + why);
  }
  for (const auto& m : data) {
    const std::string source = model.source_at(m.t_m, m.w_m);
    if (!source.empty()) ++out.points_per_table[source];
  }
  if (out.points_per_table.size() > 1) {
    std::string parts;
    for (const auto& [source, n] : out.points_per_table)
      parts += (parts.empty() ? "" : ", ") + source + ": " + std::to_string(n) + " point(s)";
    out.warnings.push_back("group '" + all_data[0].group + "': its points are answered by different tables (" + parts +
                           "); the model steps where the answer changes table, by the tables' resolution bias "
                           "(docs/model.md, \"Tables of different resolution\")");
  }
  const std::string group = all_data.empty() ? std::string() : all_data[0].group;
  if (data.size() < 2)
    throw InputError("fit: group '" + group + "' has " + std::to_string(data.size()) + " point(s)" +
                     (out.excluded_lines.empty() ? std::string()
                                                 : " the model can fit (" + std::to_string(out.excluded_lines.size()) +
                                                       " left out where it is censored)") +
                     "; at least 2 are needed");
  out.group = group;
  out.n_points = static_cast<int>(data.size());
  out.data = data;
  const WeightedObjective obj(model, data, options.r0_m);

  const auto range = model.kappa_hat_range();
  const double ln_kh0 = range ? 0.5 * (std::log(range->lo) + std::log(range->hi)) : std::log(2.6e-3);
  // Points outside the model's (T, w) domain are reported once here, not at every evaluation
  // (κ̂ is kept inside its range by the bounds).
  for (std::size_t i = 0; i < data.size(); ++i) {
    const Prediction p = model.predict(obj.point(i, std::log(5e-6), ln_kh0));
    if (p.outside_distance > 0.0) out.warnings.push_back("data line " + std::to_string(data[i].line) + ": " + p.note);
  }
  const double ln_gs0 = obj.start_ln_gs(ln_kh0);
  const FitBounds bounds = obj.default_bounds(ln_gs0);

  double u = ln_gs0, v = ln_kh0;
  if (options.method != FitMethod::Nlopt) {
    out.has_ceres = true;
    out.ceres = fit_ceres(obj, bounds, ln_gs0, ln_kh0);
    u = out.ceres.ln_gs;
    v = out.ceres.ln_kappa_hat;
    out.primary_method = "ceres";
  }
  if (options.method != FitMethod::Ceres) {
    out.has_nlopt = true;
    out.nlopt = fit_nlopt(obj, bounds);
    out.nlopt_gs_n_per_m = std::exp(out.nlopt.ln_gs);
    out.nlopt_kappa_j = obj.kappa_j(out.nlopt.ln_gs, out.nlopt.ln_kappa_hat);
    if (!out.has_ceres) {
      u = out.nlopt.ln_gs;
      v = out.nlopt.ln_kappa_hat;
      out.primary_method = "nlopt";
    }
  }
  out.gs_n_per_m = std::exp(u);
  out.kappa_hat = std::exp(v);
  out.kappa_j = obj.kappa_j(u, v);
  if (out.has_ceres && out.has_nlopt) {
    out.nlopt_vs_ceres_gs_rel = out.nlopt_gs_n_per_m / out.gs_n_per_m - 1.0;
    out.nlopt_vs_ceres_kappa_rel = out.nlopt_kappa_j / out.kappa_j - 1.0;
    out.nlopt_vs_ceres_chi2 = out.nlopt.chi2 - out.ceres.chi2;
  }

  // How much κ moves ΔP_c here: ∂ ln ΔP / ∂ ln κ at fixed G_s is ∂ ln ΔP / ∂ ln κ̂.
  for (std::size_t i = 0; i < data.size(); ++i) {
    const double h = 1e-3;
    const double s = (std::log(obj.model_dp_pa(i, u, v + h)) - std::log(obj.model_dp_pa(i, u, v - h))) / (2 * h);
    out.kappa_sensitivity = std::max(out.kappa_sensitivity, std::abs(s));
  }

  // Wald half-widths in the logs where Ceres' covariance exists. ln κ = ln κ̂ + ln G + 2 ln R0.
  const bool cov = out.has_ceres && out.ceres.covariance_ok;
  const double sd_u = cov ? std::sqrt(out.ceres.cov[0][0]) : 0.0;
  const double var_lnk = cov ? out.ceres.cov[0][0] + out.ceres.cov[1][1] + 2.0 * out.ceres.cov[0][1] : 0.0;
  const double sd_lnk = cov && var_lnk > 0.0 ? std::sqrt(var_lnk) : 0.0;
  const double sd_v = cov ? std::sqrt(out.ceres.cov[1][1]) : 0.0;

  const ProfileInterval kp =
      profile_interval(obj, bounds, FitParameter::LnKappaHat, u, v, cov ? std::max(sd_v, 0.01) : 0.05);
  // Profile of κ̂ → κ with the G_s that minimises χ² at each end.
  double g_at;
  profile_chi2(obj, bounds, FitParameter::LnKappaHat, kp.lo, u, &g_at);
  out.kappa_profile_ci95_j[0] = obj.kappa_j(g_at, kp.lo);
  profile_chi2(obj, bounds, FitParameter::LnKappaHat, kp.hi, u, &g_at);
  out.kappa_profile_ci95_j[1] = obj.kappa_j(g_at, kp.hi);
  out.kappa_profile_lo_open = kp.lo_open;
  out.kappa_profile_hi_open = kp.hi_open;

  const bool at_bound = v - bounds.ln_kappa_hat_lo < 1e-6 || bounds.ln_kappa_hat_hi - v < 1e-6;
  out.kappa_identified = cov && !at_bound && !kp.lo_open && !kp.hi_open && kZ95 * sd_lnk < kMaxLnHalfWidth;
  if (out.kappa_identified) {
    out.kappa_ci95_j = exp_interval(std::log(out.kappa_j), kZ95 * sd_lnk);
    out.kappa_note = "identified: covariance interval (profile interval agrees in kappa_profile_ci95_j)";
  } else {
    std::string why;
    if (at_bound)
      why = "the estimate sits on the edge of the model's kappa_hat range";
    else if (!out.has_ceres)
      why = "no covariance (NLopt only)";
    else if (!out.ceres.covariance_ok)
      why = "Ceres covariance is singular (reciprocal condition " + std::to_string(out.ceres.reciprocal_condition) + ")";
    else if (kp.lo_open || kp.hi_open)
      why = "the profile interval reaches the edge of the model's kappa_hat range";
    else
      why = "its 95 % interval spans more than a factor 10 either way";
    out.kappa_note = "kappa is not identified from these data (" + why +
                     "; max |d ln dP_c / d ln kappa| = " + std::to_string(out.kappa_sensitivity) +
                     "): see kappa_profile_ci95_j, open where it reaches the model's range";
  }

  if (out.kappa_identified) {
    out.gs_ci95_n_per_m = exp_interval(u, kZ95 * sd_u);
    out.gs_ci_method = "covariance";
  } else {
    // κ free over its whole admissible range: the profile interval of G_s carries that.
    const ProfileInterval gp = profile_interval(obj, bounds, FitParameter::LnGs, u, v, cov ? std::max(sd_u, 1e-3) : 0.01);
    out.gs_ci95_n_per_m = {std::exp(gp.lo), std::exp(gp.hi)};
    out.gs_ci_method = "profile";
  }

  out.young_laplace = fit_young_laplace(data, options.rear_radius_m);
  const double chi2 = obj.chi2(u, v);
  out.model_ic = information_criteria(chi2, out.n_points, 2);
  out.young_laplace_ic = information_criteria(out.young_laplace.wrss, out.n_points, 1);
  for (std::size_t i = 0; i < data.size(); ++i) {
    out.model_dp_pa.push_back(obj.model_dp_pa(i, u, v));
    out.young_laplace_dp_pa.push_back(data[i].dp_c_pa + out.young_laplace.residuals_pa[i]);
  }
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

nlohmann::json to_json(const GroupFit& f) {
  using nlohmann::json;
  json points = json::array();
  for (std::size_t i = 0; i < f.data.size(); ++i) {
    const auto& m = f.data[i];
    points.push_back({{"line", m.line},
                      {"t_m", m.t_m},
                      {"w_m", m.w_m},
                      {"dp_c_pa", m.dp_c_pa},
                      {"sigma_pa", m.sigma_pa},
                      {"model_dp_c_pa", f.model_dp_pa[i]},
                      {"residual_model_pa", f.model_dp_pa[i] - m.dp_c_pa},
                      {"young_laplace_dp_c_pa", f.young_laplace_dp_pa[i]},
                      {"residual_young_laplace_pa", f.young_laplace_dp_pa[i] - m.dp_c_pa}});
  }
  json j = {
      {"group", f.group},
      {"n_points", f.n_points},
      {"primary_method", f.primary_method},
      {"gs_n_per_m", f.gs_n_per_m},
      {"gs_ci95_n_per_m", {f.gs_ci95_n_per_m[0], f.gs_ci95_n_per_m[1]}},
      {"gs_ci_method", f.gs_ci_method},
      {"kappa_j", f.kappa_j},
      {"kappa_hat", f.kappa_hat},
      {"kappa_identified", f.kappa_identified},
      {"kappa_ci95_j", f.kappa_ci95_j ? json({(*f.kappa_ci95_j)[0], (*f.kappa_ci95_j)[1]}) : json(nullptr)},
      {"kappa_profile_ci95_j", {f.kappa_profile_ci95_j[0], f.kappa_profile_ci95_j[1]}},
      {"kappa_profile_open", {f.kappa_profile_lo_open, f.kappa_profile_hi_open}},
      {"kappa_note", f.kappa_note},
      {"kappa_sensitivity", f.kappa_sensitivity},
      {"nlopt_gs_n_per_m", f.has_nlopt ? json(f.nlopt_gs_n_per_m) : json(nullptr)},
      {"nlopt_kappa_j", f.has_nlopt ? json(f.nlopt_kappa_j) : json(nullptr)},
      {"yl_tension_n_per_m", f.young_laplace.tension_n_per_m},
      {"yl_tension_ci95_n_per_m", {f.young_laplace.tension_ci95_n_per_m[0], f.young_laplace.tension_ci95_n_per_m[1]}},
      {"yl_tension_ci95_scaled_n_per_m",
       {f.young_laplace.tension_ci95_scaled_n_per_m[0], f.young_laplace.tension_ci95_scaled_n_per_m[1]}},
      {"wrss_model", f.model_ic.wrss},
      {"wrss_young_laplace", f.young_laplace_ic.wrss},
      {"aic_model", f.model_ic.aic},
      {"aic_young_laplace", f.young_laplace_ic.aic},
      {"bic_model", f.model_ic.bic},
      {"bic_young_laplace", f.young_laplace_ic.bic},
      {"points", points},
      {"excluded_lines", f.excluded_lines},
      {"points_per_table", f.points_per_table},
      {"warnings", f.warnings},
      {"wall_s", f.wall_s},
  };
  if (f.has_ceres)
    j["ceres"] = {{"converged", f.ceres.converged},
                  {"iterations", f.ceres.iterations},
                  {"chi2", f.ceres.chi2},
                  {"covariance_ok", f.ceres.covariance_ok},
                  {"reciprocal_condition", f.ceres.reciprocal_condition},
                  {"report", f.ceres.report}};
  if (f.has_nlopt)
    j["nlopt"] = {{"algorithms", "GN_DIRECT_L then LN_BOBYQA"},
                  {"evaluations", f.nlopt.evaluations},
                  {"chi2", f.nlopt.chi2},
                  {"result_code", f.nlopt.result_code},
                  {"gs_rel_diff_vs_ceres", f.has_ceres ? json(f.nlopt_vs_ceres_gs_rel) : json(nullptr)},
                  {"kappa_rel_diff_vs_ceres", f.has_ceres ? json(f.nlopt_vs_ceres_kappa_rel) : json(nullptr)},
                  {"chi2_diff_vs_ceres", f.has_ceres ? json(f.nlopt_vs_ceres_chi2) : json(nullptr)}};
  return j;
}

}  // namespace pcrit::calib
