#include "solver/sweep/run_sweep.hpp"

#include <algorithm>
#include <chrono>
#include <deque>
#include <map>
#include <numeric>

#include "solver/common/errors.hpp"
#include "solver/common/interrupt.hpp"
#include "solver/critical/result_store.hpp"
#include "solver/scene/scene_fields.hpp"

namespace pcrit {

namespace {
using Clock = std::chrono::steady_clock;

SweepPointResult result_of(const GridPoint& p, const CriticalResult& c, int evaluations, double wall_s,
                           bool from_store) {
  return {p, c.dp_c_pa, c.lo_pa, c.hi_pa, c.converged, c.status, evaluations, wall_s, from_store};
}

// The dispatcher: a queue of points, the slots' running points, the store.
class Sweep {
 public:
  Sweep(const std::vector<GridPoint>& points, const CriticalOptions& options, const EvaluatorFactory& factory,
        PointExecutor& executor, const SweepCallbacks& callbacks, const SweepOptions& sweep_options)
      : points_(points), options_(options), factory_(factory), exec_(executor), callbacks_(callbacks),
        sweep_options_(sweep_options),
        store_(options.db_path), results_(points.size()), attempts_(points.size(), 0),
        running_(executor.slots()) {
    for (const auto& p : points) validate_scene(p.scene);
    std::vector<int> order(points.size());
    std::iota(order.begin(), order.end(), 0);
    if (executor.slots() > 1 && factory.expected_cost) {
      std::vector<double> cost(points.size());
      for (std::size_t i = 0; i < points.size(); ++i)
        cost[i] = factory.expected_cost(points[i].scene, point_bisection(points[i].scene, options));
      std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return cost[a] > cost[b]; });
    }
    queue_.assign(order.begin(), order.end());
    progress_.total = static_cast<int>(points.size());
    events_.evaluation = [this](int slot, const Evaluation& ev, const CriticalResult& s) { on_evaluation(slot, ev, s); };
    events_.end = [this](int slot, const PointEnd& end) { on_end(slot, end); };
  }

  std::vector<SweepPointResult> run() {
    try {
      while (!queue_.empty() || busy() > 0) {
        throw_if_interrupted();
        fill_free_slots();
        if (busy() > 0) exec_.wait(events_, 0.2);
      }
    } catch (...) {
      exec_.cancel();
      throw;
    }
    std::vector<SweepPointResult> out;
    for (auto& r : results_) out.push_back(*r);
    return out;
  }

 private:
  struct Running {
    bool busy = false;
    PointJob job;
    CriticalResult so_far;
    Clock::time_point t0;
  };

  int busy() const {
    return static_cast<int>(std::count_if(running_.begin(), running_.end(), [](const Running& r) { return r.busy; }));
  }

  // Takes points off the queue for every free slot: stored points are finished at once. A point
  // that died on a slot goes to another one when another is free.
  void fill_free_slots() {
    for (int slot = 0; slot < exec_.slots() && !queue_.empty(); ++slot) {
      while (!running_[slot].busy && !queue_.empty()) {
        auto it = std::find_if(queue_.begin(), queue_.end(), [&](int i) {
          return exec_.slots() == 1 || died_on_.count(i) == 0 || died_on_.at(i) != slot;
        });
        if (it == queue_.end()) break;
        const int i = *it;
        queue_.erase(it);
        PointJob job = prepare_point(points_[i].scene, i, options_, factory_, &store_);
        if (options_.use_cache && attempts_[i] == 0) {
          if (const auto stored = store_.find_critical(job.point_key)) {
            CriticalResult c;
            c.dp_c_pa = stored->dp_c_pa;
            c.lo_pa = stored->lo_pa;
            c.hi_pa = stored->hi_pa;
            c.converged = stored->converged;
            c.status = stored->status;
            finish(i, result_of(points_[i], c, stored->evaluations, stored->wall_s, true));
            continue;
          }
        }
        store_.describe_key(job.evaluation_key, job.evaluation_inputs);
        ++attempts_[i];
        running_[slot] = {true, job, {}, Clock::now()};
        ++progress_.running;
        exec_.start(slot, running_[slot].job, events_);
      }
    }
  }

