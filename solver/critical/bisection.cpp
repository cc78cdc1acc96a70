#include "solver/critical/bisection.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "solver/common/errors.hpp"
#include "solver/critical/forked_evaluations.hpp"

namespace pcrit {

namespace {
class Search {
 public:
  Search(OutcomeEvaluator& e, const BisectionOptions& o, const EvaluationCallback& cb) : eval_(e), opt_(o), cb_(cb) {}

  // The decided outcome at dp, or Undecided after the retries or with the budget spent.
  Outcome run(double dp) {
    return decide_pressure(eval_, dp, opt_, [&](const Evaluation& ev) { record(ev); }, [&] {
      if (static_cast<int>(res_.evaluations.size()) < opt_.max_evaluations) return true;
      budget_exhausted_ = true;
      return false;
    });
  }

  // The decided outcome at each pressure (or Undecided), each in a forked child.
  std::vector<Outcome> run_at_once(std::vector<double> dps) {
    std::sort(dps.begin(), dps.end());
    if (static_cast<int>(res_.evaluations.size() + dps.size()) > opt_.max_evaluations) {
      budget_exhausted_ = true;
      return std::vector<Outcome>(dps.size(), Outcome::Undecided);
    }
    std::vector<Outcome> outcomes;
    for (const auto& evs : evaluate_in_children(eval_, dps, opt_)) {
      for (const Evaluation& ev : evs) record(ev);
      outcomes.push_back(evs.empty() ? Outcome::Undecided : evs.back().outcome);
    }
    return outcomes;
  }

  // The bracket takes an outcome only where it lies inside the bracket so far. One pressure at a time
  // every pressure does; two at once, in increasing ΔP, a block above a pass is recorded and not used,
  // as it would have been had the runs come one after the other.
  void record(const Evaluation& ev) {
    res_.evaluations.push_back(ev);
    const bool inside = ev.dp_pa > res_.lo_pa && (res_.hi_pa == 0 || ev.dp_pa < res_.hi_pa);
    if (inside && ev.outcome == Outcome::Blocked) res_.lo_pa = ev.dp_pa;
    if (inside && ev.outcome == Outcome::Passed) res_.hi_pa = ev.dp_pa;
    if (cb_) cb_(ev, res_);
  }

  CriticalResult solve() {
    const bool at_once = opt_.points_at_once > 1;
    const auto decide = [&](double p) { return at_once ? run_at_once({p}).front() : run(p); };
    double dp = std::clamp(opt_.initial_dp_pa, opt_.min_dp_pa, opt_.max_dp_pa);
    Outcome o = decide(dp);
    // Expansion until bracketed, one pressure at a time.
    while (o != Outcome::Undecided && !(res_.lo_pa > 0 && res_.hi_pa > 0)) {
      if (o == Outcome::Passed) {
        if (dp <= opt_.min_dp_pa) return finish("passes_at_min");
        dp = std::max(opt_.min_dp_pa, dp / opt_.expand_factor);
      } else {
        if (dp >= opt_.max_dp_pa) return finish("blocks_at_max");
        dp = std::min(opt_.max_dp_pa, dp * opt_.expand_factor);
      }
      o = decide(dp);
    }
    // Halving, or cutting at the two thirds at once.
    while (o != Outcome::Undecided && !budget_exhausted_ && !within_tolerance()) {
      if (!at_once) {
        o = run(0.5 * (res_.lo_pa + res_.hi_pa));
        continue;
      }
      const double third = (res_.hi_pa - res_.lo_pa) / 3.0;
      for (Outcome k : run_at_once({res_.lo_pa + third, res_.lo_pa + 2.0 * third}))
        if (k == Outcome::Undecided) o = k;
    }
    if (budget_exhausted_) return finish("max_evaluations");
    if (o == Outcome::Undecided) return finish("undecided");
    return finish("converged");
  }

 private:
  bool within_tolerance() const {
    return res_.hi_pa - res_.lo_pa <= opt_.rel_tol * 0.5 * (res_.hi_pa + res_.lo_pa);
  }
  CriticalResult finish(const std::string& status) {
    res_.status = status;
    res_.converged = status == "converged";
    res_.dp_c_pa = (res_.lo_pa > 0 && res_.hi_pa > 0) ? 0.5 * (res_.lo_pa + res_.hi_pa) : 0.0;
    return res_;
  }

  OutcomeEvaluator& eval_;
  const BisectionOptions& opt_;
  const EvaluationCallback& cb_;
  CriticalResult res_;
  bool budget_exhausted_ = false;
};
}  // namespace

Outcome decide_pressure(OutcomeEvaluator& evaluator, double dp_pa, const BisectionOptions& options,
                        const std::function<void(const Evaluation&)>& record, const std::function<bool()>& may_run) {
  double factor = 1.0;
  for (int attempt = 0; attempt <= options.undecided_retries; ++attempt) {
    if (may_run && !may_run()) return Outcome::Undecided;
    Evaluation ev = evaluator.evaluate(dp_pa, factor);
    ev.dp_pa = dp_pa;
    ev.t_max_factor = factor;
    record(ev);
    if (ev.outcome != Outcome::Undecided) return ev.outcome;
    factor *= options.t_max_growth;
  }
  return Outcome::Undecided;
}

CriticalResult bisect_critical_pressure(OutcomeEvaluator& evaluator, const BisectionOptions& options,
                                        const EvaluationCallback& on_evaluation) {
  if (!(options.rel_tol > 0 && options.rel_tol < 1))
    throw InputError("--tol = " + std::to_string(options.rel_tol) + " is outside the allowed range (0, 1)");
  if (!(options.expand_factor > 1)) throw InputError("bisection expand factor must be > 1");
  if (!(options.min_dp_pa > 0 && options.min_dp_pa < options.max_dp_pa))
    throw InputError("bisection pressure range must satisfy 0 < min < max");
  if (options.points_at_once < 1 || options.points_at_once > 2)
    throw InputError("--points-at-once = " + std::to_string(options.points_at_once) + " is outside the allowed range [1, 2]");
  return Search(evaluator, options, on_evaluation).solve();
}

}  // namespace pcrit
