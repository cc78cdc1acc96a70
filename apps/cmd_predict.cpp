// pcrit predict: one ΔP_c from the chosen model, for scripts and for checking one design.
#include <chrono>
#include <cstdio>

#include "apps/calibration_options.hpp"
#include "apps/cli_common.hpp"
#include "calibration/surrogate_table.hpp"
#include "calibration/surrogate_validation.hpp"
#include "solver/common/errors.hpp"
#include "solver/scene/scene_fields.hpp"

namespace pcrit::cli {

Command register_predict(CLI::App& app) {
  auto* sub = app.add_subcommand(
      "predict",
      "Predict the critical pressure ΔP_c [Pa] of one design (T, w) for a cell of modulus G_s and bending modulus κ "
      "(scene keys --t-um --w-um --gs-n-per-m --kappa-j) with the surrogate table, the SPH model or the "
      "Young–Laplace baseline.");
  auto scene = std::make_shared<Scene>();
  auto choice = std::make_shared<calib::ModelChoice>();
  auto json_path = std::make_shared<std::string>();
  add_scene_options(sub, scene);
  add_json_option(sub, *json_path);
  add_model_options(sub, choice, {"surrogate", "sph", "quasi-static", "young-laplace"}, true);
  auto check_table = std::make_shared<bool>(false);
  sub->add_flag("--check-table", *check_table,
                "instead of predicting: report the --table's interpolation error at held-back nodes (every other "
                "interior node of one axis at a time dropped and re-predicted)");
  return {sub, [scene, choice, json_path, check_table]() {
            const auto t0 = std::chrono::steady_clock::now();
            validate_scene(*scene);
            if (*check_table) {
              if (choice->table_paths.size() > 1)
                throw InputError("--check-table: needs one --table or none (the default; it checks one table's "
                                 "interpolation; got " + std::to_string(choice->table_paths.size()) + ")");
              const auto loaded = calib::surrogate_tables(*choice);
              const nlohmann::json tables = report_tables(*choice, loaded);
              const calib::SurrogateTable& table = loaded.front().table;
              nlohmann::json axes = nlohmann::json::array();
              for (const auto& e : calib::holdout_errors(table, scene->membrane.shape.r0_m)) {
                std::printf("%-10s held out %4d nodes: max |rel. error| %.3e (at t %.4g, w %.4g, kappa_hat %.4g), rms %.3e\n",
                            e.axis.c_str(), e.n_held_out, e.max_rel, e.worst_t_hat, e.worst_w_hat, e.worst_kappa_hat,
                            e.rms_rel);
                if (e.n_censored_skipped > 0)
                  std::printf("%-10s %d held-out node(s) not scored: censored, or only a bound when re-predicted\n", "",
                              e.n_censored_skipped);
                axes.push_back({{"axis", e.axis}, {"n_held_out", e.n_held_out}, {"max_rel_error", e.max_rel},
                                {"rms_rel_error", e.rms_rel}, {"n_censored_skipped", e.n_censored_skipped}});
              }
              nlohmann::json j = {{"holdout", axes}};
              j.update(tables);
              write_json(*json_path, j);
              return 0;
            }
            auto model = calib::make_model(*choice, *scene);
            const calib::DesignPoint p{scene->geometry.t_m, scene->geometry.w_m, scene->membrane.gs_n_per_m,
                                       scene->membrane.kappa_j};
            const calib::Prediction r = model->predict(p);
            if (r.has_note()) std::fprintf(stderr, "pcrit: warning: %s\n", r.note.c_str());
            std::printf("dp_c_pa %s%.6g  (model %s, T = %.4g µm, w = %.4g µm, G_s = %.4g N/m, κ = %.4g J)\n",
                        r.censored ? "≥ " : "", r.dp_c_pa,
                        model->name().c_str(), p.t_m * 1e6, p.w_m * 1e6, p.gs_n_per_m, p.kappa_j);
            nlohmann::json j = {{"model", model->name()},
                                {"t_m", p.t_m},
                                {"w_m", p.w_m},
                                {"gs_n_per_m", p.gs_n_per_m},
                                {"kappa_j", p.kappa_j},
                                // Censored: no critical pressure, only its lower bound (a script must not
                                // read the bound as a value).
                                {"dp_c_pa", r.censored ? nlohmann::json(nullptr) : nlohmann::json(r.dp_c_pa)},
                                {"censored", r.censored},
                                {"dp_c_lower_bound_pa", r.censored ? nlohmann::json(r.dp_c_pa) : nlohmann::json(nullptr)},
                                {"outside_table_distance", r.outside_distance},
                                {"warning", r.note}};
            if (choice->name == "young-laplace") j["tension_n_per_m"] = choice->tension_n_per_m;
            j.update(report_tables(*choice));
            if (choice->name == "surrogate") {
              // With several tables: the one that answered (a seam between resolutions is a step).
              const std::string used = model->source_at(p.t_m, p.w_m);
              if (!used.empty()) j["table_used"] = used;
            }
            j["wall_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            write_json(*json_path, j);
            return 0;
          }};
}

}  // namespace pcrit::cli
