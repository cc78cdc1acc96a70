// pcrit quasi-static: ΔP_c of the membrane alone pushed through the funnel by a pressure step
// across its seal (no fluid): seconds instead of SPH runs, and a reference for the coupled model.
#include <chrono>
#include <cmath>
#include <cstdio>

#include "apps/cli_common.hpp"
#include "solver/common/errors.hpp"
#include "solver/io/vtk_writer.hpp"
#include "solver/quasistatic/quasi_static_push.hpp"
#include "solver/scene/scene_fields.hpp"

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
      "side walls and brought to equilibrium at each ΔP (FIRE), ΔP raised in steps from the previous "
      "equilibrium, then bisected. A reference for the SPH model (docs/model.md, Quasi-static push).");
  auto scene = std::make_shared<Scene>();
  auto json_path = std::make_shared<std::string>();
  auto vtk_path = std::make_shared<std::string>();
  auto o = std::make_shared<QuasiStaticOptions>();
  add_scene_options(sub, scene);
  add_json_option(sub, *json_path);
  sub->add_option("--dp-step-pa", o->dp_step_pa, "loading increment of ΔP [Pa]")
      ->check(CLI::Range(0.01, 20.0))
      ->capture_default_str();
  sub->add_option("--dp-max-pa", o->dp_max_pa, "largest ΔP tried [Pa]")->check(CLI::Range(0.1, 1000.0))->capture_default_str();
  sub->add_option("--tol", o->rel_tol, "bisection stops when (hi − lo)/hi is below this [1]")
      ->check(CLI::Range(1e-4, 0.5))
      ->capture_default_str();
  sub->add_option("--seal-margin-over-d", o->seal_margin_over_d,
                  "a side gap below r_c + this · d counts as sealed (no leak) [d]")
      ->check(CLI::Range(0.0, 2.0))
      ->capture_default_str();
  sub->add_option("--wall-range-over-d", o->wall.range_over_d, "membrane–wall repulsion range [d] (paper: 1)")
      ->check(CLI::Range(0.05, 2.0))
      ->capture_default_str();
  sub->add_option("--vtk", *vtk_path, "write the highest blocked equilibrium to this .vtp file");
  return {sub, [scene, json_path, vtk_path, o]() {
            validate_scene(*scene);
            if (o->dp_step_pa > o->dp_max_pa) throw InputError("--dp-step-pa must not exceed --dp-max-pa");
            const auto t0 = std::chrono::steady_clock::now();
            const QuasiStaticPush push(*scene, *o);
            std::fprintf(stderr, "quasi-static: %zu vertices, r_c = %.3f µm\n", push.membrane().vertex_count(),
                         push.wall_range_m() / kUm);
            const QuasiStaticCritical r = push.critical([](const QuasiStaticState& s) {
              std::printf("ΔP = %7.3f Pa  %-9s front %.2f µm  rear %.2f µm  seal %.2f µm  upstream %.3f  strain %.2f  "
                          "(%d steps%s)\n",
                          s.dp_pa, to_string(s.outcome), s.front_x_m / kUm, s.rear_x_m / kUm, s.seal_x_m / kUm,
                          s.upstream_volume_fraction, s.max_strain, s.evaluations, s.stalled ? ", stalled" : "");
              std::fflush(stdout);
            });
            nlohmann::json path = nlohmann::json::array();
            for (const auto& s : r.path) path.push_back(state_json(s));
            const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            if (r.dp_c_pa)
              std::printf("ΔP_c = %.3f Pa (bracket [%.3f, %.3f] Pa), %.1f s\n", *r.dp_c_pa, r.bracket_lo_pa,
                          r.bracket_hi_pa, wall_s);
            else
              std::printf("no passage up to %.1f Pa (%.1f s)\n", o->dp_max_pa, wall_s);
            nlohmann::json j = {
                {"dp_c_pa", r.dp_c_pa ? nlohmann::json(*r.dp_c_pa) : nlohmann::json(nullptr)},
                {"bracket_pa", {r.bracket_lo_pa, r.bracket_hi_pa}},
                {"evaluations", path},
                {"wall_s", wall_s},
                {"gs_n_per_m", scene->membrane.gs_n_per_m},
                {"kappa_j", scene->membrane.kappa_j},
                {"t_um", scene->geometry.t_m / kUm},
                {"w_um", scene->geometry.w_m / kUm},
                {"d_over_r0", scene->d_over_r0},
                {"seal_margin_over_d", o->seal_margin_over_d},
            };
            write_json(*json_path, j);
            if (!vtk_path->empty() && r.highest_blocked) {
              VtpData v;
              v.points_m = r.highest_blocked->x_m;
              v.triangles = push.membrane().mesh().triangles;
              write_vtp(*vtk_path, v);
            }
            return 0;
          }};
}

}  // namespace pcrit::cli
