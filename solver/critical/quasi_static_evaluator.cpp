#include "solver/critical/quasi_static_evaluator.hpp"

#include <algorithm>
#include <chrono>
#include <cstring>
#include <iterator>
#include <map>
#include <memory>
#include <string>

#include "solver/scene/scene_json.hpp"

namespace pcrit {

namespace {
class QuasiStaticEvaluator : public OutcomeEvaluator {
 public:
  QuasiStaticEvaluator(const Scene& scene, const QuasiStaticEvaluatorOptions& o)
      : push_(scene, o.push), opt_(o) {
    blocked_[0.0] = push_.start_m();
  }

  Evaluation evaluate(double dp_pa, double t_max_factor) override {
    const auto t0 = std::chrono::steady_clock::now();
    Evaluation ev;
    ev.dp_pa = dp_pa;
    ev.t_max_factor = t_max_factor;
    // The highest blocked equilibrium strictly below dp_pa (the unloaded cell at 0).
    auto from = opt_.warm_start ? std::prev(blocked_.lower_bound(dp_pa)) : blocked_.begin();
    ev.warm_start = from->first > 0.0;
    double p = from->first;
    Vec3List x = from->second;
    ev.outcome = Outcome::Blocked;
    while (p < dp_pa) {
      p = std::min(p + opt_.push.dp_step_pa, dp_pa);
      if (dp_pa - p < 1e-9 * dp_pa) p = dp_pa;
      QuasiStaticState s = push_.solve(p, x, t_max_factor);
      if (opt_.on_state) opt_.on_state(s);
      if (s.outcome == QuasiStaticOutcome::Passed) {
        ev.outcome = Outcome::Passed;
        break;
      }
      if (s.outcome == QuasiStaticOutcome::Undecided) {
        ev.outcome = Outcome::Undecided;
        break;
      }
      x = std::move(s.x_m);
      blocked_[p] = x;
    }
    ev.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return ev;
  }

 private:
  QuasiStaticPush push_;
  QuasiStaticEvaluatorOptions opt_;
  std::map<double, Vec3List> blocked_;  // ΔP → equilibrium of the loading path
};
}  // namespace

nlohmann::json to_json(const QuasiStaticOptions& o) {
  nlohmann::json j = {{"solver", to_string(o.solver)},
          {"wall", {{"range_over_d", o.wall.range_over_d},
                    {"max_range_m", o.wall.max_range_m},
                    {"stiffness_over_ks", o.wall.stiffness_over_ks},
                    {"stiffness_over_load", o.wall.stiffness_over_load}}},
          {"seal_margin_over_d", o.seal_margin_over_d},
          {"step_width_over_d", o.step_width_over_d},
          {"residual_over_gs_d", o.residual_over_gs_d},
          {"unplugged_volume_fraction", o.unplugged_volume_fraction},
          {"max_volume_change", o.max_volume_change},
          {"max_evaluations", o.max_evaluations},
          {"stall_window", o.stall_window},
          {"stall_over_d", o.stall_over_d},
          {"dp_step_pa", o.dp_step_pa},
          {"seal_softness_over_d", o.seal_softness_over_d},
          {"wall_load_over_gs_per_r0", o.wall_load_over_gs_per_r0}};
  if (o.fire_load != FireLoad::Follower) j["fire_load"] = to_string(o.fire_load);  // absent: older keys hold
  if (o.wall_points_per_edge > 0) j["wall_points_per_edge"] = o.wall_points_per_edge;
  // A given start shape, by a fingerprint of its coordinates (FNV-1a); absent for the default start, so
  // stores made before it keep their keys.
  if (!o.start_x_m.empty()) {
    std::string bytes(3 * sizeof(double) * o.start_x_m.size(), '\0');
    for (std::size_t i = 0; i < o.start_x_m.size(); ++i)
      for (int c = 0; c < 3; ++c) std::memcpy(&bytes[(3 * i + c) * sizeof(double)], &o.start_x_m[i][c], sizeof(double));
    j["start_shape"] = {{"vertices", o.start_x_m.size()}, {"fnv1a", fnv1a_hex(bytes)}};
  }
  return j;
}

EvaluatorFactory quasi_static_evaluator_factory(const QuasiStaticEvaluatorOptions& options) {
  EvaluatorFactory f;
  f.make = [options](const Scene& scene) { return std::make_unique<QuasiStaticEvaluator>(scene, options); };
  f.run_options = {
      {"model", "quasi-static-membrane"}, {"push", to_json(options.push)}, {"warm_start", options.warm_start}};
  // From the equilibrium below, an outcome depends on the path the bisection loaded along (the branch
  // has snap-throughs): a stored outcome on its own would start another path (docs/results.md,
  // "Stability and failures").
  f.evaluations_reusable = !options.warm_start;
  // Relaxed steps to the first pressure (the push ramps there in dp_step_pa), each over a mesh of
  // ∝ (R0/d)² vertices.
  const double dp_step_pa = options.push.dp_step_pa;
  f.expected_cost = [dp_step_pa](const Scene& scene, const BisectionOptions& b) {
    return b.initial_dp_pa / dp_step_pa / (scene.d_over_r0 * scene.d_over_r0);
  };
  return f;
}

}  // namespace pcrit
