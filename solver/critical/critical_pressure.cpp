#include "solver/critical/critical_pressure.hpp"

#include <chrono>
#include <memory>

#include "pcrit_version.hpp"
#include "solver/common/errors.hpp"
#include "solver/scene/scene_fields.hpp"
#include "solver/scene/scene_json.hpp"

namespace pcrit {

namespace {
double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

BisectionOptions effective_bisection(const Scene& scene, const CriticalOptions& o) {
  BisectionOptions b = o.bisection;
  // Quasi-static scaling ΔP_c = (G_s/R0) F with F = 3.56 at the paper's point (its 4.56 Pa at
  // G_s = 5 µN/m, R0 = 3.9 µm).
  if (o.initial_guess_pa)
    b.initial_dp_pa = o.initial_guess_pa(scene);
  else if (o.initial_from_scaling)
    b.initial_dp_pa = 3.56 * scene.membrane.gs_n_per_m / scene.membrane.shape.r0_m;
  return b;
}

// How a point that ended in a blown-up run is stored and reported.
std::string failure_status(const NumericalError& e) { return std::string("numerical_failure (") + e.what() + ")"; }

std::string critical_key(const std::string& eval_key, const BisectionOptions& b, std::string* inputs) {
  const nlohmann::json j = {{"evaluation_key", eval_key},
                            {"rel_tol", b.rel_tol},
                            {"initial_dp_pa", b.initial_dp_pa},
                            {"expand_factor", b.expand_factor},
                            {"min_dp_pa", b.min_dp_pa},
                            {"max_dp_pa", b.max_dp_pa},
                            {"undecided_retries", b.undecided_retries},
                            {"t_max_growth", b.t_max_growth}};
  if (inputs) *inputs = j.dump();
  return fnv1a_hex(j.dump());
}
}  // namespace

std::string evaluation_key(const Scene& scene, const nlohmann::json& run_options, std::string* inputs_json) {
  nlohmann::json s = scene_to_json(scene);
  s.erase("dp-pa");  // the pressure is the bisection's variable, stored per evaluation
  const nlohmann::json j = {{"scene", s}, {"run", run_options}, {"code_version", kSourceHash}};
  const std::string text = j.dump();
  if (inputs_json) *inputs_json = text;
  return fnv1a_hex(text);
}

CriticalResult critical_pressure(const Scene& scene, const CriticalOptions& options, const EvaluatorFactory& factory,
                                 const EvaluationCallback& on_evaluation) {
  validate_scene(scene);
  const BisectionOptions b = effective_bisection(scene, options);
  std::unique_ptr<OutcomeEvaluator> inner = factory.make(scene);
  if (options.db_path.empty()) return bisect_critical_pressure(*inner, b, on_evaluation);

  ResultStore store(options.db_path);
  std::string inputs;
  const std::string key = evaluation_key(scene, factory.run_options, &inputs);
  store.describe_key(key, inputs);
  // --no-cache: run every evaluation, but still record what ran.
  class Recording : public OutcomeEvaluator {
   public:
    Recording(OutcomeEvaluator& e, ResultStore& s, const std::string& k) : e_(e), s_(s), k_(k) {}
    Evaluation evaluate(double dp, double f) override {
      Evaluation ev = e_.evaluate(dp, f);
      ev.dp_pa = dp;
      ev.t_max_factor = f;
      s_.store_evaluation(k_, ev);
      return ev;
    }

   private:
    OutcomeEvaluator& e_;
    ResultStore& s_;
    const std::string& k_;
  } recording(*inner, store, key);
  CachedEvaluator cached(*inner, store, key);
  const bool reuse = options.use_cache && factory.evaluations_reusable;
  OutcomeEvaluator& evaluator = reuse ? static_cast<OutcomeEvaluator&>(cached) : recording;

  // The finished point is stored too, under its bisection's key, whichever command ran it: a
  // sweep finds it there on resume, and `pcrit table` reads it. A run that blew up is stored
  // as the point's failure, with the bracket reached, before the error goes on.
  std::string point_inputs;
  const std::string point_key = critical_key(key, b, &point_inputs);
  const auto t0 = std::chrono::steady_clock::now();
  CriticalResult so_far;
  try {
    const CriticalResult r = bisect_critical_pressure(evaluator, b, [&](const Evaluation& ev, const CriticalResult& s) {
      so_far.lo_pa = s.lo_pa;
      so_far.hi_pa = s.hi_pa;
      so_far.evaluations.push_back(ev);
      if (on_evaluation) on_evaluation(ev, s);
    });
    store.store_critical(point_key, point_inputs, r, seconds_since(t0));
    return r;
  } catch (const NumericalError& e) {
    so_far.converged = false;
    so_far.status = failure_status(e);
    store.store_critical(point_key, point_inputs, so_far, seconds_since(t0));
    throw;
  }
}

std::vector<SweepPointResult> run_sweep(const std::vector<GridPoint>& points, const CriticalOptions& options,
                                        const EvaluatorFactory& factory,
                                        const std::function<void(const SweepPointResult&, int, int)>& on_point,
                                        const EvaluationCallback& on_evaluation) {
  if (options.db_path.empty()) throw InputError("--db is required for a sweep (it is what makes it resumable)");
  std::vector<SweepPointResult> out;
  const int total = static_cast<int>(points.size());
  for (int i = 0; i < total; ++i) {
    const GridPoint& p = points[i];
    validate_scene(p.scene);
    const BisectionOptions b = effective_bisection(p.scene, options);
    const std::string ekey = evaluation_key(p.scene, factory.run_options);
    const std::string ckey = critical_key(ekey, b, nullptr);
    SweepPointResult r{p, 0, 0, 0, false, "", 0, 0, false};
    std::optional<StoredCritical> stored;
    if (options.use_cache) stored = ResultStore(options.db_path).find_critical(ckey);
    if (stored) {
      r.dp_c_pa = stored->dp_c_pa;
      r.lo_pa = stored->lo_pa;
      r.hi_pa = stored->hi_pa;
      r.converged = stored->converged;
      r.status = stored->status;
      r.evaluations = stored->evaluations;
      r.wall_s = stored->wall_s;
      r.from_store = true;
    } else {
      const auto t0 = std::chrono::steady_clock::now();
      CriticalResult c;
      try {
        c = critical_pressure(p.scene, options, factory, [&](const Evaluation& ev, const CriticalResult& so_far) {
          c.lo_pa = so_far.lo_pa;
          c.hi_pa = so_far.hi_pa;
          c.evaluations.push_back(ev);
          if (on_evaluation) on_evaluation(ev, so_far);
        });
      } catch (const NumericalError& e) {
        // A run that blew up ends its point, not the sweep: the other points still run.
        // critical_pressure stored the failure (with the bracket reached), so that a resumed
        // sweep does not repeat it.
        c.converged = false;
        c.status = failure_status(e);
      }
      r.wall_s = seconds_since(t0);
      r.dp_c_pa = c.dp_c_pa;
      r.lo_pa = c.lo_pa;
      r.hi_pa = c.hi_pa;
      r.converged = c.converged;
      r.status = c.status;
      r.evaluations = static_cast<int>(c.evaluations.size());
    }
    out.push_back(r);
    if (on_point) on_point(r, i, total);
  }
  return out;
}

nlohmann::json to_json(const Evaluation& ev) {
  return {{"dp_pa", ev.dp_pa},         {"outcome", to_string(ev.outcome)}, {"t_sim_s", ev.t_sim_s},
          {"wall_s", ev.wall_s},       {"t_max_factor", ev.t_max_factor},  {"warm_start", ev.warm_start},
          {"cached", ev.cached}};
}

nlohmann::json to_json(const CriticalResult& r) {
  nlohmann::json evs = nlohmann::json::array();
  for (const auto& e : r.evaluations) evs.push_back(to_json(e));
  return {{"dp_c_pa", r.dp_c_pa},
          {"bracket_pa", {r.lo_pa, r.hi_pa}},
          {"converged", r.converged},
          {"status", r.status},
          {"evaluations", evs}};
}

}  // namespace pcrit
