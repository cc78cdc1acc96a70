// Options of the ΔP_c bisection shared by critical and sweep.
#include <cstdio>
#include <map>
#include <string>

#include "apps/cli_common.hpp"
#include "calibration/first_guess.hpp"
#include "solver/common/errors.hpp"
#include "solver/common/format.hpp"

namespace pcrit::cli {

void add_critical_options(CLI::App* sub, CriticalCliOptions& c) {
  const std::string g = "Bisection";
  sub->add_option("--method", c.method,
                  "forward model: sph (coupled SPH–membrane run) or quasi-static (membrane alone, pushed by the "
                  "pressure step across its seal; docs/model.md)")
      ->check(CLI::IsMember({"sph", "quasi-static"}))->capture_default_str()->group(g);
  sub->add_option("--tol", c.critical.bisection.rel_tol, "relative width of the final bracket (hi − lo)/mid [1]; with --method sph no finer than "
                  "≈ 0.07: single runs flip outcome within ± 3.6 % of ΔP_c (docs/model.md)")
      ->check(CLI::Range(1e-4, 0.5))->capture_default_str()->group(g);
  auto* guess = sub->add_option("--dp-guess-pa", c.dp_guess_pa, "first pressure tried [Pa] (default: 3.56 G_s/R0: ΔP_c = (G_s/R0) F, F = 3.56 at the paper's point)")
      ->check(CLI::Range(1e-3, 1e4))->group(g);
  auto* table = sub->add_option("--dp-guess-table", c.dp_guess_table,
                                "first pressure tried: --dp-guess-scale × this surrogate table's ΔP_c at each scene "
                                "(e.g. the quasi-static table for an SPH sweep)")
                    ->check(CLI::ExistingFile)->excludes(guess)->group(g);
  sub->add_option("--dp-guess-scale", c.dp_guess_scale, "factor on --dp-guess-table's ΔP_c [1]")
      ->check(CLI::Range(0.01, 100.0))->capture_default_str()->needs(table)->group(g);
  sub->add_option("--expand-factor", c.critical.bisection.expand_factor,
                  "factor by which the bracket grows from the first pressure until one run blocks and one passes "
                  "(small when the first guess is good) [1]")
      ->check(CLI::Range(1.05, 10.0))->capture_default_str()->group(g);
  sub->add_option("--dp-min-pa", c.critical.bisection.min_dp_pa, "lowest pressure the bracket may expand to [Pa]")
      ->check(CLI::Range(1e-4, 1e4))->capture_default_str()->group(g);
  sub->add_option("--dp-max-pa", c.critical.bisection.max_dp_pa, "highest pressure the bracket may expand to [Pa]")
      ->check(CLI::Range(1e-3, 1e5))->capture_default_str()->group(g);
  sub->add_option("--undecided-retries", c.critical.bisection.undecided_retries,
                  "times an undecided run is watched again, each time to twice the t_max before (the coupled run goes on where it stopped)")
      ->check(CLI::Range(0, 5))->capture_default_str()->group(g);
  sub->add_option("--reynolds-max", c.coupled.reynolds_max,
                  "sph: every run of one ΔP_c at the density scale whose estimated Re (at twice the cell-free "
                  "funnel's peak velocity at the tip, the velocity the sound speed is set for) at the bracket's top "
                  "pressure is this, at most the "
                  "scene's --density-scale and at least 1; a bracket that must grow higher begins again at the lower "
                  "scale. 0: the scene's scale")
      ->check(CLI::Range(0.0, 10.0))->capture_default_str()->group(g);
  sub->add_flag("--warm-start", c.coupled.warm_start,
                "start runs above the highest blocked pressure from its blocked state")->group(g);
  c.coupled.progress_interval_s = 60.0;  // a sweep's run takes up to an hour: its log shows it going
  sub->add_option("--progress-s", c.coupled.progress_interval_s,
                  "coupled runs: a progress line (t, x_c, strain) at most every this many seconds of wall time "
                  "when stderr is a log; a bar on a terminal; 0: none. Not part of the cache key")
      ->check(CLI::Range(0.0, 86400.0))->capture_default_str()->group(g);
  sub->add_option("--db", c.critical.db_path, "SQLite cache of evaluations and results")->group(g);
  sub->add_flag("--no-cache", c.no_cache, "run every evaluation again (results are still stored)")->group(g);
}

void add_quasi_static_options(CLI::App* sub, QuasiStaticEvaluatorOptions& e, bool wall_rule) {
  const std::string g = "Quasi-static push";
  QuasiStaticOptions& o = e.push;
  sub->add_option("--dp-step-pa", o.dp_step_pa, "loading increment of ΔP from the equilibrium below [Pa]")
      ->check(CLI::Range(0.01, 20.0))->capture_default_str()->group(g);
  sub->add_option("--seal-margin-over-d", o.seal_margin_over_d,
                  "a side gap below r_c + this · d counts as sealed (no leak) [d]")
      ->check(CLI::Range(0.0, 2.0))->capture_default_str()->group(g);
  sub->add_option("--seal-softness-over-d", o.seal_softness_over_d,
                  "lbfgs: width of the smooth maximum and minimum that place the seal line [d]")
      ->check(CLI::Range(0.005, 2.0))->capture_default_str()->group(g);
  sub->add_option("--wall-load-over-gs-per-r0", o.wall_load_over_gs_per_r0,
                  "lbfgs: the membrane–wall stiffness is --wall-stiffness-over-load · this load · d²/r_c, one fixed "
                  "load for every ΔP of the push [G_s/R0]")
      ->check(CLI::Range(1.0, 1e5))->capture_default_str()->group(g);
  sub->add_option("--wall-points-per-edge", o.wall_points_per_edge,
                  "the side walls repel this many points along each membrane edge besides its vertices, so that "
                  "the tip's corner cannot sit in the notch between two rows of vertices")
      ->check(CLI::Range(0, 8))->capture_default_str()->group(g);
  if (wall_rule) {
    add_wall_range_options(sub, o.wall, g, 2.0);
  } else if (CLI::Option* film = sub->get_option_no_throw("--wall-range-max-um")) {
    film->description(film->get_description() + "; --method quasi-static: " + short_number(o.wall.max_range_m * 1e6) +
                      " µm unless given (docs/model.md, §8)");
  }
  sub->add_option_function<std::string>(
         "--equilibrium-solver",
         [&o](const std::string& v) { o.solver = v == "lbfgs" ? EquilibriumSolver::Lbfgs : EquilibriumSolver::Fire; },
         "lbfgs (default): minimise one potential, the sealed-pressure work with a smooth seal; fire: damped "
         "dynamics with the seal re-read at every step (a follower load, not a potential; docs/model.md, "
         "\"The static threshold\")")
      ->check(CLI::IsMember({"fire", "lbfgs"}))->group(g);
  sub->add_option("--max-volume-change", o.max_volume_change,
                  "largest |V/V0 − 1| of an equilibrium or a passage; beyond it the push stops with exit 3 "
                  "(volume_drift): a cell that passes by giving up volume is not the scene's cell [1]")
      ->check(CLI::Range(1e-3, 0.5))->capture_default_str()->group(g);
  sub->add_option("--fire-load", o.fire_load,
                  "fire: follower (the pressure on the shape's seal, the wall following ΔP), potential (−∇Π of the "
                  "lbfgs potential at its fixed wall: another solver on the same energy) or potential-without-seal-push "
                  "(that force less the fluid's push on the seal line; docs/results.md, \"The static threshold's contact\")")
      ->transform(CLI::CheckedTransformer(std::map<std::string, FireLoad>{
          {"follower", FireLoad::Follower},
          {"potential", FireLoad::Potential},
          {"potential-without-seal-push", FireLoad::PotentialWithoutSealPush}}))
      ->default_str("follower")
      ->group(g);
  sub->add_option("--fire-steps", o.max_evaluations, "FIRE steps (or L-BFGS evaluations) per ΔP before it is undecided")
      ->check(CLI::Range(1000, 10000000))->capture_default_str()->group(g);
  sub->add_flag("--cold-ramp{false}", e.warm_start,
                "ramp every ΔP from the unloaded cell instead of from the blocked equilibrium just below it")
      ->group(g);
}

EvaluatorFactory evaluator_factory(const CriticalCliOptions& c) {
  return c.method == "quasi-static" ? quasi_static_evaluator_factory(c.quasi_static)
                                    : coupled_evaluator_factory(c.coupled);
}

void print_evaluation(const Evaluation& e, const CriticalResult& s) {
  // A bound is 0 until a run has blocked (lo) or passed (hi): print it as "?".
  const auto bound = [](double p) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.4f", p);
    return p > 0 ? std::string(buf) : std::string("?");
  };
  std::string scale;
  if (e.density_scale > 0) {
    char buf[96];
    std::snprintf(buf, sizeof buf, ", density scale %.4g, Re %.3g, Ma %.3g", e.density_scale, e.reynolds, e.mach);
    scale = buf;
  }
  std::fprintf(stderr, "  ΔP = %.4f Pa: %s%s (t_sim %.4f s, wall %.1f s%s); bracket [%s, %s] Pa\n", e.dp_pa,
               to_string(e.outcome), e.cached ? " (cached)" : "", e.t_sim_s, e.wall_s, scale.c_str(),
               bound(s.lo_pa).c_str(), bound(s.hi_pa).c_str());
}

