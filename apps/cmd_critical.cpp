// pcrit critical: ΔP_c of one scene by bracketed bisection over coupled runs.
#include <chrono>
#include <cstdio>
#include <iostream>

#include "apps/cli_common.hpp"
#include "solver/common/errors.hpp"
#include "solver/critical/replicas.hpp"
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
  auto replicas = std::make_shared<int>(0);  // 0: 5 with --method quasi-static, 1 with sph
  add_scene_options(sub, scene);
  add_run_options(sub, opts->coupled.run);
  add_critical_options(sub, *opts);
  add_quasi_static_options(sub, opts->quasi_static);
  sub->add_option("--replicas", *replicas,
                  "quasi-static: ΔP_c with the cell's mesh turned by k · 90°/N about its axis, k = 0 … N−1; prints "
                  "their mean and its standard error dp_c_error_pa, the mesh's share of the error at this d "
                  "(docs/model.md, \"The static threshold\"); default 5 with --method quasi-static, 1 with sph")
      ->check(CLI::Range(1, 32))->group("Quasi-static push");
  sub->add_option("--points-at-once", opts->critical.bisection.points_at_once,
                  "2: once the bracket stands, decide its two thirds at once, each in its own process on one thread "
                  "(two cores: the bracket falls to a third a round); needs independent runs (no --warm-start; "
                  "--cold-ramp with --method quasi-static)")
      ->check(CLI::Range(1, 2))->capture_default_str()->group("Bisection");
  add_json_option(sub, *json_path);
  return {sub, [=]() {
            validate_scene(*scene);
            finish_critical_options(*opts, *sub);
            if (opts->critical.bisection.points_at_once > 1) {
              if (opts->method == "quasi-static" && opts->quasi_static.warm_start)
                throw InputError("--points-at-once 2 with --method quasi-static needs --cold-ramp: from the equilibrium "
                                 "below, an outcome depends on the evaluations before it (allowed: 1 without --cold-ramp)");
              if (opts->method != "quasi-static" && opts->coupled.warm_start)
                throw InputError("--points-at-once 2 and --warm-start: a run in its own process cannot start from "
                                 "another's blocked state (allowed: 1 with --warm-start)");
            }
            if (*replicas == 0) *replicas = opts->method == "quasi-static" ? 5 : 1;
            if (*replicas > 1 && opts->method != "quasi-static")
              throw InputError("--replicas: above 1 only with --method quasi-static (allowed: 1 with --method sph)");
            const auto t0 = std::chrono::steady_clock::now();
            const auto progress = [](const Evaluation& e, const CriticalResult& s) { print_evaluation(e, s); };
            const ReplicatedCritical rep =
                critical_pressure_replicas(*scene, opts->critical, evaluator_factory(*opts), *replicas, progress);
            const CriticalResult& r = rep.runs.front();
            const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            nlohmann::json j = to_json(r);  // the unturned mesh's bisection: its bracket and evaluations
            j["wall_s"] = wall;
            j["scene"] = scene_to_json(*scene);
            j["run_options"] = evaluator_factory(*opts).run_options;
            if (*replicas > 1) {
              j.update(to_json(rep));
              j["dp_c_pa"] = rep.mean_pa;
              j["converged"] = rep.converged == *replicas;
            } else {
              j["dp_c_error_pa"] = nullptr;  // one orientation says nothing of the mesh's scatter
            }
            write_json(*json_path, j);
            if (*replicas > 1) {
              for (std::size_t k = 0; k < rep.runs.size(); ++k)
                std::printf("  turn %5.1f°: %s %.4f Pa\n", rep.rotation_deg[k], rep.runs[k].status.c_str(),
                            rep.runs[k].dp_c_pa);
              std::printf("ΔP_c = %.4f ± %.4f Pa (mean ± standard error over %d of %d mesh turns; sd %.4f Pa; %.1f s)\n",
                          rep.mean_pa, rep.error_pa, rep.converged, *replicas, rep.sd_pa, wall);
            } else if (r.converged) {
              std::printf("ΔP_c = %.4f Pa (bracket [%.4f, %.4f] Pa, %zu evaluations, %.1f s)\n", r.dp_c_pa, r.lo_pa,
                          r.hi_pa, r.evaluations.size(), wall);
            } else {
              std::printf("ΔP_c not converged (%s): bracket [%.4f, %.4f] Pa after %zu evaluations\n",
                          r.status.c_str(), r.lo_pa, r.hi_pa, r.evaluations.size());
            }
            if (r.density_scale > 0)
              std::printf("  every run of the bracket at density scale %.4g: Re ≤ %.3g, Ma ≤ %.3g (measured)\n",
                          r.density_scale, j["max_reynolds"].get<double>(), j["max_mach"].get<double>());
            return 0;
          }};
}

}  // namespace pcrit::cli
