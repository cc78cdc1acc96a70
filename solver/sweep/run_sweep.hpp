#pragma once
// A sweep: ΔP_c at every point of a grid, each finished point and every evaluation stored in
// SQLite by this process alone, the points computed on an executor's slots (point_executor.hpp).
//
// - Points already stored are not recomputed; within an unfinished point the stored evaluations
//   are reused (when the factory allows), so an interrupted sweep resumes where it stopped.
// - A point whose run trips a stability guard gets status "numerical_failure (…)", the bracket
//   reached, and is stored like any other; the sweep goes on.
// - A point whose slot died is handed to another slot (another rank, when there is one), up to
//   max_attempts in all; then it is reported "worker_died (…)" and not stored, so that a rerun
//   tries it again.
// - With one slot the points run in grid order (so a first guess learnt from the points before
//   is reproducible); with more, the longest expected first when the factory estimates costs.
#include <functional>
#include <vector>

#include "solver/sweep/point_executor.hpp"

namespace pcrit {

struct SweepPointResult {
  GridPoint point;
  double dp_c_pa, lo_pa, hi_pa;
  bool converged;
  std::string status;
  int evaluations;
  double wall_s;
  bool from_store;  // finished in an earlier (possibly interrupted) sweep
};

// Where the sweep stands, after each point.
struct SweepProgress {
  int done = 0, total = 0;  // finished points (stored ones included) of all
  int failed = 0;           // finished with a numerical failure, or given up after deaths
  int running = 0;
  double eta_s = -1;        // time left at the mean wall time of the points computed so far; < 0: unknown
};

struct SweepOptions {
  int max_attempts = 2;  // a point's slot may die this many times before the point is given up
};

// What a sweep tells as it goes (each may be empty).
struct SweepCallbacks {
  std::function<void(const SweepPointResult&, const SweepProgress&)> point;                    // a point finished
  std::function<void(const GridPoint&, const Evaluation&, const CriticalResult&)> evaluation;  // one ΔP decided
  // A point's slot died: why, where, and whether the point goes to another slot.
  std::function<void(const GridPoint&, const std::string& death, const std::string& slot, bool retried)> death;
};

// Throws InputError without options.db_path. Results are in grid order.
std::vector<SweepPointResult> run_sweep(const std::vector<GridPoint>& points, const CriticalOptions& options,
                                        const EvaluatorFactory& factory, PointExecutor& executor,
                                        const SweepCallbacks& callbacks = {}, const SweepOptions& sweep_options = {});

// The same in this process, one point after the other.
std::vector<SweepPointResult> run_sweep(const std::vector<GridPoint>& points, const CriticalOptions& options,
                                        const EvaluatorFactory& factory,
                                        const std::function<void(const SweepPointResult&, int index, int total)>&
                                            on_point = {},
                                        const EvaluationCallback& on_evaluation = {});

// A failure a sweep reports and exits 3 for: a numerical failure, or a point given up after deaths.
bool is_failure(const SweepPointResult& r);

}  // namespace pcrit
