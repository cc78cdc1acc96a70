// pcrit flow: the scene's funnel without a cell, driven by ΔP, run to steady state (SPH).
#include <cstdio>
#include <memory>

#include "apps/cli_common.hpp"
#include "solver/common/errors.hpp"
#include "solver/scene/scene_fields.hpp"
#include "solver/sph/flow_runner.hpp"

namespace pcrit::cli {

Command register_flow(CLI::App& app) {
  auto* sub = app.add_subcommand(
      "flow",
      "Run the funnel of the scene without a cell to steady state (weakly compressible SPH; docs/model.md) and report "
      "the flow rate [m³/s] through several cross-sections, the peak velocity, Re, Ma and the time step.");
  auto scene = std::make_shared<Scene>();
  auto json_path = std::make_shared<std::string>();
  auto opt = std::make_shared<sph::FlowRunOptions>();
  add_scene_options(sub, scene);
  add_json_option(sub, *json_path);
  auto history_path = std::make_shared<std::string>();
  sub->add_option("--steady-tol", opt->steady_tol,
                  "relative difference of the mean flux between two consecutive averaging windows that counts as steady [1]")
      ->check(CLI::Range(1e-6, 0.1))->capture_default_str();
  sub->add_option("--window-travel-h", opt->window_travel_h,
                  "averaging window: at least the time the fastest particle takes to travel this many smoothing lengths [1]")
      ->check(CLI::Range(0.0, 1000.0))->capture_default_str();
  sub->add_option("--fixed-windows", opt->fixed_windows,
                  "run exactly this many averaging windows and report the last (0: until two consecutive windows agree)")
      ->check(CLI::Range(0, 10000))->capture_default_str();
  sub->add_option("--history", *history_path, "write the flow rate and peak velocity at every sample as CSV to this file");
  sub->add_option("--max-steps", opt->max_steps, "step limit (the run reports steady = false if reached)")
      ->check(CLI::Range(1L, 100000000L))->capture_default_str();
  sub->add_option("--sections", opt->sections, "number of cross-sections x = const where the flux is measured")
      ->check(CLI::Range(1, 1000))->capture_default_str();
  return {sub, [scene, json_path, opt, history_path]() {
            validate_scene(*scene);
            sph::FlowSetup setup = sph::make_funnel_flow(*scene);
            opt->show_progress = true;
            // The history is written as the run goes (closed on any exit), so a run stopped by
            // a numerical failure or Ctrl-C keeps the rows it made.
            std::unique_ptr<std::FILE, int (*)(std::FILE*)> history(nullptr, &std::fclose);
            if (!history_path->empty()) {
              history.reset(std::fopen(history_path->c_str(), "w"));
              if (!history) throw pcrit::InputError("cannot write --history file " + *history_path);
              std::fprintf(history.get(), "t_s,flow_rate_m3_per_s,max_velocity_m_per_s\n");
              opt->on_sample = [f = history.get()](double t, double q, double umax) {
                std::fprintf(f, "%.6e,%.6e,%.6e\n", t, q, umax);
              };
            }
            const sph::FlowResult r = sph::run_steady_flow(setup, *opt, scene->fluid.mach_max);
            history.reset();
            std::printf("funnel flow, ΔP = %g Pa, d = %.4f µm: %s after %ld steps (t = %.3g s)\n", scene->dp_pa,
                        scene->spacing_m() * 1e6, r.steady ? "steady" : "NOT steady", r.steps, r.time_s);
            std::printf("  flow rate          %.5g ± %.2g m³/s (hydraulic resistance %.5g Pa·s/m³; mean over the last %.3g s, "
                        "fluctuation %.2g %% r.m.s.)\n",
                        r.flow_rate_m3_per_s, r.flow_rate_sem_m3_per_s, scene->dp_pa / r.flow_rate_m3_per_s, r.window_s,
                        100 * r.flow_rate_fluctuation);
            for (std::size_t k = 0; k < r.section_x_m.size(); ++k)
              std::printf("    x = %6.2f µm    Q = %.5g m³/s\n", r.section_x_m[k] * 1e6, r.section_flow_rates_m3_per_s[k]);
            std::printf("  max velocity       %.4g m/s, Re = %.3g (physical %.3g), Ma = %.3g\n", r.max_velocity_m_per_s,
                        r.reynolds, r.reynolds_physical, r.mach);
            std::printf("  dt                 %.4g s (%s limit; acoustic %.3g, viscous %.3g, force %.3g)\n", r.dt_s,
                        r.dt_limit.c_str(), r.limits.acoustic_s, r.limits.viscous_s, r.limits.force_s);
            std::printf("  particles          %zu (%zu fluid, %zu wall), %.3g particle-steps/s, %.2f s wall\n",
                        r.particles, r.fluid_particles, r.wall_particles, r.particle_steps_per_s, r.wall_s);
            nlohmann::json j = {
                {"dp_pa", scene->dp_pa},
                {"spacing_m", scene->spacing_m()},
                {"steady", r.steady},
                {"flow_rate_m3_per_s", r.flow_rate_m3_per_s},
                {"flow_rate_sem_m3_per_s", r.flow_rate_sem_m3_per_s},
                {"flow_rate_fluctuation", r.flow_rate_fluctuation},
                {"averaging_window_s", r.window_s},
                {"windows", r.windows},
                {"hydraulic_resistance_pa_s_per_m3", scene->dp_pa / r.flow_rate_m3_per_s},
                {"section_x_m", r.section_x_m},
                {"section_flow_rates_m3_per_s", r.section_flow_rates_m3_per_s},
                {"max_velocity_m_per_s", r.max_velocity_m_per_s},
                {"peak_speed_m_per_s", r.peak_speed_m_per_s},
                {"reynolds", r.reynolds},
                {"reynolds_physical", r.reynolds_physical},
                {"mach", r.mach},
                {"sound_speed_m_per_s", r.sound_speed_m_per_s},
                {"sound_speed_raises", r.sound_speed_raises},
                {"max_density_deviation", r.max_density_deviation},
                {"density_scale", scene->fluid.density_scale},
                {"dt_s", r.dt_s},
                {"dt_limit", r.dt_limit},
                {"dt_limits_s", {{"acoustic", r.limits.acoustic_s}, {"viscous", r.limits.viscous_s}, {"force", r.limits.force_s}}},
                {"relaxation_time_s", r.relaxation_time_s},
                {"simulated_time_s", r.time_s},
                {"steps", r.steps},
                {"particles", r.particles},
                {"fluid_particles", r.fluid_particles},
                {"wall_particles", r.wall_particles},
                {"interactions_per_step", r.interactions_per_step},
                {"wall_s", r.wall_s},
                {"particle_steps_per_s", r.particle_steps_per_s},
            };
            write_json(*json_path, j);
            return 0;
          }};
}

}  // namespace pcrit::cli
