#pragma once
// One point's ΔP_c split in two: what the database holds (keys, the evaluations a bisection may
// reuse, the finished point) and the bisection itself. The two halves can run in different
// processes: a forked child or an MPI rank computes, and one process alone writes the store.
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "solver/common/errors.hpp"
#include "solver/critical/critical_pressure.hpp"

namespace pcrit {

struct PointJob {
  int index = 0;               // the point's place in its sweep's grid
  BisectionOptions bisection;  // with this point's first pressure
  std::string evaluation_key, evaluation_inputs;  // key of the point's evaluations, and what it hashes
  std::string point_key, point_inputs;            // key of the finished point, and what it hashes
  std::vector<Evaluation> reusable;               // stored evaluations the bisection answers from
};

// The bisection's settings at `scene`: its first pressure from options.initial_guess_pa, else the
// scaling estimate 3.56 G_s/R0 (unless options.initial_from_scaling is off).
BisectionOptions point_bisection(const Scene& scene, const CriticalOptions& options);

// Keys, first pressure and (when the factory's evaluations are reusable and options.use_cache)
// the stored evaluations of `scene`. `store` may be null: no reuse.
PointJob prepare_point(const Scene& scene, int index, const CriticalOptions& options, const EvaluatorFactory& factory,
                       const ResultStore* store);

// The bisection of a prepared point. Every evaluation, run or answered from job.reusable (then
// `cached`), goes to on_evaluation in order. A NumericalError propagates after `so_far` (if
// given) received the bracket reached and the evaluations made.
CriticalResult run_point(const Scene& scene, const PointJob& job, const EvaluatorFactory& factory,
                         const EvaluationCallback& on_evaluation, CriticalResult* so_far = nullptr);

// How a point that ended in a blown-up run is stored and reported: "numerical_failure (…)".
std::string failure_status(const NumericalError& e);

// What one process sends another about a point: the job, each evaluation, the end. One JSON
// object per message (doubles round-trip exactly, so a stored ΔP is the ΔP that ran).
nlohmann::json to_json(const PointJob& job);
PointJob point_job_from_json(const nlohmann::json& j);
Evaluation evaluation_from_json(const nlohmann::json& j);

}  // namespace pcrit
