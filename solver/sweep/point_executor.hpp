#pragma once
// Where a sweep's points are computed: a number of slots, each computing one point at a time
// and reporting its evaluations and its end to the sweep (run_sweep.hpp), which alone writes the
// database. Slots: this process (InProcessExecutor), forked children (fork_executor.hpp), MPI
// ranks (solver/sweep/mpi).
#include <functional>
#include <string>
#include <vector>

#include "solver/critical/point_job.hpp"
#include "solver/sweep/sweep_grid.hpp"

namespace pcrit {

// How a slot's point ended. A point that died (its process killed, crashed) is not a result of
// the point: the sweep hands it to another slot.
struct PointEnd {
  CriticalResult result;  // as far as it got; status "numerical_failure (…)" when a guard tripped
  double wall_s = 0;
  bool died = false;
  std::string death;  // why, when it died: "killed by signal 9 (Killed)", …
};

// What a slot reports, in order: evaluations, then one end.
struct PointEvents {
  std::function<void(int slot, const Evaluation&, const CriticalResult& so_far)> evaluation;
  std::function<void(int slot, const PointEnd&)> end;
};

class PointExecutor {
 public:
  virtual ~PointExecutor() = default;
  virtual int slots() const = 0;
  virtual std::string slot_name(int slot) const = 0;  // for messages: "this process", "rank 3"
  // Starts job on a free slot. May compute the whole point (and report its end) before it returns.
  virtual void start(int slot, const PointJob& job, const PointEvents& events) = 0;
  // Reports what running slots sent, waiting at most timeout_s for something to report.
  virtual void wait(const PointEvents& events, double timeout_s) = 0;
  // Stops every running point (an interrupted sweep); what they sent before is reported.
  virtual void cancel() {}
};

// One slot: the point is computed in this process, inside start(). A NumericalError ends the
// point as failed; any other exception (Interrupted among them) goes to the caller.
class InProcessExecutor : public PointExecutor {
 public:
  InProcessExecutor(const std::vector<GridPoint>& points, const EvaluatorFactory& factory)
      : points_(points), factory_(factory) {}
  int slots() const override { return 1; }
  std::string slot_name(int) const override { return "this process"; }
  void start(int slot, const PointJob& job, const PointEvents& events) override;
  void wait(const PointEvents&, double) override {}

 private:
  const std::vector<GridPoint>& points_;
  const EvaluatorFactory& factory_;
};

// Computes a job as every slot does: each evaluation to on_evaluation, the end returned (a
// NumericalError becomes a failed end; other exceptions go on).
PointEnd compute_point(const std::vector<GridPoint>& points, const EvaluatorFactory& factory, const PointJob& job,
                       const std::function<void(const Evaluation&, const CriticalResult&)>& on_evaluation);

}  // namespace pcrit
