// Sweep grids and resumable sweeps over a stand-in model with a known ΔP_c.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "solver/common/errors.hpp"
#include "solver/common/interrupt.hpp"
#include "solver/critical/coupled_evaluator.hpp"
#include "solver/critical/critical_pressure.hpp"
#include "solver/sweep/run_sweep.hpp"
#include "solver/run/cell_run.hpp"
#include "tests/support/standin_evaluator.hpp"

namespace pcrit {
namespace {

TEST(SweepGrid, ParsesListsAndRanges) {
  const auto axes = parse_grid("t_um=3.0,3.6 w_um=1.8:3.0:0.3");
  ASSERT_EQ(axes.size(), 2u);
  EXPECT_EQ(axes[0].key, "t-um");
  EXPECT_EQ(axes[0].values, (std::vector<double>{3.0, 3.6}));
  EXPECT_EQ(axes[1].key, "w-um");
  ASSERT_EQ(axes[1].values.size(), 5u);
  EXPECT_NEAR(axes[1].values[4], 3.0, 1e-12);
  const auto points = expand_grid(Scene{}, axes);
  ASSERT_EQ(points.size(), 10u);
  EXPECT_NEAR(points[6].scene.geometry.t_m, 3.6e-6, 1e-18);
  EXPECT_NEAR(points[6].scene.geometry.w_m, 2.1e-6, 1e-18);
}

TEST(SweepGrid, BadSpecsNameTheAxis) {
  for (const std::string bad : {"t_um", "bogus_um=1,2", "w_um=1.8:3.0", "w_um=3:1:0.1", "w_um=1.8,abc",
                                "w_um=0.1", "t_um=3 t-um=3.6", ""}) {
    try {
      parse_grid(bad);
      FAIL() << "accepted '" << bad << "'";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("--grid"), std::string::npos) << e.what();
    }
  }
}

TEST(CriticalPressure, StandinThresholdWithinTolerance) {
  Counter n;
  CriticalOptions o;
  const Scene s;
  const CriticalResult r = critical_pressure(s, o, standin_factory(n));
  ASSERT_TRUE(r.converged);
  EXPECT_NEAR(r.dp_c_pa, standin_dp_c(s), 0.02 * standin_dp_c(s));
}

TEST(CriticalPressure, DoublingModuliDoublesTheStandin) {
  Counter n;
  CriticalOptions o;
  o.bisection.rel_tol = 0.005;
  Scene a, b;
  b.membrane.gs_n_per_m *= 2;
  b.membrane.kappa_j *= 2;
  const double ra = critical_pressure(a, o, standin_factory(n)).dp_c_pa;
  const double rb = critical_pressure(b, o, standin_factory(n)).dp_c_pa;
  EXPECT_NEAR(rb / ra, 2.0, 0.02);
}

TEST(CriticalPressure, AGoodPerSceneGuessWithASmallExpansionSavesRuns) {
  // The first run is at the scene's own guess, and a guess 10 % above ΔP_c with a 1.25 × bracket
  // needs fewer runs than the scaling guess with the default 2 × one, at the same tolerance.
  const Scene s;
  CriticalOptions cold;
  cold.bisection.rel_tol = 0.1;
  Counter n_cold;
  const CriticalResult a = critical_pressure(s, cold, standin_factory(n_cold));
  CriticalOptions warm = cold;
  warm.bisection.expand_factor = 1.25;
  warm.initial_guess_pa = [](const Scene& x) { return 1.1 * standin_dp_c(x); };
  Counter n_warm;
  const CriticalResult b = critical_pressure(s, warm, standin_factory(n_warm));
  ASSERT_TRUE(a.converged && b.converged);
  EXPECT_DOUBLE_EQ(b.evaluations.front().dp_pa, 1.1 * standin_dp_c(s));
  EXPECT_NEAR(b.dp_c_pa, standin_dp_c(s), 0.05 * standin_dp_c(s));
  EXPECT_LT(n_warm.runs, n_cold.runs) << n_warm.runs << " vs " << n_cold.runs;
  EXPECT_LE(n_warm.runs, 4);
}

TEST(Sweep, ResumesAfterInterruptionWithoutRecomputing) {
  const std::string db = temp_db("sweep_resume.db");
  const auto points = expand_grid(Scene{}, parse_grid("t_um=3.0,3.6 w_um=1.8:3.0:0.6"));
  CriticalOptions o;
  o.db_path = db;
  // First sweep is interrupted after 20 forward runs (mid-way through some point).
  Counter first;
  first.interrupt_after = 20;
  std::vector<SweepPointResult> done;
  EXPECT_THROW(run_sweep(points, o, standin_factory(first),
                         [&](const SweepPointResult& r, int, int) { done.push_back(r); }),
               Interrupted);
  ASSERT_GT(done.size(), 0u);
  ASSERT_LT(done.size(), points.size());
  // The rerun recomputes neither the finished points nor the finished evaluations.
  Counter second;
  const auto all = run_sweep(points, o, standin_factory(second));
  ASSERT_EQ(all.size(), points.size());
  for (std::size_t i = 0; i < done.size(); ++i) EXPECT_TRUE(all[i].from_store);
  // An uninterrupted sweep from scratch needs first.runs + second.runs forward runs exactly.
  Counter fresh;
  CriticalOptions o2 = o;
  o2.db_path = temp_db("sweep_fresh.db");
  const auto ref = run_sweep(points, o2, standin_factory(fresh));
  EXPECT_EQ(first.runs + second.runs, fresh.runs);
  for (std::size_t i = 0; i < points.size(); ++i) {
    EXPECT_DOUBLE_EQ(all[i].dp_c_pa, ref[i].dp_c_pa);
    EXPECT_TRUE(all[i].converged);
    EXPECT_NEAR(all[i].dp_c_pa, standin_dp_c(points[i].scene), 0.02 * standin_dp_c(points[i].scene));
  }
  // A third run is served entirely from the store.
  Counter third;
  run_sweep(points, o, standin_factory(third));
  EXPECT_EQ(third.runs, 0);
}

TEST(Sweep, APointThatBlowsUpIsStoredAndTheOthersStillRun) {
  // Stand-in whose runs at the narrowest w trip a guard above 0.9 ΔP_c (as a coarse membrane
  // tears in a tight pore): that point ends "numerical_failure (…)" with the bracket reached,
  // the next points still converge, and a rerun repeats none of it.
  class Eval : public OutcomeEvaluator {
   public:
    Eval(double c, bool fragile, int& runs) : c_(c), fragile_(fragile), runs_(runs) {}
    Evaluation evaluate(double dp, double) override {
      ++runs_;
      if (fragile_ && dp > 0.9 * c_) throw NumericalError("membrane_stretch", 42, "edge too long");
      Evaluation e;
      e.outcome = dp > c_ ? Outcome::Passed : Outcome::Blocked;
      return e;
    }

   private:
    double c_;
    bool fragile_;
    int& runs_;
  };
  int runs = 0;
  EvaluatorFactory f;
  f.make = [&runs](const Scene& s) {
    return std::make_unique<Eval>(standin_dp_c(s), s.geometry.w_m < 2.0e-6, runs);
  };
  f.run_options = {{"model", "fragile-standin"}};
  CriticalOptions o;
  o.db_path = temp_db("sweep_fragile.db");
  o.initial_guess_pa = [](const Scene& s) { return 0.5 * standin_dp_c(s); };
  const auto points = expand_grid(Scene{}, parse_grid("w_um=1.8,2.4,3.0"));
  const auto r = run_sweep(points, o, f);
  ASSERT_EQ(r.size(), 3u);
  EXPECT_EQ(r[0].status.rfind("numerical_failure (", 0), 0u) << r[0].status;
  EXPECT_NE(r[0].status.find("membrane_stretch"), std::string::npos) << r[0].status;
  EXPECT_FALSE(r[0].converged);
  EXPECT_GT(r[0].lo_pa, 0.0);  // the blocked runs below the failure are kept
  EXPECT_LT(r[0].lo_pa, 0.9 * standin_dp_c(points[0].scene));
  for (int i : {1, 2}) {
    EXPECT_TRUE(r[i].converged) << r[i].status;
    EXPECT_NEAR(r[i].dp_c_pa, standin_dp_c(points[i].scene), 0.02 * standin_dp_c(points[i].scene));
  }
  const int first = runs;
  const auto again = run_sweep(points, o, f);
  EXPECT_EQ(runs, first);
  EXPECT_TRUE(again[0].from_store);
  EXPECT_EQ(again[0].status, r[0].status);
}

// One point's ΔP_c found outside a sweep is stored as a finished point: a sweep over that point
// finds it without running, and the database's rows (what `pcrit table` reads) hold it. A
// point whose run blew up is stored as its failure, and the error still reaches the caller.
TEST(CriticalPressure, TheFinishedPointIsStoredForSweepsAndTables) {
  const std::string db = temp_db("critical_point.db");
  CriticalOptions o;
  o.db_path = db;
  Counter a;
  const CriticalResult one = critical_pressure(Scene{}, o, standin_factory(a));
  ASSERT_TRUE(one.converged);
  const auto rows = ResultStore(db).critical_rows();
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_DOUBLE_EQ(rows[0].result.dp_c_pa, one.dp_c_pa);
  EXPECT_NE(rows[0].evaluation_json.find("standin"), std::string::npos);
  Counter b;
  const auto swept = run_sweep({GridPoint{Scene{}, {}}}, o, standin_factory(b));
  EXPECT_EQ(b.runs, 0);
  EXPECT_TRUE(swept.at(0).from_store);
  EXPECT_DOUBLE_EQ(swept.at(0).dp_c_pa, one.dp_c_pa);

  class Fragile : public OutcomeEvaluator {
   public:
    Evaluation evaluate(double dp, double) override {
      if (dp > 1.0) throw NumericalError("mach", 7, "too fast");
      Evaluation e;
      e.outcome = Outcome::Blocked;
      return e;
    }
  };
  EvaluatorFactory f;
  f.make = [](const Scene&) { return std::make_unique<Fragile>(); };
  f.run_options = {{"model", "fragile"}};
  o.initial_guess_pa = [](const Scene&) { return 0.8; };
  EXPECT_THROW(critical_pressure(Scene{}, o, f), NumericalError);
  const auto after = ResultStore(db).critical_rows();
  ASSERT_EQ(after.size(), 2u);
  EXPECT_FALSE(after[1].result.converged);
  EXPECT_NE(after[1].result.status.find("numerical_failure ("), std::string::npos) << after[1].result.status;
  EXPECT_NE(after[1].result.status.find("mach"), std::string::npos) << after[1].result.status;
  EXPECT_DOUBLE_EQ(after[1].result.lo_pa, 0.8);  // the blocked run before the failure
}

TEST(CriticalPressure, NoCacheRunsAgain) {
  const std::string db = temp_db("nocache.db");
  CriticalOptions o;
  o.db_path = db;
  Counter a;
  critical_pressure(Scene{}, o, standin_factory(a));
  Counter b;
  critical_pressure(Scene{}, o, standin_factory(b));
  EXPECT_EQ(b.runs, 0);
  o.use_cache = false;
  Counter c;
  critical_pressure(Scene{}, o, standin_factory(c));
  EXPECT_EQ(c.runs, a.runs);
}

TEST(CriticalPressure, KeyChangesWithRunOptionsAndScene) {
  const nlohmann::json r1 = {{"t_max_s", 0.5}}, r2 = {{"t_max_s", 1.0}};
  Scene s;
  const std::string k = evaluation_key(s, r1);
  EXPECT_NE(k, evaluation_key(s, r2));
  Scene p = s;
  p.dp_pa = 1.0;  // ΔP is not part of the key: it is stored per evaluation
  EXPECT_EQ(k, evaluation_key(p, r1));
  p.d_over_r0 = 0.3;
  EXPECT_NE(k, evaluation_key(p, r1));
}

// A run with the fluid–wall spring at full k from t = 0 is another run (the ramp flips single
// outcomes inside the threshold band).
TEST(CriticalPressure, KeyHoldsTheFluidWallSpringRamp) {
  RunOptions ramped, unramped;
  unramped.ramp_fluid_wall_spring = false;
  const Scene s;
  EXPECT_NE(evaluation_key(s, ramped.to_json()), evaluation_key(s, unramped.to_json()));
}

// How often a run reports progress changes nothing it computes: the same key, so a sweep resumed
// with another --progress-s is served its stored runs.
TEST(CriticalPressure, KeyIgnoresTheProgressInterval) {
  CoupledEvaluatorOptions quiet, chatty;
  chatty.progress_interval_s = 5.0;
  const Scene s;
  EXPECT_EQ(evaluation_key(s, coupled_evaluator_factory(quiet).run_options),
            evaluation_key(s, coupled_evaluator_factory(chatty).run_options));
}

}  // namespace
}  // namespace pcrit
