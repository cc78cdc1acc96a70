// Sweeps over several slots: forked children give what this process gives, a child that dies
// hands its point to another slot, the longest points go first, and the progress adds up.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <unistd.h>

#include <csignal>
#include <set>

#include "solver/critical/result_store.hpp"
#include "solver/sweep/fork_executor.hpp"
#include "solver/sweep/point_messages.hpp"
#include "solver/sweep/run_sweep.hpp"
#include "tests/support/standin_evaluator.hpp"

namespace pcrit {
namespace {

std::vector<GridPoint> grid() { return expand_grid(Scene{}, parse_grid("t_um=3.0,3.6 w_um=1.8:3.0:0.6")); }

// The stored finished points, as (ΔP_c, lo, hi, status, evaluations), ordered by key.
std::vector<std::tuple<double, double, double, std::string, int>> stored_points(const std::string& db) {
  std::vector<std::tuple<double, double, double, std::string, int>> out;
  for (const auto& r : ResultStore(db).critical_rows())
    out.emplace_back(r.result.dp_c_pa, r.result.lo_pa, r.result.hi_pa, r.result.status, r.result.evaluations);
  std::sort(out.begin(), out.end());
  return out;
}

TEST(SweepSlots, ForkedChildrenStoreWhatThisProcessStores) {
  const auto points = grid();
  CriticalOptions here_o, forked_o;
  here_o.db_path = temp_db("slots_here.db");
  forked_o.db_path = temp_db("slots_forked.db");
  Counter n;
  const EvaluatorFactory f = standin_factory(n);
  InProcessExecutor here(points, f);
  const auto a = run_sweep(points, here_o, f, here);
  ForkExecutor children(points, f, 2, 1);
  int evaluations = 0;
  SweepCallbacks tell;
  tell.evaluation = [&](const GridPoint&, const Evaluation&, const CriticalResult&) { ++evaluations; };
  const auto b = run_sweep(points, forked_o, f, children, tell);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].dp_c_pa, b[i].dp_c_pa);  // bit for bit: the same bisection on the same doubles
    EXPECT_EQ(a[i].evaluations, b[i].evaluations);
    EXPECT_TRUE(b[i].converged);
  }
  EXPECT_EQ(stored_points(here_o.db_path), stored_points(forked_o.db_path));
  EXPECT_EQ(ResultStore(forked_o.db_path).evaluations(evaluation_key(points[0].scene, f.run_options)).size(),
            static_cast<std::size_t>(b[0].evaluations));
  int total = 0;
  for (const auto& r : b) total += r.evaluations;
  EXPECT_EQ(evaluations, total);  // every evaluation came back from the children
}

// A model whose first run anywhere kills its own process (as the kernel's OOM killer or a
// segfault would): the marker file says whether that has happened. It is created exclusively, so
// of two children that start at once only one dies (a test-then-write let both die).
EvaluatorFactory dies_once_factory(const std::string& marker, Counter& n) {
  EvaluatorFactory f = standin_factory(n);
  auto inner = f.make;
  f.make = [inner, marker](const Scene& s) {
    const int fd = ::open(marker.c_str(), O_CREAT | O_EXCL | O_WRONLY, 0644);
    if (fd >= 0) {
      ::close(fd);
      std::raise(SIGKILL);
    }
    return inner(s);
  };
  return f;
}

TEST(SweepSlots, APointWhoseChildDiesGoesToAnotherSlotAndEndsAsIfNothingHappened) {
  const auto points = grid();
  const std::string marker = ::testing::TempDir() + "slots_died_marker";
  std::remove(marker.c_str());
  Counter n;
  const EvaluatorFactory f = dies_once_factory(marker, n);
  CriticalOptions o;
  o.db_path = temp_db("slots_died.db");
  ForkExecutor children(points, f, 2, 1);
  std::vector<std::string> deaths;
  SweepCallbacks tell;
  tell.death = [&](const GridPoint&, const std::string& why, const std::string& slot, bool retried) {
    deaths.push_back(why + " on " + slot + (retried ? ", retried" : ""));
  };
  const auto r = run_sweep(points, o, f, children, tell);
  ASSERT_EQ(deaths.size(), 1u);
  EXPECT_NE(deaths[0].find("signal 9"), std::string::npos) << deaths[0];
  EXPECT_NE(deaths[0].find("retried"), std::string::npos) << deaths[0];
  CriticalOptions ref_o;
  ref_o.db_path = temp_db("slots_died_ref.db");
  Counter m;
  const auto ref = run_sweep(points, ref_o, standin_factory(m));
  for (std::size_t i = 0; i < r.size(); ++i) {
    EXPECT_TRUE(r[i].converged) << r[i].status;
    EXPECT_EQ(r[i].dp_c_pa, ref[i].dp_c_pa);
  }
  EXPECT_EQ(stored_points(o.db_path), stored_points(ref_o.db_path));
}

