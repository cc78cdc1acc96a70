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
  std::unique_ptr<OutcomeEvaluator> inner = factory.make(scene);
  Reusing evaluator(*inner, job.reusable);
  return bisect_critical_pressure(evaluator, job.bisection, [&](const Evaluation& ev, const CriticalResult& s) {
    if (so_far) *so_far = s;
    if (on_evaluation) on_evaluation(ev, s);
  });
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
  return e;
}

}  // namespace pcrit
