#pragma once
// Bracketed bisection on ΔP for the critical pressure ΔP_c (docs/model.md, "The coupled run").
//
// 1. Evaluate the first guess; expand by `expand_factor` (down after a pass, up after a
//    block) until one pressure blocks and one passes, within [min_dp_pa, max_dp_pa].
// 2. Halve the bracket until (hi − lo) ≤ rel_tol · (hi + lo)/2 (or, with points_at_once = 2, cut it at
//    its two thirds at once). ΔP_c = (lo + hi)/2.
// Undecided policy: an undecided run (neither passed nor blocked by t_max) is repeated
// with t_max multiplied by `t_max_growth`, up to `undecided_retries` times. If it is still
// undecided the search stops there: the bracket [lo, hi] is still guaranteed (lo blocked,
// hi passed), the result says converged = false and status "undecided", and the undecided
// pressure is listed. It is never counted as passed or blocked.
#include <functional>
#include <string>
#include <vector>

#include "solver/critical/outcome.hpp"

namespace pcrit {

struct BisectionOptions {
  double initial_dp_pa = 5.0;
  double rel_tol = 0.02;
  double expand_factor = 2.0;
  double min_dp_pa = 0.01;
  double max_dp_pa = 1000.0;
  // Three retries watch a run up to 8 t_max. The coupled run goes on from where it stopped, so
  // a retry costs only the time the run still needs. Passage times grow like 1/ΔP: at T 4.0,
  // w 3.2 µm, 1.07 Pa passed at 1.22 s, beyond the 2 × 0.5 s one retry gives.
  int undecided_retries = 3;
  double t_max_growth = 2.0;
  int max_evaluations = 60;
  // 2: once bracketed, the bracket's two thirds are decided at once, each in its own process on one
  // thread (forked_evaluations.hpp), so a round cuts it to a third; every evaluation then runs in a
  // child. For independent evaluations only: no warm starts, no loading path.
  int points_at_once = 1;
};

struct CriticalResult {
  double dp_c_pa = 0.0;      // bracket midpoint (meaningful when converged)
  double lo_pa = 0.0;        // highest pressure that blocked (0 if none)
  double hi_pa = 0.0;        // lowest pressure that passed (0 if none)
  bool converged = false;
  // "converged", "undecided", "blocks_at_max" (ΔP_c > max_dp_pa), "passes_at_min"
  // (ΔP_c < min_dp_pa), "max_evaluations".
  std::string status;
  std::vector<Evaluation> evaluations;  // in the order they were asked for
  double density_scale = 0.0;           // the scale every run of the final bracket used (0: none)
};

// Called after each evaluation (progress reporting, persistence).
using EvaluationCallback = std::function<void(const Evaluation&, const CriticalResult& so_far)>;

// One pressure as the bisection decides it: a run, and while undecided a run to t_max_growth × the
// t_max before, up to undecided_retries times. Each evaluation goes to `record`; `may_run`, asked before
// each run, ends it undecided when false (the evaluation budget).
Outcome decide_pressure(OutcomeEvaluator& evaluator, double dp_pa, const BisectionOptions& options,
                        const std::function<void(const Evaluation&)>& record,
                        const std::function<bool()>& may_run = {});

CriticalResult bisect_critical_pressure(OutcomeEvaluator& evaluator, const BisectionOptions& options,
                                        const EvaluationCallback& on_evaluation = {});

}  // namespace pcrit
