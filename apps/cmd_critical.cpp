// pcrit critical: ΔP_c of one scene by bracketed bisection over coupled runs.
#include <chrono>
#include <cstdio>
#include <iostream>

#include "apps/cli_common.hpp"
#include "solver/scene/scene_fields.hpp"
#include "solver/scene/scene_json.hpp"

namespace pcrit::cli {

Command register_critical(CLI::App& app) {
  auto* sub = app.add_subcommand(
      "critical",
      "Critical pressure drop ΔP_c [Pa] of the scene: bracketed bisection on --dp-pa over coupled runs until the "
      "bracket [highest blocked, lowest passed] is narrower than --tol; every run is cached in --db (SQLite).");
  auto scene = std::make_shared<Scene>();
  auto opts = std::make_shared<CriticalCliOptions>();
  auto json_path = std::make_shared<std::string>();
  add_scene_options(sub, scene);
  add_run_options(sub, opts->coupled.run);
  add_critical_options(sub, *opts);
  add_quasi_static_options(sub, opts->quasi_static);
  add_json_option(sub, *json_path);
  return {sub, [=]() {
            validate_scene(*scene);
            finish_critical_options(*opts);
            const auto t0 = std::chrono::steady_clock::now();
            const EvaluatorFactory factory = evaluator_factory(*opts);
            const CriticalResult r =
                critical_pressure(*scene, opts->critical, factory, [](const Evaluation& e, const CriticalResult& s) {
                  print_evaluation(e, s);
                });
            const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            nlohmann::json j = to_json(r);
            j["wall_s"] = wall;
            j["scene"] = scene_to_json(*scene);
            j["run_options"] = factory.run_options;
            write_json(*json_path, j);
            if (r.converged)
              std::printf("ΔP_c = %.4f Pa (bracket [%.4f, %.4f] Pa, %zu evaluations, %.1f s)\n", r.dp_c_pa, r.lo_pa,
                          r.hi_pa, r.evaluations.size(), wall);
            else
              std::printf("ΔP_c not converged (%s): bracket [%.4f, %.4f] Pa after %zu evaluations\n",
                          r.status.c_str(), r.lo_pa, r.hi_pa, r.evaluations.size());
            return 0;
          }};
}

}  // namespace pcrit::cli
