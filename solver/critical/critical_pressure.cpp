#include "solver/critical/critical_pressure.hpp"

#include <algorithm>
#include <chrono>

#include "pcrit_version.hpp"
#include "solver/common/errors.hpp"
#include "solver/critical/point_job.hpp"
#include "solver/scene/scene_fields.hpp"
#include "solver/scene/scene_json.hpp"

namespace pcrit {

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
  if (options.db_path.empty()) {
    const PointJob job = prepare_point(scene, 0, options, factory, nullptr);
    return run_point(scene, job, factory, on_evaluation);
  }
  ResultStore store(options.db_path);
  const PointJob job = prepare_point(scene, 0, options, factory, &store);
  store.describe_key(job.evaluation_key, job.evaluation_inputs);
  // Each evaluation that ran is stored as it ends; the finished point is stored under its
  // bisection's key, whichever command ran it: a sweep finds it there on resume, and `pcrit table`
  // reads it. A run that blew up is stored as the point's failure, with the bracket reached,
  // before the error goes on.
  const auto t0 = std::chrono::steady_clock::now();
  const auto wall = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  CriticalResult so_far;
  try {
    const CriticalResult r = run_point(
        scene, job, factory,
        [&](const Evaluation& ev, const CriticalResult& s) {
          if (!ev.cached) store.store_evaluation(job.evaluation_key, ev);
          if (on_evaluation) on_evaluation(ev, s);
        },
        &so_far);
    store.store_critical(job.point_key, job.point_inputs, r, wall());
    return r;
  } catch (const NumericalError& e) {
    so_far.converged = false;
    so_far.status = failure_status(e);
    store.store_critical(job.point_key, job.point_inputs, so_far, wall());
    throw;
  }
}

nlohmann::json to_json(const Evaluation& ev) {
  return {{"dp_pa", ev.dp_pa},         {"outcome", to_string(ev.outcome)}, {"t_sim_s", ev.t_sim_s},
          {"wall_s", ev.wall_s},       {"t_max_factor", ev.t_max_factor},  {"warm_start", ev.warm_start},
          {"cached", ev.cached},       {"density_scale", ev.density_scale}, {"reynolds", ev.reynolds},
          {"mach", ev.mach}};
}

nlohmann::json to_json(const CriticalResult& r) {
  nlohmann::json evs = nlohmann::json::array();
  // The largest Re and Ma among the runs at the final bracket's density scale.
  double re = 0, ma = 0;
  for (const auto& e : r.evaluations) {
    evs.push_back(to_json(e));
    if (e.density_scale != r.density_scale) continue;
    re = std::max(re, e.reynolds), ma = std::max(ma, e.mach);
  }
  return {{"dp_c_pa", r.dp_c_pa},
          {"bracket_pa", {r.lo_pa, r.hi_pa}},
          {"converged", r.converged},
          {"status", r.status},
          {"density_scale", r.density_scale},
          {"max_reynolds", re},
          {"max_mach", ma},
          {"evaluations", evs}};
}

}  // namespace pcrit
