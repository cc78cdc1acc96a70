// pcrit isostiffness: ΔP_c against w at fixed T for several G_s (paper Fig. 5 style), CSV + PNG.
#include <chrono>
#include <cstdio>

#include "apps/calibration_options.hpp"
#include "apps/cli_common.hpp"
#include "calibration/isostiffness.hpp"
#include "solver/common/errors.hpp"
#include "solver/scene/scene_fields.hpp"

namespace pcrit::cli {

Command register_isostiffness(CLI::App& app) {
  auto* sub = app.add_subcommand(
      "isostiffness",
      "Iso-stiffness curves: ΔP_c against w at the scene's T (--t-um) for each G_s of --gs-list, κ from --kappa-j; "
      "read a cell's stiffness off one measurement.");
  auto scene = std::make_shared<Scene>();
  auto choice = std::make_shared<calib::ModelChoice>();
  auto json_path = std::make_shared<std::string>();
  auto csv_path = std::make_shared<std::string>();
  auto png_path = std::make_shared<std::string>();
  auto gs_list = std::make_shared<std::vector<double>>(std::vector<double>{5.3e-6, 16e-6, 21e-6, 53e-6});
  auto w_range = std::make_shared<std::vector<double>>(std::vector<double>{1.7, 3.2});
  auto n_w = std::make_shared<int>(31);
  add_scene_options(sub, scene);
  add_json_option(sub, *json_path);
  add_model_options(sub, choice, {"surrogate", "sph", "quasi-static"}, false);
  sub->add_option("--gs-list", *gs_list, "shear moduli G_s [N/m], one curve each")
      ->check(CLI::Range(1e-8, 1e-3))
      ->capture_default_str();
  add_range_option(sub, "--w-range", *w_range, "range of w: lo hi [µm]");
  sub->add_option("--n-w", *n_w, "points per curve")->check(CLI::Range(2, 1001))->capture_default_str();
  sub->add_option("--csv", *csv_path, "write the curves as CSV (w_um, one dp_c_pa column per G_s)");
  sub->add_option("--png", *png_path, "plot the curves (PNG via gnuplot; needs --csv)");
  return {sub, [scene, choice, json_path, csv_path, png_path, gs_list, w_range, n_w]() {
            const auto t0 = std::chrono::steady_clock::now();
            validate_scene(*scene);
            if (!png_path->empty() && csv_path->empty()) throw InputError("--png: needs --csv (the plotted data)");
            auto model = calib::make_model(*choice, *scene);
            const nlohmann::json tables = report_tables(*choice);
            const auto c = calib::isostiffness_curves(*model, scene->geometry.t_m, scene->membrane.kappa_j, *gs_list,
                                                      (*w_range)[0] * 1e-6, (*w_range)[1] * 1e-6, *n_w);
            std::printf("%8s", "w [µm]");
            for (double g : c.gs_n_per_m) std::printf("  G=%6.3g µN/m", g * 1e6);
            std::printf("   (ΔP_c [Pa], T = %.3g µm)\n", c.t_m * 1e6);
            for (std::size_t j = 0; j < c.w_m.size(); ++j) {
              std::printf("%8.4f", c.w_m[j] * 1e6);
              for (std::size_t k = 0; k < c.gs_n_per_m.size(); ++k)
                std::printf("  %13.4g%s", c.dp_c_pa[k][j], c.censored[k][j] ? ">" : " ");
              std::printf("\n");
            }
            if (c.any_censored()) {
              std::printf("(>: censored, a lower bound: the model's table has a node there where the cell did not pass "
                          "without tearing the membrane)\n");
            }
            if (!csv_path->empty()) calib::write_isostiffness_csv(*csv_path, c, model->name());
            bool plotted = false;
            if (!png_path->empty()) {
              plotted = calib::plot_isostiffness(*png_path, *csv_path, c);
              if (!plotted) std::fprintf(stderr, "pcrit: warning: gnuplot failed; no PNG written to %s\n", png_path->c_str());
            }
            nlohmann::json curves = nlohmann::json::array();
            for (std::size_t k = 0; k < c.gs_n_per_m.size(); ++k)
              curves.push_back({{"gs_n_per_m", c.gs_n_per_m[k]},
                                {"dp_c_pa", c.dp_c_pa[k]},
                                {"censored", std::vector<bool>(c.censored[k].begin(), c.censored[k].end())}});
            nlohmann::json j = {{"model", model->name()}, {"t_m", c.t_m},   {"kappa_j", c.kappa_j},
                                {"w_m", c.w_m},           {"curves", curves}, {"csv", *csv_path},
                                {"png", plotted ? *png_path : std::string()}};
            j.update(tables);
            j["wall_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            write_json(*json_path, j);
            return 0;
          }};
}

}  // namespace pcrit::cli
