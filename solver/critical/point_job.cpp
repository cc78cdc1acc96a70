#include "solver/critical/point_job.hpp"

#include <algorithm>

#include "solver/critical/result_store.hpp"
#include "solver/scene/scene_json.hpp"

namespace pcrit {

// Every setting, in the job's messages; all but the evaluation budget in the finished point's key.
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(BisectionOptions, initial_dp_pa, rel_tol, expand_factor, min_dp_pa, max_dp_pa,
                                   undecided_retries, t_max_growth, max_evaluations)

namespace {
// The finished point's key: its evaluations' key and the bisection's settings (its evaluation
// budget aside).
std::string critical_key(const std::string& eval_key, const BisectionOptions& b, std::string* inputs) {
  nlohmann::json j = b;
  j.erase("max_evaluations");
  if (b.points_at_once > 1) j["points_at_once"] = b.points_at_once;  // absent: the keys of serial points hold
  j["evaluation_key"] = eval_key;
  if (inputs) *inputs = j.dump();
  return fnv1a_hex(j.dump());
}

// Answers from the job's stored evaluations (same ΔP and t_max factor, exactly) before running.
class Reusing : public OutcomeEvaluator {
 public:
  Reusing(OutcomeEvaluator& inner, const std::vector<Evaluation>& stored) : inner_(inner), stored_(stored) {}
  Evaluation evaluate(double dp_pa, double t_max_factor) override {
    const auto hit = std::find_if(stored_.begin(), stored_.end(), [&](const Evaluation& e) {
      return e.dp_pa == dp_pa && e.t_max_factor == t_max_factor;
    });
    if (hit != stored_.end()) {
      Evaluation e = *hit;
      e.cached = true;
      return e;
    }
    return inner_.evaluate(dp_pa, t_max_factor);
  }

 private:
  OutcomeEvaluator& inner_;
  const std::vector<Evaluation>& stored_;
};
}  // namespace

BisectionOptions point_bisection(const Scene& scene, const CriticalOptions& o) {
  BisectionOptions b = o.bisection;
  // Quasi-static scaling ΔP_c = (G_s/R0) F with F = 3.56 at the paper's point (its 4.56 Pa at
  // G_s = 5 µN/m, R0 = 3.9 µm).
  if (o.initial_guess_pa)
    b.initial_dp_pa = o.initial_guess_pa(scene);
  else if (o.initial_from_scaling)
    b.initial_dp_pa = 3.56 * scene.membrane.gs_n_per_m / scene.membrane.shape.r0_m;
  return b;
}

std::string failure_status(const NumericalError& e) { return std::string("numerical_failure (") + e.what() + ")"; }

PointJob prepare_point(const Scene& scene, int index, const CriticalOptions& options, const EvaluatorFactory& factory,
                       const ResultStore* store) {
  PointJob job;
  job.index = index;
  job.bisection = point_bisection(scene, options);
  job.evaluation_key = evaluation_key(scene, factory.run_options, &job.evaluation_inputs);
  job.point_key = critical_key(job.evaluation_key, job.bisection, &job.point_inputs);
  if (store && options.use_cache && factory.evaluations_reusable)
    job.reusable = store->evaluations(job.evaluation_key);
  return job;
}

CriticalResult run_point(const Scene& scene, const PointJob& job, const EvaluatorFactory& factory,
                         const EvaluationCallback& on_evaluation, CriticalResult* so_far) {
  if (!factory.density_scale_for_top) {
    std::unique_ptr<OutcomeEvaluator> inner = factory.make(scene);
    Reusing evaluator(*inner, job.reusable);
    return bisect_critical_pressure(evaluator, job.bisection, [&](const Evaluation& ev, const CriticalResult& s) {
      if (so_far) *so_far = s;
      if (on_evaluation) on_evaluation(ev, s);
    });
  }
  // One density scale for every run of the final bracket, the one of its top pressure. Each
  // attempt bisects below a top; a bracket that must grow past it (blocks_at_max) begins again one
  // expansion higher, from the old top, at the new top's scale. Only the runs at one scale answer
  // for each other.
  BisectionOptions b = job.bisection;
  const double max_dp = b.max_dp_pa;
  double top = std::clamp(b.initial_dp_pa, b.min_dp_pa, max_dp);
  if (top <= b.min_dp_pa) top = std::min(max_dp, b.min_dp_pa * b.expand_factor);  // a top above the floor
  std::vector<Evaluation> all;  // every attempt's evaluations, in order
  for (;;) {
    Scene s = scene;
    s.fluid.density_scale = factory.density_scale_for_top(scene, top);
    std::vector<Evaluation> reusable;
    const auto take_same_scale = [&](const std::vector<Evaluation>& list) {
      for (const Evaluation& e : list)
        if (e.density_scale == s.fluid.density_scale) reusable.push_back(e);
    };
    take_same_scale(job.reusable);
    take_same_scale(all);
    BisectionOptions bk = b;
    bk.max_dp_pa = top;
    bk.initial_dp_pa = std::min(b.initial_dp_pa, top);
    bk.max_evaluations = b.max_evaluations - static_cast<int>(all.size());
    // What the caller sees: this attempt's bracket after every earlier attempt's evaluations.
    const auto with_earlier = [&](CriticalResult r) {
      r.evaluations.insert(r.evaluations.begin(), all.begin(), all.end());
      r.density_scale = s.fluid.density_scale;
      return r;
    };
    CriticalResult r;
    if (bk.max_evaluations > 0) {
      std::unique_ptr<OutcomeEvaluator> inner = factory.make(s);
      Reusing evaluator(*inner, reusable);
      r = bisect_critical_pressure(evaluator, bk, [&](const Evaluation& ev, const CriticalResult& part) {
        const CriticalResult merged = with_earlier(part);
        if (so_far) *so_far = merged;
        if (on_evaluation) on_evaluation(ev, merged);
      });
    } else {
      r.status = "max_evaluations";
    }
    if (r.status == "blocks_at_max" && top < max_dp) {
      all = with_earlier(r).evaluations;
      b.initial_dp_pa = top;
      top = std::min(max_dp, top * b.expand_factor);
      continue;
    }
    return with_earlier(r);
  }
}

nlohmann::json to_json(const PointJob& job) {
  nlohmann::json reusable = nlohmann::json::array();
  for (const auto& e : job.reusable) reusable.push_back(to_json(e));
  return {{"index", job.index},
          {"bisection", job.bisection},
          {"evaluation_key", job.evaluation_key},
          {"point_key", job.point_key},
          {"reusable", reusable}};
}

PointJob point_job_from_json(const nlohmann::json& j) {
  PointJob job;
  job.index = j.at("index");
  job.bisection = j.at("bisection").get<BisectionOptions>();
  job.evaluation_key = j.at("evaluation_key");
  job.point_key = j.at("point_key");
  for (const auto& e : j.at("reusable")) job.reusable.push_back(evaluation_from_json(e));
  return job;
}

Evaluation evaluation_from_json(const nlohmann::json& j) {
  Evaluation e;
  e.dp_pa = j.at("dp_pa");
  e.outcome = outcome_from_string(j.at("outcome").get<std::string>());
  e.t_sim_s = j.at("t_sim_s");
  e.wall_s = j.at("wall_s");
  e.t_max_factor = j.at("t_max_factor");
  e.warm_start = j.at("warm_start");
  e.cached = j.at("cached");
  e.density_scale = j.value("density_scale", 0.0);
  e.reynolds = j.value("reynolds", 0.0);
  e.mach = j.value("mach", 0.0);
  return e;
}

}  // namespace pcrit
