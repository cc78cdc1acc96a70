// pcrit young-laplace: the Young–Laplace baseline (Ma et al., paper Eq. (1)): predict ΔP_c from a
// cortical tension, or fit T_c per group of a measured-data file with a 95 % interval.
#include <chrono>
#include <cstdio>

#include "apps/calibration_options.hpp"
#include "apps/cli_common.hpp"
#include "calibration/measurements.hpp"
#include "calibration/young_laplace.hpp"
#include "solver/common/errors.hpp"
#include "solver/scene/scene_fields.hpp"

namespace pcrit::cli {

Command register_young_laplace(CLI::App& app) {
  auto* sub = app.add_subcommand(
      "young-laplace",
      "Young–Laplace baseline ΔP_c = T_c (2/w + 2/T − 2/R_b,rear): predict ΔP_c at --t-um/--w-um from "
      "--tension-n-per-m, or fit T_c per group from --data (CSV t_um,w_um,dp_c_pa,sigma_pa,group,source).");
  auto scene = std::make_shared<Scene>();
  auto choice = std::make_shared<calib::ModelChoice>();
  auto json_path = std::make_shared<std::string>();
  auto data_path = std::make_shared<std::string>();
  add_scene_options(sub, scene);
  add_json_option(sub, *json_path);
  add_young_laplace_options(sub, choice);
  sub->add_option("--data", *data_path, "measured ΔP_c (CSV t_um,w_um,dp_c_pa,sigma_pa,group,source): fit T_c per group")
      ->check(CLI::ExistingFile);
  return {sub, [scene, choice, json_path, data_path]() {
            const auto t0 = std::chrono::steady_clock::now();
            validate_scene(*scene);
            const double rear = choice->rear_radius_m > 0.0 ? choice->rear_radius_m : scene->membrane.shape.r0_m;
            nlohmann::json j = {{"rear_radius_m", rear}};
            if (data_path->empty() == (choice->tension_n_per_m <= 0.0))
              throw InputError("young-laplace: give exactly one of --tension-n-per-m (predict) or --data (fit)");
            if (!data_path->empty()) {
              nlohmann::json groups = nlohmann::json::array();
              for (const auto& [name, pts] : calib::group_measurements(calib::load_measurements(*data_path))) {
                const auto fit = calib::fit_young_laplace(pts, rear);
                std::printf("%-12s n = %3d  T_c = %.4g N/m  95%% CI [%.4g, %.4g] (σ only; widened by √χ²_red: [%.4g, %.4g])  "
                            "WRSS = %.4g, χ²/(n−1) = %.3g\n",
                            name.c_str(), fit.n_points, fit.tension_n_per_m, fit.tension_ci95_n_per_m[0],
                            fit.tension_ci95_n_per_m[1], fit.tension_ci95_scaled_n_per_m[0],
                            fit.tension_ci95_scaled_n_per_m[1], fit.wrss, fit.reduced_chi2);
                groups.push_back({{"group", name},
                                  {"n_points", fit.n_points},
                                  {"yl_tension_n_per_m", fit.tension_n_per_m},
                                  {"yl_tension_se_n_per_m", fit.tension_se_n_per_m},
                                  {"yl_tension_ci95_n_per_m", {fit.tension_ci95_n_per_m[0], fit.tension_ci95_n_per_m[1]}},
                                  {"yl_tension_ci95_scaled_n_per_m",
                                   {fit.tension_ci95_scaled_n_per_m[0], fit.tension_ci95_scaled_n_per_m[1]}},
                                  {"reduced_chi2", fit.reduced_chi2},
                                  {"wrss_young_laplace", fit.wrss},
                                  {"residuals_pa", fit.residuals_pa}});
              }
              j["groups"] = groups;
            } else {
              const double k = calib::young_laplace_curvature_per_m(scene->geometry.t_m, scene->geometry.w_m, rear);
              const double dp = choice->tension_n_per_m * k;
              std::printf("dp_c_pa %.6g  (T_c = %.4g N/m, 1/R_a − 1/R_b = %.5g 1/µm)\n", dp, choice->tension_n_per_m,
                          k * 1e-6);
              j.update({{"t_m", scene->geometry.t_m},
                        {"w_m", scene->geometry.w_m},
                        {"tension_n_per_m", choice->tension_n_per_m},
                        {"curvature_difference_per_m", k},
                        {"dp_c_pa", dp}});
            }
            j["wall_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            write_json(*json_path, j);
            return 0;
          }};
}

}  // namespace pcrit::cli