void finish_critical_options(CriticalCliOptions& c, const CLI::App& sub) {
  if (c.dp_guess_pa > 0) {
    c.critical.initial_from_scaling = false;
    c.critical.bisection.initial_dp_pa = c.dp_guess_pa;
  }
  if (!c.dp_guess_table.empty()) {
    auto g = std::make_shared<calib::TableFirstGuess>(
        calib::load_surrogate_table(c.dp_guess_table), c.dp_guess_scale,
        [](const std::string& m) { std::fprintf(stderr, "pcrit: warning: %s\n", m.c_str()); });
    c.table_guess = g;
    c.critical.initial_guess_pa = [g](const Scene& s) { return (*g)(s); };
  }
  c.critical.use_cache = !c.no_cache;
  // One membrane–wall rule for both forward models: where the run options are on the command
  // line (critical, sweep), the push takes theirs, with its own film unless one is given.
  if (c.with_run_options) {
    const double film_m = c.quasi_static.push.wall.max_range_m;
    c.quasi_static.push.wall = c.coupled.run.coupling.wall;
    if (sub.count("--wall-range-max-um") == 0) c.quasi_static.push.wall.max_range_m = film_m;
  }
  if (c.critical.bisection.min_dp_pa >= c.critical.bisection.max_dp_pa)
    throw InputError("--dp-min-pa must be below --dp-max-pa: allowed range (0, --dp-max-pa)");
}

}  // namespace pcrit::cli
