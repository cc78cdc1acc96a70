// pcrit simulate: one coupled run at one ΔP (paper Fig. 4): passed, blocked or undecided.
#include <iostream>

#include "apps/cli_common.hpp"
#include "solver/critical/bisection.hpp"
#include "solver/critical/coupled_evaluator.hpp"
#include "solver/critical/quasi_static_evaluator.hpp"
#include "solver/run/run_output.hpp"
#include "solver/scene/scene_fields.hpp"
#include "solver/scene/scene_json.hpp"

namespace pcrit::cli {

namespace {
constexpr double kStokesReynoldsMax = 0.1;           // the density scale's bound (scene key density-scale)
constexpr double kWeakCompressibilityMachMax = 0.1;  // density errors ~Ma² ≤ 1 %
constexpr double kCostlyStepFactor = 1.5;            // more steps than this × the fluid's own: said
// The static equilibrium the cell holds at the scene's ΔP, reached in 2 Pa loading steps from the
// unloaded cell at the taper, or the highest one below it that holds; it becomes the coupled run's
// start shape. Returns the ΔP of that equilibrium (0: none held, the cell starts at the taper).
double start_at_static_equilibrium(const Scene& scene, RunOptions& run) {
  QuasiStaticEvaluatorOptions o;
  o.push.wall = run.coupling.wall;
  o.push.wall_load_over_gs_per_r0 = kCoupledFilmWallLoadOverGsPerR0;
  o.push.dp_step_pa = 2.0;
  Vec3List x;
  double held = 0;
  o.on_state = [&](const QuasiStaticState& st) {
    if (st.outcome != QuasiStaticOutcome::Blocked) return;
    x = st.x_m;
    held = st.dp_pa;
  };
  const auto evaluator = quasi_static_evaluator_factory(o).make(scene);
  evaluator->evaluate(scene.dp_pa, 1.0);
  if (x.empty()) x = QuasiStaticPush(scene, o.push).start_m();
  double front = -1e300;
  for (const auto& q : x) front = std::max(front, q.x());
  std::cerr << "pcrit: start: the static equilibrium at " << held << " Pa (front " << front * 1e6 << " µm)\n";
  run.coupling.start_x_m = x;
  return held;
}
}  // namespace

Command register_simulate(CLI::App& app) {
  auto* sub = app.add_subcommand(
      "simulate",
      "Run the cell through the funnel at one pressure drop --dp-pa [Pa] until it passes (whole cell downstream of "
      "the tip), blocks (stopped inside the funnel) or t_max (undecided). Writes DIR/trajectory.csv (t [s], centre "
      "[µm], velocity [m/s], area/volume error, max strain, fluid crossings), DIR/crossings.csv (each fluid particle on the "
      "wrong side of the membrane at a sample: id, phase, position [µm], depth past the membrane and gap to the wall "
      "[µm]), VTK frames and a summary JSON (SI units).");
  auto scene = std::make_shared<Scene>();
  auto run = std::make_shared<RunOptions>();
  auto json_path = std::make_shared<std::string>();
  auto out_dir = std::make_shared<std::string>();
  auto vtk_every = std::make_shared<int>(0);
  auto retries = std::make_shared<int>(BisectionOptions{}.undecided_retries);
  auto reynolds_max = std::make_shared<double>(0.0);
  auto start_static = std::make_shared<bool>(false);
  add_scene_options(sub, scene);
  add_run_options(sub, *run);
  add_json_option(sub, *json_path);
  sub->add_option("--out", *out_dir, "output directory (trajectory.csv, crossings.csv, VTK frames)");
  sub->add_option("--vtk-every", *vtk_every, "write a VTK frame every N samples (0: none)")->check(CLI::Range(0, 1000000));
  sub->add_option("--undecided-retries", *retries,
                  "times a run still undecided at t_max goes on, each time to twice the t_max before (as the "
                  "bisection does): the blocked window can be longer than t_max (100 τ_cell = 0.47 s on the default "
                  "scene)")
      ->check(CLI::Range(0, 5))->capture_default_str()->group("Run");
  sub->add_option("--start", *start_static,
                  "relaxed: the cell starts flat in the chamber (the paper's); static: at the static equilibrium at "
                  "--dp-pa (or the highest below it that holds), reached in 2 Pa loading steps (docs/model.md, §8), "
                  "with the fluid seeded around it at rest")
      ->transform(CLI::CheckedTransformer(std::map<std::string, bool>{{"relaxed", false}, {"static", true}}))
      ->default_str("relaxed")
      ->group("Run");
  sub->add_option("--reynolds-max", *reynolds_max,
                  "run at the density scale whose estimated Re (at twice the cell-free funnel's peak velocity at the "
                  "tip) is this at --dp-pa, at most the scene's --density-scale and at least 1, as `critical` "
                  "chooses it for a bracket's top; 0: the scene's scale")
      ->check(CLI::Range(0.0, 10.0))->capture_default_str()->group("Run");
  return {sub, [=]() {
            validate_scene(*scene);
            if (*reynolds_max > 0)
              scene->fluid.density_scale =
                  density_scale_for_reynolds(*scene, scene->dp_pa, *reynolds_max, run->coupling.velocity_margin);
            double start_dp_pa = 0;
            if (*start_static) start_dp_pa = start_at_static_equilibrium(*scene, *run);
            CellRun cell(*scene, *run);
            std::unique_ptr<RunOutputWriter> writer;
            if (!out_dir->empty()) writer = std::make_unique<RunOutputWriter>(*out_dir, *vtk_every);
            // An undecided run goes on from where it stopped (CellRun::run): the same steps as
            // one run to the longer t_max.
            double factor = 1.0;
            RunSummary s = cell.run(factor, writer.get(), 10.0);
            double wall_s = s.wall_s;
            for (int k = 0; k < *retries && s.outcome == Outcome::Undecided; ++k) {
              factor *= BisectionOptions{}.t_max_growth;
              std::cerr << "pcrit: undecided at t = " << s.t_sim_s << " s; going on to " << factor * run->t_max_s
                        << " s\n";
              s = cell.run(factor, writer.get(), 10.0);
              wall_s += s.wall_s;
            }
            s.wall_s = wall_s;
            nlohmann::json j = s.to_json();
            j["scene"] = scene_to_json(*scene);
            j["run_options"] = run->to_json();
            j["t_max_reached_s"] = factor * run->t_max_s;
            j["start"] = *start_static ? nlohmann::json{{"shape", "static"}, {"dp_pa", start_dp_pa}}
                                       : nlohmann::json{{"shape", "relaxed"}};
            write_json(*json_path, j);
            std::cout << "outcome " << to_string(s.outcome) << " at t = " << s.t_sim_s << " s after " << s.steps
                      << " steps (" << s.wall_s << " s wall); Re = " << s.reynolds << ", Ma = " << s.mach
                      << ", Ca = " << s.capillary << ", dt = " << s.dt_s << " s (" << s.dt_limit
                      << "), membrane sub-steps ≤ " << s.membrane_substeps << ", fluid crossings " << s.fluid_crossings
                      << " at a step, " << s.fluid_crossing_particles << " particles in all ("
                      << s.crossing_check_mismatches << " of " << s.crossing_checks
                      << " winding checks differed; at samples " << s.fluid_crossings_deep << " deeper than the barrier's " << s.barrier_range_m * 1e6
                      << " µm; deepest " << s.max_crossing_depth_m * 1e6 << " µm), max |ΔA/A0| = "
                      << s.max_area_error << ", max |ΔV/V0| = " << s.max_volume_error << "\n";
            if (s.outcome == Outcome::Blocked && s.drift_floor_m_per_s >= 0)
              std::cout << "blocked: the centre's drift over the last " << s.block_window_s << " s window, "
                        << s.drift_m_per_s * 1e6 << " µm/s, is within the noise floor of " << s.drift_floor_m_per_s * 1e6
                        << " µm/s (the centre's measured jitter " << s.centre_jitter_m * 1e9 << " nm)\n";
            if (s.outcome == Outcome::Blocked && s.block_rule == "observation")
              std::cout << "blocked: not through " << s.block_window_s << " s after the front entered the taper at t = "
                        << s.funnel_entry_t_s << " s\n";
            if (s.outcome == Outcome::Undecided)
              std::cout << "undecided: " << undecided_reason(s) << "; a longer --t-max-s (or --undecided-retries) "
                        << "decides it\n";
            // A stiff membrane costs steps, not stability: say how many more than the fluid needs.
            if (s.steps_over_fluid_limit > kCostlyStepFactor)
              std::cout << "cost: the membrane's fastest mode held the step (membrane_resonance), "
                        << s.steps_over_fluid_limit << " × the steps the fluid's own limits need\n";
            // The numerical density and the reduced sound speed hold only in the Stokes, weakly
            // compressible regime: a run outside it is still reported, with what would bring it back.
            if (s.reynolds > kStokesReynoldsMax) {
              const double scale = s.density_scale * kStokesReynoldsMax / s.reynolds;
              std::cerr << "pcrit: warning: Re = " << s.reynolds << " > " << kStokesReynoldsMax
                        << ", outside the Stokes regime the numerical density is allowed in; ";
              if (scale >= 1)
                std::cerr << "--density-scale " << scale << " or less keeps this run inside it\n";
              else
                std::cerr << "at the physical density Re would be " << s.reynolds_physical
                          << ": the flow itself leaves it\n";
            }
            if (s.mach > kWeakCompressibilityMachMax)
              std::cerr << "pcrit: warning: Ma = " << s.mach << " > " << kWeakCompressibilityMachMax
                        << ": the sound speed was set for a slower flow (density errors ~Ma² = " << s.mach * s.mach
                        << "); a lower --mach-max gives a faster sound speed\n";
            return 0;
          }};
}

}  // namespace pcrit::cli
