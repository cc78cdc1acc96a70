// One density scale for every run of one ΔP_c, the one of the bracket's top pressure
// (EvaluatorFactory::density_scale_for_top, run_point), against a stand-in with a known threshold.
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <set>

#include "solver/critical/coupled_evaluator.hpp"
#include "solver/critical/critical_pressure.hpp"
#include "solver/critical/result_store.hpp"
#include "tests/support/temp_db.hpp"

namespace pcrit {
namespace {

// Passes above 10 Pa whatever its scale; records the scale each run was built with.
struct Runs {
  std::vector<std::pair<double, double>> dp_and_scale;
};

EvaluatorFactory scaled_standin(Runs& runs, double scale_times_top) {
  class Eval : public OutcomeEvaluator {
   public:
    Eval(double s, Runs& r) : s_(s), r_(r) {}
    Evaluation evaluate(double dp, double) override {
      r_.dp_and_scale.emplace_back(dp, s_);
      Evaluation e;
      e.outcome = dp > 10.0 ? Outcome::Passed : Outcome::Blocked;
      e.density_scale = s_;
      return e;
    }

   private:
    double s_;
    Runs& r_;
  };
  EvaluatorFactory f;
  f.make = [&runs](const Scene& s) { return std::make_unique<Eval>(s.fluid.density_scale, runs); };
  f.run_options = {{"model", "scaled-standin"}};
  // A scale ∝ 1/top, as the Reynolds bound gives in Stokes flow, capped at the scene's.
  f.density_scale_for_top = [scale_times_top](const Scene& s, double top) {
    return std::min(s.fluid.density_scale, scale_times_top / top);
  };
  return f;
}

CriticalOptions from(double first_pa) {
  CriticalOptions o;
  o.initial_from_scaling = false;
  o.bisection.initial_dp_pa = first_pa;
  o.bisection.rel_tol = 0.05;
  return o;
}

TEST(DensityScaleOfTheBracket, ABracketAboveTheFirstPressureIsRunAgainAtTheScaleOfItsTop) {
  Scene scene;
  scene.fluid.density_scale = 1000;  // the cap does not bind
  Runs runs;
  const CriticalResult r = critical_pressure(scene, from(3.0), scaled_standin(runs, 120.0));
  ASSERT_TRUE(r.converged) << r.status;
  EXPECT_LE(r.lo_pa, 10.0);
  EXPECT_GT(r.hi_pa, 10.0);
  // 3 blocks under top 3, 6 under top 6, 12 passes under top 12: the bracket's top is 12 Pa.
  EXPECT_DOUBLE_EQ(r.density_scale, 120.0 / 12.0);
  // Both ends of the final bracket ran at that scale, and nothing ran twice at one scale.
  std::set<std::pair<double, double>> seen;
  bool lo_at_final = false, hi_at_final = false;
  for (const auto& [dp, s] : runs.dp_and_scale) {
    EXPECT_TRUE(seen.insert({dp, s}).second) << dp << " Pa at scale " << s << " ran twice";
    lo_at_final |= dp == r.lo_pa && s == r.density_scale;
    hi_at_final |= dp == r.hi_pa && s == r.density_scale;
  }
  EXPECT_TRUE(lo_at_final);
  EXPECT_TRUE(hi_at_final);
  // Every run is in the result, the earlier tops' first.
  ASSERT_EQ(r.evaluations.size(), runs.dp_and_scale.size());
  EXPECT_DOUBLE_EQ(r.evaluations.front().density_scale, 120.0 / 3.0);
}

TEST(DensityScaleOfTheBracket, AFirstPressureThatPassesKeepsItsScaleForTheWholeBracket) {
  Scene scene;
  scene.fluid.density_scale = 1000;
  Runs runs;
  const CriticalResult r = critical_pressure(scene, from(20.0), scaled_standin(runs, 120.0));
  ASSERT_TRUE(r.converged) << r.status;
  EXPECT_DOUBLE_EQ(r.density_scale, 6.0);
  for (const auto& [dp, s] : runs.dp_and_scale) EXPECT_DOUBLE_EQ(s, 6.0) << dp;
}

TEST(DensityScaleOfTheBracket, WhenTheCapBindsAHigherTopRunsNothingAgain) {
  Scene scene;
  scene.fluid.density_scale = 5;  // below 120/top for every top up to 24 Pa
  Runs runs;
  const CriticalResult r = critical_pressure(scene, from(3.0), scaled_standin(runs, 120.0));
  ASSERT_TRUE(r.converged) << r.status;
  EXPECT_DOUBLE_EQ(r.density_scale, 5.0);
  int cached = 0;
  for (const auto& e : r.evaluations) cached += e.cached;
  EXPECT_EQ(static_cast<int>(r.evaluations.size()) - cached, static_cast<int>(runs.dp_and_scale.size()));
  std::set<double> pressures;
  for (const auto& [dp, s] : runs.dp_and_scale) EXPECT_TRUE(pressures.insert(dp).second) << dp << " Pa ran twice";
}

TEST(DensityScaleOfTheBracket, AStoredPointIsAnsweredFromTheStoreScaleByScale) {
  Scene scene;
  scene.fluid.density_scale = 1000;
  CriticalOptions o = from(3.0);
  o.db_path = temp_db("density_scale_bracket.db");
  Runs first, second;
  const CriticalResult a = critical_pressure(scene, o, scaled_standin(first, 120.0));
  const CriticalResult b = critical_pressure(scene, o, scaled_standin(second, 120.0));
  EXPECT_TRUE(second.dp_and_scale.empty()) << second.dp_and_scale.size() << " runs again";
  EXPECT_EQ(a.lo_pa, b.lo_pa);
  EXPECT_EQ(a.hi_pa, b.hi_pa);
  EXPECT_EQ(a.density_scale, b.density_scale);
}

TEST(DensityScaleForReynolds, FallsAsOneOverThePressureBetweenTheScenesScaleAndOne) {
  Scene scene;
  scene.fluid.density_scale = 1e6;
  // Stokes flow: the peak velocity is ∝ ΔP, so the scale at a fixed Re is ∝ 1/ΔP.
  const double s6 = density_scale_for_reynolds(scene, 6.0, 0.1, 2.0);
  EXPECT_NEAR(density_scale_for_reynolds(scene, 12.0, 0.1, 2.0), 0.5 * s6, 1e-12 * s6);
  EXPECT_NEAR(density_scale_for_reynolds(scene, 6.0, 0.05, 2.0), 0.5 * s6, 1e-12 * s6);
  EXPECT_NEAR(density_scale_for_reynolds(scene, 6.0, 0.1, 4.0), 0.5 * s6, 1e-12 * s6);
  scene.fluid.density_scale = 0.5 * s6;
  EXPECT_DOUBLE_EQ(density_scale_for_reynolds(scene, 6.0, 0.1, 2.0), 0.5 * s6);  // at most the scene's
  scene.fluid.density_scale = 1e6;
  EXPECT_DOUBLE_EQ(density_scale_for_reynolds(scene, 6.0 * s6 * 10, 0.1, 2.0), 1.0);  // at least the physical density
}

TEST(ResultStore, AStoreWithoutDensityScalesIsReadAsItIsAndGetsTheColumnsAtItsFirstWrite) {
  const std::string db = temp_db("unscaled_store.db");
  {
    // An evaluations table without the density-scale columns, with one row.
    sqlite3* raw = nullptr;
    ASSERT_EQ(sqlite3_open(db.c_str(), &raw), SQLITE_OK);
    ASSERT_EQ(sqlite3_exec(raw,
                           "CREATE TABLE evaluations (key TEXT NOT NULL, dp_pa REAL NOT NULL, t_max_factor REAL NOT "
                           "NULL, outcome TEXT NOT NULL, t_sim_s REAL, wall_s REAL, warm_start INTEGER, created_utc "
                           "TEXT DEFAULT CURRENT_TIMESTAMP, PRIMARY KEY (key, dp_pa, t_max_factor));"
                           "INSERT INTO evaluations (key, dp_pa, t_max_factor, outcome, t_sim_s, wall_s, warm_start) "
                           "VALUES ('k', 4.0, 1.0, 'blocked', 0.1, 2.0, 0);",
                           nullptr, nullptr, nullptr),
              SQLITE_OK);
    sqlite3_close(raw);
  }
  ResultStore s(db);
  auto back = s.evaluations("k");
  ASSERT_EQ(back.size(), 1u);
  EXPECT_EQ(back[0].outcome, Outcome::Blocked);
  EXPECT_EQ(back[0].density_scale, 0.0);
  Evaluation e;
  e.dp_pa = 5.0;
  e.outcome = Outcome::Passed;
  e.density_scale = 7.5;
  e.reynolds = 0.05;
  e.mach = 0.02;
  s.store_evaluation("k", e);
  back = s.evaluations("k");
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[0].density_scale, 0.0);
  EXPECT_EQ(back[1].density_scale, 7.5);
  EXPECT_EQ(back[1].reynolds, 0.05);
  EXPECT_EQ(back[1].mach, 0.02);
}

}  // namespace
}  // namespace pcrit
