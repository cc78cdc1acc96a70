// The ΔP_c bisection against stand-in outcome functions with a known threshold.
#include <gtest/gtest.h>

#include <cmath>

#include "solver/critical/bisection.hpp"

namespace pcrit {
namespace {

// Passes above `threshold`; within `band` of it the outcome needs t_max_factor ≥ `needs_factor`.
class Threshold : public OutcomeEvaluator {
 public:
  Threshold(double threshold, double band = 0.0, double needs_factor = 1.0)
      : c_(threshold), band_(band), needs_(needs_factor) {}
  Evaluation evaluate(double dp, double factor) override {
    ++calls;
    Evaluation e;
    e.dp_pa = dp;
    if (std::abs(dp - c_) < band_ && factor < needs_)
      e.outcome = Outcome::Undecided;
    else
      e.outcome = dp > c_ ? Outcome::Passed : Outcome::Blocked;
    return e;
  }
  int calls = 0;

 private:
  double c_, band_, needs_;
};

class BisectionThreshold : public ::testing::TestWithParam<std::tuple<double, double, double>> {};

TEST_P(BisectionThreshold, BracketsAndConvergesToTheThreshold) {
  const auto [threshold, initial, tol] = GetParam();
  Threshold t(threshold);
  BisectionOptions o;
  o.initial_dp_pa = initial;
  o.rel_tol = tol;
  const CriticalResult r = bisect_critical_pressure(t, o);
  ASSERT_TRUE(r.converged) << r.status;
  EXPECT_LE(r.lo_pa, threshold);
  EXPECT_GT(r.hi_pa, threshold);
  EXPECT_LE(r.hi_pa - r.lo_pa, tol * 0.5 * (r.hi_pa + r.lo_pa));
  EXPECT_NEAR(r.dp_c_pa, threshold, tol * threshold);
  EXPECT_EQ(static_cast<int>(r.evaluations.size()), t.calls);
  // No pressure is evaluated twice.
  for (std::size_t i = 0; i < r.evaluations.size(); ++i)
    for (std::size_t j = i + 1; j < r.evaluations.size(); ++j)
      EXPECT_NE(r.evaluations[i].dp_pa, r.evaluations[j].dp_pa);
}

INSTANTIATE_TEST_SUITE_P(Cases, BisectionThreshold,
                         ::testing::Values(std::make_tuple(4.56, 5.0, 0.02),    // guess just above
                                           std::make_tuple(4.56, 1.0, 0.02),    // expand upwards
                                           std::make_tuple(0.37, 20.0, 0.02),   // expand downwards
                                           std::make_tuple(123.0, 5.0, 0.01),   // far above
                                           std::make_tuple(4.56, 4.0, 0.001))); // tight tolerance

TEST(Bisection, ExpansionUsesTheFactor) {
  Threshold t(30.0);
  BisectionOptions o;
  o.initial_dp_pa = 1.0;
  const CriticalResult r = bisect_critical_pressure(t, o);
  ASSERT_GE(r.evaluations.size(), 6u);
  for (int i = 0; i < 6; ++i) EXPECT_DOUBLE_EQ(r.evaluations[i].dp_pa, std::pow(2.0, i));
}

TEST(Bisection, BlocksAtMaxIsReportedNotConverged) {
  Threshold t(1e9);  // rigid cell: blocks at any pressure in range
  BisectionOptions o;
  o.max_dp_pa = 100.0;
  const CriticalResult r = bisect_critical_pressure(t, o);
  EXPECT_FALSE(r.converged);
  EXPECT_EQ(r.status, "blocks_at_max");
  EXPECT_DOUBLE_EQ(r.lo_pa, 100.0);
  EXPECT_EQ(r.hi_pa, 0.0);
}

TEST(Bisection, PassesAtMinIsReportedNotConverged) {
  Threshold t(1e-6);
  BisectionOptions o;
  o.min_dp_pa = 0.1;
  const CriticalResult r = bisect_critical_pressure(t, o);
  EXPECT_EQ(r.status, "passes_at_min");
  EXPECT_FALSE(r.converged);
}

// One pressure at a time, and two at once (each retried in its own child process).
TEST(Bisection, UndecidedIsRetriedWithLongerTmax) {
  for (int at_once : {1, 2}) {
    Threshold t(4.56, 0.3, 2.0);  // within 0.3 Pa of ΔP_c a run needs twice the t_max
    BisectionOptions o;
    o.initial_dp_pa = 4.5;
    o.points_at_once = at_once;
    const CriticalResult r = bisect_critical_pressure(t, o);
    ASSERT_TRUE(r.converged) << r.status;
    EXPECT_NEAR(r.dp_c_pa, 4.56, 0.02 * 4.56);
    bool retried = false;
    for (std::size_t i = 0; i + 1 < r.evaluations.size(); ++i)
      if (r.evaluations[i].outcome == Outcome::Undecided) {
        retried = true;
        EXPECT_DOUBLE_EQ(r.evaluations[i + 1].dp_pa, r.evaluations[i].dp_pa);
        EXPECT_DOUBLE_EQ(r.evaluations[i + 1].t_max_factor, 2.0 * r.evaluations[i].t_max_factor);
      }
    EXPECT_TRUE(retried) << at_once;
  }
}

TEST(Bisection, StillUndecidedStopsWithAValidBracket) {
  Threshold t(4.56, 0.3, 1e9);  // never decides near the threshold
  BisectionOptions o;
  o.initial_dp_pa = 1.0;
  const CriticalResult r = bisect_critical_pressure(t, o);
  EXPECT_EQ(r.status, "undecided");
  EXPECT_FALSE(r.converged);
  EXPECT_LE(r.lo_pa, 4.56);
  EXPECT_GT(r.hi_pa, 4.56);
  EXPECT_EQ(r.evaluations.back().outcome, Outcome::Undecided);
  // The undecided pressure was never counted as passed or blocked.
  EXPECT_GT(std::abs(r.lo_pa - r.evaluations.back().dp_pa), 0.0);
  EXPECT_GT(std::abs(r.hi_pa - r.evaluations.back().dp_pa), 0.0);
}

TEST(Bisection, BadToleranceIsInputError) {
  Threshold t(1.0);
  BisectionOptions o;
  o.rel_tol = 0.0;
  EXPECT_THROW(bisect_critical_pressure(t, o), std::runtime_error);
}

}  // namespace
}  // namespace pcrit
