#pragma once
// ΔP_c(T, w, G_s, κ) of a scene: the bracketed bisection (bisection.hpp) over forward runs,
// with every evaluation cached in SQLite (result_store.hpp). Sweeps over grids: solver/sweep.
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "solver/critical/bisection.hpp"
#include "solver/critical/result_store.hpp"
#include "solver/scene/scene.hpp"

namespace pcrit {

// Builds the forward-run evaluator for a scene (the coupled SPH–membrane run, or a stand-in).
// `run_options` is everything besides the scene that can change an outcome (t_max, outcome
// thresholds, warm starts …) as JSON: it enters the cache key.
struct EvaluatorFactory {
  std::function<std::unique_ptr<OutcomeEvaluator>(const Scene&)> make;
  nlohmann::json run_options = nlohmann::json::object();
  // False when an outcome depends on the evaluations run before it in the same bisection (the
  // quasi-static loading path): stored evaluations are then recorded but not reused, so a resumed
  // point runs its bisection again; finished points are still taken from the store.
  bool evaluations_reusable = true;
  // Relative cost of a point (any unit), when the model can estimate it: a sweep over several
  // slots starts the longest first, so that the last to finish is not a long one started late.
  std::function<double(const Scene&, const BisectionOptions&)> expected_cost;
  // When set, every run of one ΔP_c uses the density scale this returns for the bracket's top
  // pressure (the highest the bisection may run): run_point starts at the first pressure and,
  // when the bracket must grow above it, begins again one expansion higher at that top's scale.
  std::function<double(const Scene&, double top_dp_pa)> density_scale_for_top;
};

struct CriticalOptions {
  BisectionOptions bisection;
  bool initial_from_scaling = true;  // first guess 3.56 G_s/R0 (ΔP_c = (G_s/R0) F, F = 3.56 at the paper's point) unless set
  // Per-scene first guess [Pa] (e.g. read off a table, calibration/first_guess.hpp); when set it
  // replaces both the scaling and bisection.initial_dp_pa.
  std::function<double(const Scene&)> initial_guess_pa;
  std::string db_path;               // "" = no cache
  bool use_cache = true;             // --no-cache: run everything again (still stores results)
};

// Cache key of a scene's evaluations: hash of the scene without ΔP, the run options and
// the code version. The inputs it hashes are returned in `inputs_json` if given.
std::string evaluation_key(const Scene& scene, const nlohmann::json& run_options, std::string* inputs_json = nullptr);

// With a database, the evaluations and the finished point (converged, undecided, or the
// numerical failure that ended it, before the error is rethrown) are stored; a sweep resumes
// from the points, `pcrit table` reads them.
CriticalResult critical_pressure(const Scene& scene, const CriticalOptions& options, const EvaluatorFactory& factory,
                                 const EvaluationCallback& on_evaluation = {});

nlohmann::json to_json(const Evaluation& ev);
nlohmann::json to_json(const CriticalResult& r);

}  // namespace pcrit
