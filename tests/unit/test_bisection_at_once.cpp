// The bisection with two pressures at once (BisectionOptions::points_at_once = 2), each decided in a
// forked child (forked_evaluations.hpp), against stand-in outcome functions with a known threshold.
#include <gtest/gtest.h>

#include <cmath>

#include "solver/common/errors.hpp"
#include "solver/critical/bisection.hpp"

namespace pcrit {
namespace {

// Passes above `threshold`, except in [band_lo, band_hi], where it blocks; above `fails_above` it
// throws the guard "mach". (Undecided runs at once: test_bisection.cpp.)
class StandIn : public OutcomeEvaluator {
 public:
  double threshold = 4.56, band_lo = 0, band_hi = 0, fails_above = 1e9;
  int calls = 0;
  Evaluation evaluate(double dp, double) override {
    ++calls;
    if (dp > fails_above) throw NumericalError("mach", 42, "a particle at 0.6 c");
    Evaluation e;
    e.dp_pa = dp;
    e.wall_s = 1.0;
    e.outcome = dp > threshold && !(dp >= band_lo && dp <= band_hi) ? Outcome::Passed : Outcome::Blocked;
    return e;
  }
};

// Evaluations until the bracket first stands (the expansion, the same in both bisections).
std::size_t expansion_length(const CriticalResult& r) {
  bool blocked = false, passed = false;
  for (std::size_t i = 0; i < r.evaluations.size(); ++i) {
    blocked = blocked || r.evaluations[i].outcome == Outcome::Blocked;
    passed = passed || r.evaluations[i].outcome == Outcome::Passed;
    if (blocked && passed) return i + 1;
  }
  return r.evaluations.size();
}

class AtOnceThreshold : public ::testing::TestWithParam<std::tuple<double, double, double>> {};

TEST_P(AtOnceThreshold, BracketsTheThresholdInFewerRoundsThanHalving) {
  const auto [threshold, initial, tol] = GetParam();
  StandIn serial_model, model;
  serial_model.threshold = model.threshold = threshold;
  BisectionOptions o;
  o.initial_dp_pa = initial;
  o.rel_tol = tol;
  const CriticalResult serial = bisect_critical_pressure(serial_model, o);
  o.points_at_once = 2;
  const CriticalResult r = bisect_critical_pressure(model, o);
  ASSERT_TRUE(r.converged) << r.status;
  EXPECT_LE(r.lo_pa, threshold);
  EXPECT_GT(r.hi_pa, threshold);
  EXPECT_LE(r.hi_pa - r.lo_pa, tol * 0.5 * (r.hi_pa + r.lo_pa));
  EXPECT_EQ(model.calls, 0);  // every run was a child's, on its own copy
  // A round cuts the bracket to a third, a halving step to a half: log 2 / log 3 of the steps, rounded up.
  const std::size_t n = expansion_length(serial);
  ASSERT_EQ(n, expansion_length(r));
  const std::size_t halvings = serial.evaluations.size() - n, rounds = (r.evaluations.size() - n) / 2;
  EXPECT_EQ((r.evaluations.size() - n) % 2, 0u);
  EXPECT_LE(rounds, static_cast<std::size_t>(std::ceil(halvings * std::log(2.0) / std::log(3.0))));
  if (halvings >= 3) {
    EXPECT_LT(rounds, halvings);
  }
}

INSTANTIATE_TEST_SUITE_P(Cases, AtOnceThreshold,
                         ::testing::Values(std::make_tuple(4.56, 5.0, 0.02), std::make_tuple(0.37, 20.0, 0.02),
                                           std::make_tuple(123.0, 5.0, 0.01), std::make_tuple(4.56, 4.0, 0.001)));

// 3 blocks, 6 passes; of the thirds, 4 passes and 5 blocks (the band): a pass at 4 ends the bracket
// there, as it would have one run after the other, and the block above it is recorded, not used.
TEST(BisectionAtOnce, ABlockAboveAPassDoesNotMoveTheBracket) {
  StandIn model;
  model.threshold = 3.5;
  model.band_lo = 4.9;
  model.band_hi = 5.1;
  BisectionOptions o;
  o.initial_dp_pa = 3.0;
  o.points_at_once = 2;
  const CriticalResult r = bisect_critical_pressure(model, o);
  ASSERT_TRUE(r.converged) << r.status;
  EXPECT_LE(r.lo_pa, 3.5);
  EXPECT_GT(r.hi_pa, 3.5);
  ASSERT_GE(r.evaluations.size(), 4u);
  EXPECT_DOUBLE_EQ(r.evaluations[3].dp_pa, 5.0);
  EXPECT_EQ(r.evaluations[3].outcome, Outcome::Blocked);
}

TEST(BisectionAtOnce, AChildsNumericalFailureIsTheParents) {
  StandIn model;
  model.threshold = 20.0;
  model.fails_above = 9.0;
  BisectionOptions o;
  o.initial_dp_pa = 5.0;
  o.points_at_once = 2;
  try {
    bisect_critical_pressure(model, o);
    FAIL() << "no error";
  } catch (const NumericalError& e) {
    EXPECT_EQ(e.guard(), "mach");
    EXPECT_EQ(e.step(), 42);
    EXPECT_NE(std::string(e.what()).find("a particle at 0.6 c"), std::string::npos) << e.what();
  }
}

TEST(BisectionAtOnce, MoreThanTwoAtOnceIsInputError) {
  StandIn model;
  BisectionOptions o;
  o.points_at_once = 3;
  EXPECT_THROW(bisect_critical_pressure(model, o), InputError);
}

}  // namespace
}  // namespace pcrit