  void on_evaluation(int slot, const Evaluation& ev, const CriticalResult& s) {
    Running& r = running_.at(slot);
    if (!ev.cached) store_.store_evaluation(r.job.evaluation_key, ev);
    r.so_far.lo_pa = s.lo_pa;
    r.so_far.hi_pa = s.hi_pa;
    r.so_far.evaluations.push_back(ev);
    if (callbacks_.evaluation) callbacks_.evaluation(points_[r.job.index], ev, s);
  }

  void on_end(int slot, const PointEnd& end) {
    Running& r = running_.at(slot);
    r.busy = false;
    --progress_.running;
    const int i = r.job.index;
    const double wall = std::chrono::duration<double>(Clock::now() - r.t0).count();
    if (end.died) {
      died_on_[i] = slot;
      const bool retry = attempts_[i] < sweep_options_.max_attempts;
      if (callbacks_.death) callbacks_.death(points_[i], end.death, exec_.slot_name(slot), retry);
      if (retry) {
        queue_.push_front(i);
        return;
      }
      CriticalResult c = r.so_far;
      c.converged = false;
      c.status = "worker_died (" + end.death + " on " + exec_.slot_name(slot) + ", " +
                 std::to_string(attempts_[i]) + " attempts)";
      finish(i, result_of(points_[i], c, static_cast<int>(c.evaluations.size()), wall, false));
      return;
    }
    // The evaluations are the ones this process received (and stored), whatever the slot counted.
    CriticalResult c = end.result;
    c.evaluations = r.so_far.evaluations;
    store_.store_critical(r.job.point_key, r.job.point_inputs, c, end.wall_s);
    computed_wall_s_ += wall;
    ++computed_;
    finish(i, result_of(points_[i], c, static_cast<int>(c.evaluations.size()), end.wall_s, false));
  }

  void finish(int i, const SweepPointResult& r) {
    results_[i] = r;
    ++progress_.done;
    if (is_failure(r)) ++progress_.failed;
    progress_.eta_s = -1;
    if (computed_ > 0) {
      // Work left at the mean cost of a computed point, shared by the slots.
      const double mean = computed_wall_s_ / computed_;
      double left = mean * static_cast<double>(queue_.size());
      for (const auto& s : running_)
        if (s.busy) left += std::max(0.0, mean - std::chrono::duration<double>(Clock::now() - s.t0).count());
      progress_.eta_s = left / exec_.slots();
    }
    if (callbacks_.point) callbacks_.point(r, progress_);
  }

  const std::vector<GridPoint>& points_;
  const CriticalOptions& options_;
  const EvaluatorFactory& factory_;
  PointExecutor& exec_;
  SweepCallbacks callbacks_;
  SweepOptions sweep_options_;
  ResultStore store_;
  std::vector<std::optional<SweepPointResult>> results_;
  std::vector<int> attempts_;
  std::map<int, int> died_on_;  // point → the slot it last died on
  std::vector<Running> running_;
  std::deque<int> queue_;
  PointEvents events_;
  SweepProgress progress_;
  double computed_wall_s_ = 0;
  int computed_ = 0;
};
}  // namespace

bool is_failure(const SweepPointResult& r) {
  return r.status.rfind("numerical_failure", 0) == 0 || r.status.rfind("worker_died", 0) == 0;
}

std::vector<SweepPointResult> run_sweep(const std::vector<GridPoint>& points, const CriticalOptions& options,
                                        const EvaluatorFactory& factory, PointExecutor& executor,
                                        const SweepCallbacks& callbacks, const SweepOptions& sweep_options) {
  if (options.db_path.empty()) throw InputError("--db is required for a sweep (it is what makes it resumable)");
  return Sweep(points, options, factory, executor, callbacks, sweep_options).run();
}

std::vector<SweepPointResult> run_sweep(const std::vector<GridPoint>& points, const CriticalOptions& options,
                                        const EvaluatorFactory& factory,
                                        const std::function<void(const SweepPointResult&, int, int)>& on_point,
                                        const EvaluationCallback& on_evaluation) {
  InProcessExecutor here(points, factory);
  int n = 0;
  SweepCallbacks callbacks;
  callbacks.point = [&](const SweepPointResult& r, const SweepProgress& p) {
    if (on_point) on_point(r, n++, p.total);
  };
  callbacks.evaluation = [&](const GridPoint&, const Evaluation& ev, const CriticalResult& s) {
    if (on_evaluation) on_evaluation(ev, s);
  };
  return run_sweep(points, options, factory, here, callbacks);
}

}  // namespace pcrit
