// pcrit design: the (T, w) that best separates healthy from stiffened cells (docs/model.md, "Design"), with a
// PNG map of the separation measure (defined in calibration/design.hpp).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>

#include "apps/calibration_options.hpp"
#include "apps/cli_common.hpp"
#include "calibration/design.hpp"
#include "calibration/design_plot.hpp"
#include "solver/scene/scene_fields.hpp"

namespace pcrit::cli {

Command register_design(CLI::App& app) {
  auto* sub = app.add_subcommand(
      "design",
      "Choose the funnel (T, w) within bounds that maximises the separation S = (μ_stiff − μ_healthy) / "
      "√(σ_h² + σ_s² + σ_res²) of the two populations' ΔP_c (cell-to-cell CV of G_s and the pressure step "
      "included), with the stiff population's μ + 2σ below --max-dp-pa (NLopt DIRECT-L then COBYLA).");
  auto scene = std::make_shared<Scene>();
  auto choice = std::make_shared<calib::ModelChoice>();
  auto json_path = std::make_shared<std::string>();
  auto png_path = std::make_shared<std::string>();
  auto o = std::make_shared<calib::DesignOptions>();
  auto t_range = std::make_shared<std::vector<double>>(std::vector<double>{2.6, 4.0});
  auto w_range = std::make_shared<std::vector<double>>(std::vector<double>{1.7, 3.2});
  add_scene_options(sub, scene);
  add_json_option(sub, *json_path);
  add_model_options(sub, choice, {"surrogate", "sph", "quasi-static"}, false);
  sub->add_option("--healthy-gs", o->healthy_gs_n_per_m, "healthy population's mean G_s [N/m] (≈ 5.3e-6)")
      ->check(CLI::Range(1e-8, 1e-3))
      ->capture_default_str();
  sub->add_option("--stiff-gs", o->stiff_gs_n_per_m,
                  "stiffened population's mean G_s [N/m] (ring ≈ 16e-6, trophozoite ≈ 21e-6, schizont ≈ 53e-6)")
      ->check(CLI::Range(1e-8, 1e-3))
      ->capture_default_str();
  sub->add_option("--spread-cv", o->spread_cv, "cell-to-cell coefficient of variation of G_s in each population [1]")
      ->check(CLI::Range(0.0, 0.9))
      ->capture_default_str();
  add_range_option(sub, "--t-range", *t_range, "fabrication bounds on T: lo hi [µm]");
  add_range_option(sub, "--w-range", *w_range, "fabrication bounds on w: lo hi [µm]");
  sub->add_option("--max-dp-pa", o->max_dp_pa, "largest pressure drop the device applies [Pa]")
      ->check(CLI::Range(0.01, 1e4))
      ->capture_default_str();
  sub->add_option("--dp-resolution-pa", o->dp_resolution_pa, "pressure step of the controller [Pa] (Ma lab: 0.3)")
      ->check(CLI::Range(0.0, 100.0))
      ->capture_default_str();
  sub->add_option("--map-n", o->map_n, "separation map: grid points per axis")->check(CLI::Range(2, 401))->capture_default_str();
  sub->add_option("--png", *png_path, "PNG map of the separation over (T, w) (gnuplot; data in PNG.dat)");
  return {sub, [scene, choice, json_path, png_path, o, t_range, w_range]() {
            const auto t0 = std::chrono::steady_clock::now();
            validate_scene(*scene);
            o->kappa_j = scene->membrane.kappa_j;
            o->t_lo_m = (*t_range)[0] * 1e-6;
            o->t_hi_m = (*t_range)[1] * 1e-6;
            o->w_lo_m = (*w_range)[0] * 1e-6;
            o->w_hi_m = (*w_range)[1] * 1e-6;
            calib::validate_design_options(*o);
            auto model = calib::make_model(*choice, *scene);
            const nlohmann::json tables = report_tables(*choice);
            const auto r = calib::optimise_design(*model, *o);
            const auto& e = r.optimum;
            for (const auto& w : r.warnings) std::fprintf(stderr, "pcrit: warning: %s: %s\n", model->name().c_str(), w.c_str());
            if (!r.found_feasible)
              std::fprintf(stderr, "pcrit: warning: no (T, w) in the bounds keeps the stiff population below --max-dp-pa"
                                   " where the model has a critical pressure (not censored); reporting the least"
                                   " infeasible point\n");
            std::string bounds;
            for (const auto& b : r.on_bounds) bounds += (bounds.empty() ? " (on the " : "; ") + b;
            if (!bounds.empty()) bounds += ")";
            std::printf("optimum T = %.4f µm, w = %.4f µm%s: separation S = %.4g\n", e.t_m * 1e6, e.w_m * 1e6,
                        bounds.c_str(), e.separation);
            std::printf("  healthy ΔP_c = %.4g ± %.3g Pa, stiff ΔP_c = %.4g ± %.3g Pa, resolution σ = %.3g Pa\n",
                        e.dp_c_healthy_pa, e.sd_healthy_pa, e.dp_c_stiff_pa, e.sd_stiff_pa, e.sd_resolution_pa);
            bool plotted = false;
            if (!png_path->empty()) {
              plotted = calib::plot_design_map(*png_path, r, *o);
              if (!plotted) std::fprintf(stderr, "pcrit: warning: gnuplot failed; no PNG written to %s\n", png_path->c_str());
            }
            nlohmann::json j = {{"model", model->name()},
                                {"t_um", e.t_m * 1e6},
                                {"w_um", e.w_m * 1e6},
                                {"dp_c_healthy_pa", e.dp_c_healthy_pa},
                                {"dp_c_stiff_pa", e.dp_c_stiff_pa},
                                {"sd_healthy_pa", e.sd_healthy_pa},
                                {"sd_stiff_pa", e.sd_stiff_pa},
                                {"sd_resolution_pa", e.sd_resolution_pa},
                                {"separation", e.separation},
                                {"feasible", r.found_feasible},
                                {"constraint_pa", e.constraint_pa},
                                {"censored", e.censored},
                                {"map_censored_points",
                                 std::count_if(r.map.begin(), r.map.end(), [](const auto& m) { return m.censored; })},
                                {"evaluations", r.evaluations},
                                {"healthy_gs_n_per_m", o->healthy_gs_n_per_m},
                                {"stiff_gs_n_per_m", o->stiff_gs_n_per_m},
                                {"spread_cv", o->spread_cv},
                                {"kappa_j", o->kappa_j},
                                {"max_dp_pa", o->max_dp_pa},
                                {"dp_resolution_pa", o->dp_resolution_pa},
                                {"measure", "(mu_stiff - mu_healthy) / sqrt(sd_h^2 + sd_s^2 + (step/sqrt 12)^2), "
                                            "subject to mu_stiff + 2 sd_s <= max_dp_pa"},
                                {"warnings", r.warnings},
                                {"on_bounds", r.on_bounds},
                                {"png", plotted ? *png_path : std::string()}};
            // With several tables: the one that answers at the optimum (a seam is a step in the map).
            const std::string used = model->source_at(e.t_m, e.w_m);
            if (!used.empty()) j["table_used"] = used;
            j.update(tables);
            j["wall_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            write_json(*json_path, j);
            return 0;
          }};
}

}  // namespace pcrit::cli
