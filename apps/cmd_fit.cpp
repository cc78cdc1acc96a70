// pcrit fit: G_s and κ per group of measured ΔP_c (Ceres and/or NLopt on one weighted objective),
// with 95 % intervals, κ identifiability, the Young–Laplace fit on the same data, WRSS/AIC/BIC
// side by side and a PNG of data against both models.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "apps/calibration_options.hpp"
#include "apps/cli_common.hpp"
#include "solver/common/errors.hpp"
#include "calibration/fit_group.hpp"
#include "calibration/fit_plot.hpp"
#include "solver/scene/scene_fields.hpp"

namespace pcrit::cli {

Command register_fit(CLI::App& app) {
  auto* sub = app.add_subcommand(
      "fit",
      "Fit membrane shear modulus G_s and bending modulus κ per group of measured ΔP_c (CSV "
      "t_um,w_um,dp_c_pa,sigma_pa,group,source) with the surrogate table of SPH results (a fit needs thousands of ΔP_c: --model sph is refused, build the table with `pcrit sweep`); compare with the Young–Laplace fit.");
  auto scene = std::make_shared<Scene>();
  auto choice = std::make_shared<calib::ModelChoice>();
  auto json_path = std::make_shared<std::string>();
  auto data_path = std::make_shared<std::string>();
  auto png_path = std::make_shared<std::string>();
  auto method = std::make_shared<std::string>("both");
  auto model_cv = std::make_shared<double>(0.0);
  add_scene_options(sub, scene);
  add_json_option(sub, *json_path);
  add_model_options(sub, choice, {"surrogate", "sph", "quasi-static"}, false);
  add_young_laplace_options(sub, choice);
  sub->add_option("--data", *data_path, "measured ΔP_c, CSV t_um,w_um,dp_c_pa,sigma_pa,group,source")
      ->check(CLI::ExistingFile)
      ->required();
  sub->add_option("--method", *method, "optimiser: ceres (covariance intervals), nlopt (DIRECT-L then BOBYQA) or both")
      ->check(CLI::IsMember({"ceres", "nlopt", "both"}))
      ->capture_default_str();
  sub->add_option("--model-cv", *model_cv,
                  "relative error of the model's ΔP_c, added in quadrature to every sigma_pa (both models' fits "
                  "and WRSS use the widened σ); for the coupled SPH table, its threshold band (docs/model.md)")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  sub->add_option("--png", *png_path, "plot of data against the fitted model and Young–Laplace (PNG via gnuplot)");
  return {sub, [scene, choice, json_path, data_path, png_path, method, model_cv]() {
            const auto t0 = std::chrono::steady_clock::now();
            validate_scene(*scene);
            const auto data = calib::with_relative_model_error(calib::load_measurements(*data_path), *model_cv);
            if (choice->name == "sph")
              throw InputError(
                  "--model sph: a fit evaluates ΔP_c hundreds of times per data point, each an SPH bisection of "
                  "minutes; build a table with `pcrit sweep` and fit with --model surrogate --table FILE");
            auto model = calib::make_model(*choice, *scene);
            const nlohmann::json tables = report_tables(*choice);
            calib::GroupFitOptions opt;
            opt.method = *method == "ceres" ? calib::FitMethod::Ceres
                         : *method == "nlopt" ? calib::FitMethod::Nlopt
                                              : calib::FitMethod::Both;
            opt.r0_m = scene->membrane.shape.r0_m;
            opt.rear_radius_m = choice->rear_radius_m > 0.0 ? choice->rear_radius_m : opt.r0_m;
            std::vector<calib::GroupFit> fits;
            nlohmann::json groups = nlohmann::json::array();
            for (const auto& [name, pts] : calib::group_measurements(data)) {
              fits.push_back(calib::fit_group(*model, pts, opt));
              const auto& f = fits.back();
              for (const auto& w : f.warnings) std::fprintf(stderr, "pcrit: warning: %s\n", w.c_str());
              std::printf("%s (n = %d)\n", name.c_str(), f.n_points);
              std::printf("  %-6s G_s = %.4g N/m  95%% CI [%.4g, %.4g] (%s)\n", f.primary_method.c_str(), f.gs_n_per_m,
                          f.gs_ci95_n_per_m[0], f.gs_ci95_n_per_m[1], f.gs_ci_method.c_str());
              if (f.kappa_ci95_j)
                std::printf("         κ   = %.4g J    95%% CI [%.4g, %.4g]\n", f.kappa_j, (*f.kappa_ci95_j)[0],
                            (*f.kappa_ci95_j)[1]);
              else
                std::printf("         κ   = %.4g J    %s; profile [%.4g%s, %.4g%s]\n", f.kappa_j, f.kappa_note.c_str(),
                            f.kappa_profile_ci95_j[0], f.kappa_profile_lo_open ? " (table edge)" : "",
                            f.kappa_profile_ci95_j[1], f.kappa_profile_hi_open ? " (table edge)" : "");
              if (f.has_nlopt && f.has_ceres)
                std::printf("  nlopt  G_s = %.4g N/m (%+.2e rel. to Ceres), κ = %.4g J (%+.2e), Δχ² = %+.2e\n",
                            f.nlopt_gs_n_per_m, f.nlopt_vs_ceres_gs_rel, f.nlopt_kappa_j, f.nlopt_vs_ceres_kappa_rel,
                            f.nlopt_vs_ceres_chi2);
              std::printf("  Young–Laplace T_c = %.4g N/m  95%% CI [%.4g, %.4g] (widened by √χ²_red = %.3g: [%.4g, %.4g])\n",
                          f.young_laplace.tension_n_per_m, f.young_laplace.tension_ci95_n_per_m[0],
                          f.young_laplace.tension_ci95_n_per_m[1], std::sqrt(std::max(1.0, f.young_laplace.reduced_chi2)),
                          f.young_laplace.tension_ci95_scaled_n_per_m[0], f.young_laplace.tension_ci95_scaled_n_per_m[1]);
              std::printf("  %-14s WRSS %10.4g  AIC %10.4g  BIC %10.4g\n", model->name().c_str(), f.model_ic.wrss,
                          f.model_ic.aic, f.model_ic.bic);
              std::printf("  %-14s WRSS %10.4g  AIC %10.4g  BIC %10.4g\n", "young-laplace", f.young_laplace_ic.wrss,
                          f.young_laplace_ic.aic, f.young_laplace_ic.bic);
              groups.push_back(calib::to_json(f));
            }
            bool plotted = false;
            if (!png_path->empty()) {
              plotted = calib::plot_fit(*png_path, fits, model->name());
              if (!plotted) std::fprintf(stderr, "pcrit: warning: gnuplot failed; no PNG written to %s\n", png_path->c_str());
            }
            nlohmann::json j = {{"model", model->name()},
                                {"method", *method},
                                {"data", *data_path},
                                {"model_cv", *model_cv},
                                {"r0_m", opt.r0_m},
                                {"groups", groups},
                                {"png", plotted ? *png_path : std::string()}};
            j.update(tables);
            j["wall_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            write_json(*json_path, j);
            return 0;
          }};
}

}  // namespace pcrit::cli
