// Options of the coupled run shared by simulate, critical and sweep.
#include "apps/cli_common.hpp"
#include "solver/common/format.hpp"

namespace pcrit::cli {

void add_wall_range_options(CLI::App* sub, MembraneWallRule& w, const std::string& group, double max_over_d) {
  sub->add_option("--wall-range-over-d", w.range_over_d, "membrane–wall repulsion range [d] (paper: 1)")
      ->check(CLI::Range(0.05, max_over_d))->capture_default_str()->group(group);
  sub->add_option_function<double>(
         "--wall-range-max-um", [&w](double v) { w.max_range_m = v * 1e-6; },
         "largest membrane–wall repulsion range [µm], whatever d")
      ->default_str(short_number(w.max_range_m * 1e6))
      ->check(CLI::Range(0.001, 2.0))->group(group);
}

void add_run_options(CLI::App* sub, RunOptions& r) {
  const std::string g = "Run";
  sub->add_option("--t-max-s", r.t_max_s, "simulated time limit [s]; neither passed nor blocked by then: undecided")
      ->check(CLI::Range(1e-4, 100.0))->capture_default_str()->group(g);
  sub->add_option("--ramp-over-tau", r.ramp_over_tau, "body-force ramp time [τ = μ_out R0/G_s]")
      ->check(CLI::Range(0.0, 100.0))->capture_default_str()->group(g);
  sub->add_option("--fluid-wall-spring-ramp", r.ramp_fluid_wall_spring,
                  "ramp the fluid–wall spring over max(body-force ramp, d/u_est) (true), or full k from t = 0 (false)")
      ->capture_default_str()->group(g);
  sub->add_option("--block-window-over-tau", r.block_window_over_tau,
                  "window over which a stopped cell is judged blocked (observation rule: the time the cell is watched "
                  "from its front's entry into the taper) [τ_cell = max(μ_in, μ_out) R0/G_s]")
      ->check(CLI::Range(1.0, 1000.0))->capture_default_str()->group(g);
  sub->add_option("--block-displacement-over-r0", r.block_displacement_over_r0,
                  "centre displacement over the window below which the cell has stopped [R0]")
      ->check(CLI::Range(1e-5, 0.5))->capture_default_str()->group(g);
  sub->add_option("--block-rule", r.block_rule,
                  "how a blocked cell is told: displacement (the centre moved less than --block-displacement-over-r0 "
                  "over the window), noise-floor (the centre's least-squares drift over the window is within "
                  "--block-noise-z standard errors of zero, from the centre's jitter as the run measures it: the r.m.s. "
                  "residual of a quadratic over each 5 τ of samples, the median over the window) or observation (not "
                  "passed one window after the front entered the taper: ΔP_c for that observation time)")
      ->transform(CLI::CheckedTransformer(std::map<std::string, BlockRule>{{"displacement", BlockRule::Displacement},
                                                                           {"noise-floor", BlockRule::NoiseFloor},
                                                                           {"observation", BlockRule::Observation}}))
      ->default_str(to_string(r.block_rule))
      ->group(g);
  sub->add_option("--block-noise-z", r.block_noise_z,
                  "noise-floor rule: the drift counts as zero within this many of its standard errors [1]")
      ->check(CLI::Range(0.5, 100.0))->capture_default_str()->group(g);
  sub->add_option_function<double>(
         "--block-probe-um", [&r](double v) { r.block_probe_m = v * 1e-6; },
         "probe of the rest state [µm] (0: off): a cell that comes to rest in the funnel is moved this far "
         "sideways, away from the midline, and judged again over a new window (blocked only if it rests again); "
         "keep it below the membrane–wall repulsion range (--wall-range-max-um, 0.1 µm by default), or it pushes the membrane "
         "into the wall on that side")
      ->default_str(short_number(r.block_probe_m * 1e6))
      ->check(CLI::Range(0.0, 1.0))->group(g);
  sub->add_option("--sample-interval-over-tau", r.sample_interval_over_tau,
                  "trajectory sampling and outcome checks [τ]")
      ->check(CLI::Range(0.01, 10.0))->capture_default_str()->group(g);
  sub->add_option("--substep-safety", r.substep_safety, "membrane sub-step as a fraction of the Verlet limit 2/ω [1]")
      ->check(CLI::Range(0.01, 0.95))->capture_default_str()->group(g);
  add_wall_range_options(sub, r.coupling.wall, g, 3.0);
  sub->add_option_function<double>(
         "--cell-offset-y-um", [&r](double v) { r.coupling.cell_offset_y_m = v * 1e-6; },
         "lateral offset of the cell's start from the chamber's midline [µm] (0: centred, the paper's; "
         "|offset| is bounded by the chamber's half-width less the cell's radius and one spacing)")
      ->default_str(short_number(r.coupling.cell_offset_y_m * 1e6))
      ->group(g);
  sub->add_option_function<double>(
         "--cell-start-x-um", [&r](double v) { r.coupling.cell_start_x_m = v * 1e-6; },
         "x of the cell's centre at the start [µm] (unset: the chamber's centre, the paper's): further down the "
         "chamber, nearer the taper, the run skips part of the approach; the cell must start one spacing clear of "
         "the side walls with its rear at x >= 0")
      ->check(CLI::Range(0.0, 1e3))
      ->group(g);
  sub->add_option("--membrane-wall-contact", r.coupling.membrane_wall_contact,
                  "sph: membrane particles also feel the wall particles' SPH forces (stay ≈ d/2 off the wall); "
                  "repulsion: only the membrane–wall repulsion holds them off")
      ->transform(CLI::CheckedTransformer(std::map<std::string, MembraneWallContact>{
                      {"sph", MembraneWallContact::Sph}, {"repulsion", MembraneWallContact::Repulsion}}))
      ->default_str(to_string(r.coupling.membrane_wall_contact))
      ->group(g);
  sub->add_option("--wall-stiffness-over-ks", r.coupling.wall.stiffness_over_ks,
                  "membrane–wall repulsion stiffness floor [k_s]")
      ->check(CLI::Range(0.1, 1e4))->capture_default_str()->group(g);
  sub->add_option("--wall-stiffness-over-load", r.coupling.wall.stiffness_over_load,
                  "membrane–wall repulsion stiffness from the load [ΔP d² / r_c]")
      ->check(CLI::Range(0.1, 1e4))->capture_default_str()->group(g);
  sub->add_option("--fluid-wall-stiffness-over-load", r.coupling.fluid_wall_stiffness_over_load,
                  "fluid–wall safety repulsion stiffness [ΔP d]")
      ->check(CLI::Range(0.1, 1e4))->capture_default_str()->group(g);
  sub->add_option("--barrier-stiffness-over-load", r.coupling.barrier_stiffness_over_load,
                  "fluid–membrane barrier stiffness [ΔP d]")
      ->check(CLI::Range(0.1, 1e4))->capture_default_str()->group(g);
  sub->add_option("--fluid-spring-floor-over-gs-r0", r.coupling.fluid_spring_floor_over_gs_r0,
                  "floor on both fluid springs' stiffness [G_s/R0 · d] (0: none)")
      ->check(CLI::Range(0.0, 1e4))->capture_default_str()->group(g);
  sub->add_option("--fluid-wall-range-over-d", r.coupling.fluid_wall_range_over_d,
                  "fluid–wall safety repulsion range [d] (0: off)")
      ->check(CLI::Range(0.0, 1.0))->capture_default_str()->group(g);
  sub->add_option("--barrier-range-over-d", r.coupling.barrier_range_over_d,
                  "fluid–membrane barrier range [d] (0: off; keeps plasma out of and cytoplasm in the cell)")
      ->check(CLI::Range(0.0, 0.5))->capture_default_str()->group(g);
  // A switch spelled by two words, the one for false first.
  const auto two_words = [&](const char* name, bool& value, const char* if_false, const char* if_true,
                             const char* help) {
    sub->add_option(name, value, help)
        ->transform(CLI::CheckedTransformer(std::map<std::string, bool>{{if_false, false}, {if_true, true}}))
        ->default_str(value ? if_true : if_false)
        ->group(g);
  };
  two_words("--membrane-pressure", r.coupling.membrane_pressure_from_fluid, "own", "fluid",
            "own: membrane particles have their own equation of state; fluid: they take the surrounding "
            "fluid's pressure");
  two_words("--membrane-background-pressure", r.coupling.membrane_background_pressure, "off", "on",
            "on: the SPH background pressure acts in the membrane particles' pairs too; off: they take "
            "pressures relative to it, so a vertex by a wall it does not see is not pulled onto it");
  two_words("--cytoplasm-density", r.coupling.cytoplasm_density_from_volume, "continuity", "enclosed-volume",
            "continuity: the cytoplasm's density by the continuity equation alone; enclosed-volume: relaxed over "
            "τ = μ_out R0/G_s towards an SPH volume in its start ratio to the membrane's enclosed volume");
  sub->add_option("--pressure-mach", r.coupling.pressure_mach,
                  "sound speed c ≥ √(ΔP/ρ)/Ma_p: the density varies by ≈ Ma_p² under ΔP (the scene's mach-max when lower) [1]")
      ->check(CLI::Range(1e-3, 0.3))->capture_default_str()->group(g);
  sub->add_option("--background-pressure-over-dp", r.coupling.background_over_dp,
                  "SPH background pressure p_b as a multiple of ΔP [1]")
      ->check(CLI::Range(0.0, 100.0))->capture_default_str()->group(g);
  sub->add_option("--max-edge-ratio", r.guards.max_edge_ratio,
                  "guard: largest membrane edge / rest length before the run is stopped (exit 3) [1]")
      ->check(CLI::Range(1.0, 100.0))->capture_default_str()->group(g);
  sub->add_option("--max-area-error", r.guards.max_area_error, "guard: largest |A/A0 − 1| [1]")
      ->check(CLI::Range(0.0, 1.0))->capture_default_str()->group(g);
  sub->add_option("--max-volume-error", r.guards.max_volume_error, "guard: largest |V/V0 − 1| [1]")
      ->check(CLI::Range(0.0, 1.0))->capture_default_str()->group(g);
  sub->add_option("--max-mach", r.guards.max_mach, "guard: largest particle speed / sound speed [1]")
      ->check(CLI::Range(1e-9, 1.0))->capture_default_str()->group(g);
  sub->add_option("--wall-tolerance-over-d", r.guards.wall_tolerance_over_d,
                  "guard: deepest a particle may be inside the wall [d]")
      ->check(CLI::Range(0.0, 10.0))->capture_default_str()->group(g);
}

}  // namespace pcrit::cli
