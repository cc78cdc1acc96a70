// ΔP_c over mesh turns: each replica gets its own turn, and the mean, spread and standard error are
// those of the replicas' thresholds (a stand-in whose ΔP_c is a known function of the turn).
#include <gtest/gtest.h>

#include <cmath>

#include "solver/critical/replicas.hpp"

namespace pcrit {
namespace {

// ΔP_c = 10 Pa + (the scene's cell turn / 90°) · 4 Pa; every turn it is made at is recorded.
EvaluatorFactory turned_standin(std::vector<double>& turns_seen) {
  class Eval : public OutcomeEvaluator {
   public:
    explicit Eval(double c) : c_(c) {}
    Evaluation evaluate(double dp, double) override {
      Evaluation e;
      e.dp_pa = dp;
      e.outcome = dp > c_ ? Outcome::Passed : Outcome::Blocked;
      return e;
    }

   private:
    double c_;
  };
  EvaluatorFactory f;
  f.make = [&turns_seen](const Scene& s) {
    turns_seen.push_back(s.cell_turn_deg);
    return std::make_unique<Eval>(10.0 + s.cell_turn_deg / 90.0 * 4.0);
  };
  f.run_options = {{"model", "standin"}};
  return f;
}

TEST(Replicas, MeanSpreadAndErrorAreThoseOfTheTurnedThresholds) {
  CriticalOptions o;
  o.bisection.rel_tol = 1e-6;
  std::vector<double> turns;
  const ReplicatedCritical r = critical_pressure_replicas(Scene{}, o, turned_standin(turns), 4);
  ASSERT_EQ(turns, (std::vector<double>{0.0, 22.5, 45.0, 67.5}));
  ASSERT_EQ(r.converged, 4);
  const double c[4] = {10.0, 11.0, 12.0, 13.0};
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(r.runs[k].dp_c_pa, c[k], 1e-4);
  EXPECT_NEAR(r.mean_pa, 11.5, 1e-4);
  const double sd = std::sqrt((2.25 + 0.25 + 0.25 + 2.25) / 3.0);
  EXPECT_NEAR(r.sd_pa, sd, 1e-4);
  EXPECT_NEAR(r.error_pa, sd / 2.0, 1e-4);
  const nlohmann::json j = to_json(r);
  EXPECT_NEAR(j.at("dp_c_error_pa").get<double>(), sd / 2.0, 1e-4);
  EXPECT_EQ(j.at("replicas").size(), 4u);
}

TEST(Replicas, OneReplicaHasNoSpread) {
  CriticalOptions o;
  std::vector<double> turns;
  const ReplicatedCritical r = critical_pressure_replicas(Scene{}, o, turned_standin(turns), 1);
  EXPECT_EQ(r.converged, 1);
  EXPECT_NEAR(r.mean_pa, 10.0, 0.02 * 10.0);
  EXPECT_EQ(r.sd_pa, 0.0);
  EXPECT_EQ(r.error_pa, 0.0);
}

}  // namespace
}  // namespace pcrit
