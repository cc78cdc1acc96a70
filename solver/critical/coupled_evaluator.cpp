#include "solver/critical/coupled_evaluator.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

#include "solver/sph/flow_setup.hpp"

namespace pcrit {

namespace {
class CoupledEvaluator : public OutcomeEvaluator {
 public:
  CoupledEvaluator(const Scene& scene, const CoupledEvaluatorOptions& o) : scene_(scene), opt_(o) {}

  Evaluation evaluate(double dp_pa, double t_max_factor) override {
    Scene s = scene_;
    s.dp_pa = dp_pa;
    // A longer retry of the run that just ended undecided goes on from where it stopped (the
    // same trajectory as a fresh run to the longer t_max; CellRun::run).
    const bool go_on = undecided_ && dp_pa == undecided_dp_ && t_max_factor > undecided_factor_;
    const bool warm = !go_on && opt_.warm_start && blocked_ && dp_pa > blocked_dp_;
    std::unique_ptr<CellRun> run = go_on  ? std::move(undecided_)
                                   : warm ? std::make_unique<CellRun>(*blocked_, s)
                                          : std::make_unique<CellRun>(s, opt_.run);
    undecided_.reset();
    const RunSummary r = run->run(t_max_factor, nullptr, opt_.progress_interval_s);
    Evaluation ev;
    ev.dp_pa = dp_pa;
    ev.outcome = r.outcome;
    ev.t_sim_s = r.t_sim_s;
    ev.wall_s = r.wall_s;
    ev.t_max_factor = t_max_factor;
    ev.warm_start = warm || (go_on && undecided_warm_);
    ev.density_scale = s.fluid.density_scale;
    ev.reynolds = r.reynolds;
    ev.mach = r.mach;
    if (r.outcome == Outcome::Undecided) {
      undecided_warm_ = ev.warm_start;
      undecided_ = std::move(run);
      undecided_dp_ = dp_pa;
      undecided_factor_ = t_max_factor;
    } else if (opt_.warm_start && r.outcome == Outcome::Blocked && (!blocked_ || dp_pa > blocked_dp_)) {
      blocked_ = std::move(run);
      blocked_dp_ = dp_pa;
    }
    return ev;
  }

 private:
  Scene scene_;
  CoupledEvaluatorOptions opt_;
  std::unique_ptr<CellRun> blocked_;
  double blocked_dp_ = 0;
  std::unique_ptr<CellRun> undecided_;  // the last run, if it ended undecided
  double undecided_dp_ = 0, undecided_factor_ = 0;
  bool undecided_warm_ = false;
};
}  // namespace

double density_scale_for_reynolds(const Scene& scene, double dp_pa, double reynolds_max, double velocity_margin) {
  Scene s = scene;
  s.dp_pa = dp_pa;
  const double u = velocity_margin * sph::funnel_peak_velocity_estimate(s);
  const double at_max = reynolds_max * s.fluid.mu_out_pa_s / (s.fluid.rho_kg_per_m3 * u * s.geometry.t_m);
  return std::min(s.fluid.density_scale, std::max(1.0, at_max));
}

EvaluatorFactory coupled_evaluator_factory(const CoupledEvaluatorOptions& options) {
  EvaluatorFactory f;
  f.make = [options](const Scene& scene) { return std::make_unique<CoupledEvaluator>(scene, options); };
  // Warm starts are part of the key: their agreement with cold starts is shown, not assumed.
  f.run_options = {{"model", "sph-membrane"}, {"run", options.run.to_json()}, {"warm_start", options.warm_start},
                   {"reynolds_max", options.reynolds_max}};
  if (options.reynolds_max > 0)
    f.density_scale_for_top = [re = options.reynolds_max, margin = options.run.coupling.velocity_margin](
                                  const Scene& scene, double top_dp_pa) {
      return density_scale_for_reynolds(scene, top_dp_pa, re, margin);
    };
  // Particles ∝ d⁻³, and steps per simulated second ∝ d⁻² at the viscous step limit.
  f.expected_cost = [](const Scene& scene, const BisectionOptions&) { return std::pow(scene.d_over_r0, -5.0); };
  return f;
}

}  // namespace pcrit
