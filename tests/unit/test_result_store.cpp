// The SQLite evaluation cache: hit, miss, and key sensitivity.
#include <gtest/gtest.h>

#include <cstdio>

#include "solver/critical/result_store.hpp"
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

std::string temp_db(const std::string& name) {
  const std::string p = ::testing::TempDir() + name;
  std::remove(p.c_str());
  std::remove((p + "-wal").c_str());
  std::remove((p + "-shm").c_str());
  return p;
}

TEST(ResultStore, MissThenHitAcrossReopen) {
  const std::string db = temp_db("cache_hit.db");
  Counting inner;
  {
    ResultStore store(db);
    CachedEvaluator c(inner, store, "k1");
    const Evaluation a = c.evaluate(5.0, 1.0);
    EXPECT_FALSE(a.cached);
    EXPECT_EQ(a.outcome, Outcome::Passed);
    EXPECT_EQ(c.misses(), 1);
  }
  ResultStore store(db);
  CachedEvaluator c(inner, store, "k1");
  const Evaluation b = c.evaluate(5.0, 1.0);
  EXPECT_TRUE(b.cached);
  EXPECT_EQ(b.outcome, Outcome::Passed);
  EXPECT_DOUBLE_EQ(b.t_sim_s, 0.1);
  EXPECT_EQ(inner.runs, 1);
  // A different pressure, t_max or key is a miss.
  c.evaluate(4.0, 1.0);
  c.evaluate(5.0, 2.0);
  CachedEvaluator other(inner, store, "k2");
  other.evaluate(5.0, 1.0);
  EXPECT_EQ(inner.runs, 4);
  EXPECT_EQ(store.count_evaluations("k1"), 3);
}

TEST(ResultStore, BisectionTwiceRunsNothingTheSecondTime) {
  const std::string db = temp_db("cache_bisect.db");
  ResultStore store(db);
  Counting inner;
  BisectionOptions o;
  CachedEvaluator first(inner, store, "scene");
  const CriticalResult r1 = bisect_critical_pressure(first, o);
  const int runs = inner.runs;
  CachedEvaluator second(inner, store, "scene");
  const CriticalResult r2 = bisect_critical_pressure(second, o);
  EXPECT_EQ(inner.runs, runs);
  EXPECT_EQ(second.hits(), static_cast<int>(r2.evaluations.size()));
  EXPECT_DOUBLE_EQ(r1.dp_c_pa, r2.dp_c_pa);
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
