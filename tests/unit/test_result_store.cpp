// The SQLite evaluation cache: hit, miss, and key sensitivity.
#include <gtest/gtest.h>

#include <cstdio>

#include "solver/critical/critical_pressure.hpp"
#include "solver/critical/result_store.hpp"
#include "tests/support/temp_db.hpp"
#include "solver/scene/scene_fields.hpp"
#include "solver/scene/scene_json.hpp"

namespace pcrit {
namespace {

class Counting : public OutcomeEvaluator {
 public:
  Evaluation evaluate(double dp, double) override {
    ++runs;
    Evaluation e;
    e.outcome = dp > 4.56 ? Outcome::Passed : Outcome::Blocked;
    e.t_sim_s = 0.1;
    e.wall_s = 1.0;
    return e;
  }
  int runs = 0;
};

TEST(ResultStore, EvaluationsComeBackExactlyAcrossReopenUnderTheirKey) {
  const std::string db = temp_db("cache_hit.db");
  Evaluation a;
  a.dp_pa = 0.1 + 0.2;
  a.t_max_factor = 2.0;
  a.outcome = Outcome::Passed;
  a.t_sim_s = 0.1;
  a.wall_s = 1.0;
  a.warm_start = true;
  {
    ResultStore store(db);
    store.store_evaluation("k1", a);
    Evaluation b = a;
    b.dp_pa = 4.0;
    b.outcome = Outcome::Blocked;
    store.store_evaluation("k1", b);
    store.store_evaluation("k2", b);
  }
  ResultStore store(db);
  const auto k1 = store.evaluations("k1");
  ASSERT_EQ(k1.size(), 2u);
  EXPECT_EQ(k1[0].dp_pa, 0.1 + 0.2);  // bit for bit: a bisection asks for exactly this pressure again
  EXPECT_EQ(k1[0].t_max_factor, 2.0);
  EXPECT_EQ(k1[0].outcome, Outcome::Passed);
  EXPECT_DOUBLE_EQ(k1[0].t_sim_s, 0.1);
  EXPECT_TRUE(k1[0].warm_start);
  EXPECT_TRUE(k1[0].cached);
  EXPECT_EQ(k1[1].outcome, Outcome::Blocked);
  EXPECT_EQ(store.evaluations("k2").size(), 1u);
  EXPECT_TRUE(store.evaluations("k3").empty());
  EXPECT_EQ(store.count_evaluations("k1"), 2);
}

TEST(ResultStore, BisectionTwiceRunsNothingTheSecondTime) {
  const std::string db = temp_db("cache_bisect.db");
  Counting inner;
  EvaluatorFactory f;
  f.make = [&inner](const Scene&) {
    struct Forward : OutcomeEvaluator {
      explicit Forward(Counting& c) : c_(c) {}
      Evaluation evaluate(double dp, double t) override { return c_.evaluate(dp, t); }
      Counting& c_;
    };
    return std::make_unique<Forward>(inner);
  };
  f.run_options = {{"model", "counting"}};
  CriticalOptions o;
  o.db_path = db;
  const CriticalResult r1 = critical_pressure(Scene{}, o, f);
  const int runs = inner.runs;
  ASSERT_GT(runs, 3);
  const CriticalResult r2 = critical_pressure(Scene{}, o, f);
  EXPECT_EQ(inner.runs, runs);
  for (const auto& e : r2.evaluations) EXPECT_TRUE(e.cached);
  EXPECT_EQ(r1.dp_c_pa, r2.dp_c_pa);
}

TEST(ResultStore, CriticalRoundTrip) {
  ResultStore store(temp_db("critical.db"));
  CriticalResult r;
  r.dp_c_pa = 4.5;
  r.lo_pa = 4.4;
  r.hi_pa = 4.6;
  r.converged = true;
  r.status = "converged";
  r.evaluations.resize(7);
  store.store_critical("k", "{}", r, 12.5);
  const auto s = store.find_critical("k");
  ASSERT_TRUE(s);
  EXPECT_DOUBLE_EQ(s->dp_c_pa, 4.5);
  EXPECT_EQ(s->evaluations, 7);
  EXPECT_FALSE(store.find_critical("other"));
}

TEST(ResultStore, UnwritablePathIsInputError) {
  EXPECT_THROW(ResultStore("/nonexistent-dir/x.db"), std::runtime_error);
}

TEST(SceneKey, ChangesWhenAnyKeyChanges) {
  const std::string base = scene_to_json(Scene{}).dump();
  for (const auto& f : numeric_fields()) {
    Scene s;
    double& v = f.ref(s);
    v = v != 0 ? v * 1.001 : 1e-3 * f.to_si;
    EXPECT_NE(fnv1a_hex(scene_to_json(s).dump()), fnv1a_hex(base)) << f.key;
  }
  Scene s;
  s.membrane.bending_reference = BendingReference::Initial;
  EXPECT_NE(fnv1a_hex(scene_to_json(s).dump()), fnv1a_hex(base));
  EXPECT_EQ(fnv1a_hex(scene_to_json(Scene{}).dump()), fnv1a_hex(base));
}

TEST(ResultStore, CriticalRowsComeOldestFirstWithTheirKeysInputs) {
  const std::string db = temp_db("critical_rows.db");
  ResultStore store(db);
  store.describe_key("e1", R"({"scene":{"t-um":3}})");
  CriticalResult failed;
  failed.status = "numerical_failure (guard 'mach')";
  store.store_critical("c1", R"({"evaluation_key":"e1","initial_dp_pa":3})", failed, 10.0);
  CriticalResult ok;
  ok.converged = true;
  ok.dp_c_pa = 2.5;
  ok.status = "converged";
  store.store_critical("c2", R"({"evaluation_key":"e1","initial_dp_pa":2})", ok, 20.0);
  store.store_critical("c3", R"({"evaluation_key":"never-described"})", ok, 5.0);
  const auto rows = store.critical_rows();
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_FALSE(rows[0].result.converged);
  EXPECT_EQ(rows[0].evaluation_json, R"({"scene":{"t-um":3}})");
  EXPECT_TRUE(rows[1].result.converged);
  EXPECT_DOUBLE_EQ(rows[1].result.dp_c_pa, 2.5);
  EXPECT_DOUBLE_EQ(rows[1].result.wall_s, 20.0);
  EXPECT_EQ(rows[1].evaluation_json, rows[0].evaluation_json);
  EXPECT_TRUE(rows[2].evaluation_json.empty());
}

}  // namespace
}  // namespace pcrit