TEST(SweepSlots, APointThatAlwaysDiesIsGivenUpUnstoredAndTheRestFinish) {
  const auto points = grid();
  Counter n;
  EvaluatorFactory f = standin_factory(n);
  auto inner = f.make;
  f.make = [inner](const Scene& s) {
    if (s.geometry.w_m < 2.0e-6) {
      std::signal(SIGSEGV, SIG_DFL);  // a sanitizer's handler would turn the crash into an exit status
      std::raise(SIGSEGV);
    }
    return inner(s);
  };
  CriticalOptions o;
  o.db_path = temp_db("slots_always_dies.db");
  ForkExecutor children(points, f, 2, 1);
  int deaths = 0;
  SweepCallbacks tell;
  tell.death = [&](const GridPoint&, const std::string&, const std::string&, bool) { ++deaths; };
  SweepOptions so;
  so.max_attempts = 3;
  const auto r = run_sweep(points, o, f, children, tell, so);
  int given_up = 0;
  for (const auto& p : r) {
    if (p.point.scene.geometry.w_m < 2.0e-6) {
      ++given_up;
      EXPECT_EQ(p.status.rfind("worker_died (killed by signal 11", 0), 0u) << p.status;
      EXPECT_NE(p.status.find("3 attempts"), std::string::npos) << p.status;
      EXPECT_TRUE(is_failure(p));
    } else {
      EXPECT_TRUE(p.converged) << p.status;
    }
  }
  EXPECT_EQ(given_up, 2);
  EXPECT_EQ(deaths, 2 * 3);
  EXPECT_EQ(ResultStore(o.db_path).critical_rows().size(), points.size() - 2);  // a rerun tries them again
}

// Slots that finish a point at the next wait, recording the order they were given points in.
class RecordingExecutor : public PointExecutor {
 public:
  explicit RecordingExecutor(int n) : busy_(n, -1) {}
  int slots() const override { return static_cast<int>(busy_.size()); }
  std::string slot_name(int s) const override { return "slot " + std::to_string(s); }
  void start(int slot, const PointJob& job, const PointEvents&) override {
    busy_[slot] = job.index;
    order.push_back(job.index);
  }
  void wait(const PointEvents& events, double) override {
    for (int s = 0; s < slots(); ++s)
      if (busy_[s] >= 0) {
        busy_[s] = -1;
        PointEnd end;
        end.result.converged = true;
        end.result.status = "converged";
        end.result.dp_c_pa = 1.0;
        end.wall_s = 1.0;
        events.end(s, end);
        return;
      }
  }
  std::vector<int> order;

 private:
  std::vector<int> busy_;
};

TEST(SweepSlots, TheLongestExpectedPointsStartFirstAndTheProgressAddsUp) {
  const auto points = expand_grid(Scene{}, parse_grid("gs_n_per_m=2e-6,8e-6,4e-6,16e-6"));
  Counter n;
  EvaluatorFactory f = standin_factory(n);
  f.expected_cost = [](const Scene& s, const BisectionOptions&) { return s.membrane.gs_n_per_m; };
  CriticalOptions o;
  o.db_path = temp_db("slots_order.db");
  RecordingExecutor slots(2);
  std::vector<SweepProgress> progress;
  SweepCallbacks tell;
  tell.point = [&](const SweepPointResult&, const SweepProgress& p) { progress.push_back(p); };
  run_sweep(points, o, f, slots, tell);
  EXPECT_EQ(slots.order, (std::vector<int>{3, 1, 2, 0}));  // 16, 8, 4, 2 µN/m
  ASSERT_EQ(progress.size(), 4u);
  for (std::size_t k = 0; k < progress.size(); ++k) {
    EXPECT_EQ(progress[k].done, static_cast<int>(k) + 1);
    EXPECT_EQ(progress[k].total, 4);
    EXPECT_EQ(progress[k].failed, 0);
  }
  EXPECT_EQ(progress.back().running, 0);
  EXPECT_GE(progress.front().eta_s, 0.0);
  // One slot keeps the grid's order (a learnt first guess depends on it).
  RecordingExecutor one(1);
  CriticalOptions o1 = o;
  o1.db_path = temp_db("slots_order_one.db");
  run_sweep(points, o1, f, one);
  EXPECT_EQ(one.order, (std::vector<int>{0, 1, 2, 3}));
}

TEST(PointMessages, AChildThatEndsWithoutAnEndOrWithAnErrorDied) {
  std::vector<PointEnd> ends;
  int evaluations = 0;
  PointEvents events;
  events.evaluation = [&](int, const Evaluation&, const CriticalResult&) { ++evaluations; };
  events.end = [&](int, const PointEnd& e) { ends.push_back(e); };
  PointMessageDecoder d;
  Evaluation ev;
  ev.dp_pa = 0.1 + 0.2;  // not a short decimal: it must come back bit for bit
  ev.outcome = Outcome::Blocked;
  CriticalResult s;
  s.lo_pa = ev.dp_pa;
  d.line(0, evaluation_message(ev, s), events);
  d.exit(0, "", events);  // no end message
  d.line(0, error_message("out of memory"), events);
  d.exit(0, "", events);
  d.line(0, "{not json", events);
  d.exit(0, "", events);
  PointEnd good;
  good.result.status = "converged";
  d.line(0, end_message(good), events);
  d.exit(0, "killed by signal 9 (Killed)", events);  // an end, then killed: still a death
  d.line(0, end_message(good), events);
  d.exit(0, "", events);
  ASSERT_EQ(ends.size(), 5u);
  EXPECT_EQ(evaluations, 1);
  EXPECT_TRUE(ends[0].died);
  EXPECT_EQ(ends[0].death, "ended without a result");
  EXPECT_EQ(ends[1].death, "out of memory");
  EXPECT_NE(ends[2].death.find("unreadable"), std::string::npos);
  EXPECT_EQ(ends[3].death, "killed by signal 9 (Killed)");
  EXPECT_FALSE(ends[4].died);
  EXPECT_EQ(ends[4].result.status, "converged");
  // The round trip of an evaluation is exact.
  const nlohmann::json j = nlohmann::json::parse(evaluation_message(ev, s));
  EXPECT_EQ(evaluation_from_json(j["evaluation"]).dp_pa, 0.1 + 0.2);
}

}  // namespace
}  // namespace pcrit
