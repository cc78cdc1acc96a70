// pcrit quasi-static: ΔP_c of the membrane alone pushed through the funnel by a pressure step
// across its seal (no fluid): seconds instead of SPH runs, and a reference for the coupled model.
#include <chrono>
#include <cmath>
#include <cstdio>

#include "apps/cli_common.hpp"
#include "solver/common/errors.hpp"
#include "solver/io/vtk_reader.hpp"
#include "solver/io/vtk_writer.hpp"
#include "solver/quasistatic/quasi_static_push.hpp"
#include "solver/scene/scene_fields.hpp"
#include "solver/scene/scene_json.hpp"

namespace pcrit::cli {

namespace {
nlohmann::json state_json(const QuasiStaticState& s) {
  return {{"dp_pa", s.dp_pa},
          {"outcome", to_string(s.outcome)},
          {"seal_x_um", std::isfinite(s.seal_x_m) ? nlohmann::json(s.seal_x_m / kUm) : nlohmann::json(nullptr)},
          {"front_x_um", s.front_x_m / kUm},
          {"rear_x_um", s.rear_x_m / kUm},
          {"upstream_volume_fraction", s.upstream_volume_fraction},
          {"spring_energy_j", s.energies.spring_j},
          {"bending_energy_j", s.energies.bending_j},
          {"area_energy_j", s.energies.area_j},
          {"volume_energy_j", s.energies.volume_j},
          {"wall_energy_j", s.wall_energy_j},
          {"max_strain", s.max_strain},
          {"area_change", s.area_change},
          {"volume_change", s.volume_change},
          {"fire_steps", s.evaluations},
          {"stalled", s.stalled}};
}
}  // namespace

Command register_quasi_static(CLI::App& app) {
  auto* sub = app.add_subcommand(
      "quasi-static",
      "ΔP_c of the membrane alone (no fluid): the cell is pushed by a pressure step ΔP across its seal with the "
      "side walls and brought to equilibrium (L-BFGS by default, or FIRE: --equilibrium-solver) at each ΔP, raised in steps from the equilibrium below; ΔP_c "
      "by the same bisection as `critical`. `critical --method quasi-static` gives the same number; this command "
      "adds every relaxed state (front, rear, seal, energies) and the highest blocked shape "
      "(docs/model.md, §8).");
  auto scene = std::make_shared<Scene>();
  auto json_path = std::make_shared<std::string>();
  auto vtk_path = std::make_shared<std::string>();
  auto opts = std::make_shared<CriticalCliOptions>();
  opts->method = "quasi-static";
  opts->with_run_options = false;
  add_scene_options(sub, scene);
  add_json_option(sub, *json_path);
  add_critical_options(sub, *opts);
  add_quasi_static_options(sub, opts->quasi_static, true);
  sub->add_option("--vtk", *vtk_path, "write the highest blocked equilibrium to this .vtp file");
  auto start_vtp = std::make_shared<std::string>();
  sub->add_option("--start-vtp", *start_vtp,
                  "start the loading path from this shape (a .vtp of the scene's mesh, e.g. a coupled run's membrane "
                  "frame) instead of the unloaded cell at the taper; with --dp-guess-pa P --dp-step-pa ≥ P the first "
                  "equilibrium is sought at P straight from it")
      ->check(CLI::ExistingFile);
  return {sub, [sub, scene, json_path, vtk_path, opts, start_vtp]() {
            validate_scene(*scene);
            finish_critical_options(*opts, *sub);
            if (!start_vtp->empty()) opts->quasi_static.push.start_x_m = read_vtp_points_m(*start_vtp);
            if (opts->method != "quasi-static") throw InputError("--method: quasi-static is the only model here");
            const auto t0 = std::chrono::steady_clock::now();
            const QuasiStaticPush push(*scene, opts->quasi_static.push);
            std::fprintf(stderr, "quasi-static: %zu vertices, r_c = %.3f µm\n", push.membrane().vertex_count(),
                         push.wall_range_m() / kUm);
            auto states = std::make_shared<std::vector<QuasiStaticState>>();
            CriticalCliOptions o = *opts;
            o.quasi_static.on_state = [states](const QuasiStaticState& s) {
              std::printf("ΔP = %7.3f Pa  %-9s front %.2f µm  rear %.2f µm  seal %.2f µm  upstream %.3f  strain %.2f  "
                          "(%d steps%s)\n",
                          s.dp_pa, to_string(s.outcome), s.front_x_m / kUm, s.rear_x_m / kUm, s.seal_x_m / kUm,
                          s.upstream_volume_fraction, s.max_strain, s.evaluations, s.stalled ? ", stalled" : "");
              std::fflush(stdout);
              states->push_back(s);
            };
            const EvaluatorFactory factory = evaluator_factory(o);
            const CriticalResult r = critical_pressure(*scene, o.critical, factory);
            const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            if (r.converged)
              std::printf("ΔP_c = %.3f Pa (bracket [%.3f, %.3f] Pa), %.1f s\n", r.dp_c_pa, r.lo_pa, r.hi_pa, wall_s);
            else
              std::printf("ΔP_c not converged (%s): bracket [%.3f, %.3f] Pa, %.1f s\n", r.status.c_str(), r.lo_pa,
                          r.hi_pa, wall_s);
            nlohmann::json path = nlohmann::json::array();
            const QuasiStaticState* highest_blocked = nullptr;
            for (const auto& s : *states) {
              path.push_back(state_json(s));
              if (s.outcome == QuasiStaticOutcome::Blocked && (!highest_blocked || s.dp_pa > highest_blocked->dp_pa))
                highest_blocked = &s;
            }
            nlohmann::json j = to_json(r);
            j["states"] = path;
            j["wall_s"] = wall_s;
            j["scene"] = scene_to_json(*scene);
            j["run_options"] = factory.run_options;
            write_json(*json_path, j);
            if (!vtk_path->empty() && highest_blocked) {
              VtpData v;
              v.points_m = highest_blocked->x_m;
              v.triangles = push.membrane().mesh().triangles;
              write_vtp(*vtk_path, v);
            }
            return 0;
          }};
}

}  // namespace pcrit::cli
