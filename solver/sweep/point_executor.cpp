#include "solver/sweep/point_executor.hpp"

#include <chrono>

namespace pcrit {

PointEnd compute_point(const std::vector<GridPoint>& points, const EvaluatorFactory& factory, const PointJob& job,
                       const std::function<void(const Evaluation&, const CriticalResult&)>& on_evaluation) {
  const auto t0 = std::chrono::steady_clock::now();
  PointEnd end;
  try {
    end.result = run_point(points.at(job.index).scene, job, factory, on_evaluation, &end.result);
  } catch (const NumericalError& e) {
    // A run that blew up ends its point, not the sweep: the bracket reached is kept.
    end.result.converged = false;
    end.result.status = failure_status(e);
  }
  end.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return end;
}

void InProcessExecutor::start(int slot, const PointJob& job, const PointEvents& events) {
  const PointEnd end = compute_point(points_, factory_, job, [&](const Evaluation& ev, const CriticalResult& s) {
    events.evaluation(slot, ev, s);
  });
  events.end(slot, end);
}

}  // namespace pcrit
