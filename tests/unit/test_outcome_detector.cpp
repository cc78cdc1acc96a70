// Passed / blocked detection on synthetic trajectories.
#include <gtest/gtest.h>

#include <cmath>

#include "solver/run/cell_run.hpp"
#include "solver/run/outcome_detector.hpp"

namespace pcrit {
namespace {

OutcomeCriteria criteria() {
  OutcomeCriteria c;
  c.x_tip_m = 24e-6;
  c.x_taper_start_m = 12e-6;
  c.window_s = 0.01;
  c.stop_displacement_m = 0.04e-6;
  c.earliest_block_s = 0.005;
  return c;
}

TEST(OutcomeDetector, PassesWhenTheRearClearsTheTip) {
  OutcomeDetector d(criteria());
  Outcome o = Outcome::Undecided;
  double t = 0;
  for (; t < 1.0 && o == Outcome::Undecided; t += 1e-4) {
    const double xc = 6e-6 + 1e-4 * t;  // 100 µm/s
    o = d.record(t, xc, xc - 3.9e-6, xc + 3.9e-6);
  }
  EXPECT_EQ(o, Outcome::Passed);
  EXPECT_NEAR(t, (24e-6 + 3.9e-6 - 6e-6) / 1e-4, 2e-4);
}

TEST(OutcomeDetector, BlocksWhenItStopsInTheFunnel) {
  OutcomeDetector d(criteria());
  Outcome o = Outcome::Undecided;
  double t = 0, t_block = -1;
  for (; t < 1.0; t += 1e-4) {
    // Approaches x = 14 µm exponentially (time constant 5 ms): stops in the taper.
    const double xc = 14e-6 - 8e-6 * std::exp(-t / 0.005);
    o = d.record(t, xc, xc - 3.9e-6, xc + 3.9e-6);
    if (o == Outcome::Blocked) {
      t_block = t;
      break;
    }
  }
  ASSERT_EQ(o, Outcome::Blocked);
  // |Δx| over the window 0.01 s < 0.04 µm ⇔ 8 e^{-t/τ}(e^{0.01/τ} − 1) < 0.04 (µm).
  const double expected = 0.005 * std::log(8.0 * (std::exp(2.0) - 1.0) / 0.04);
  EXPECT_NEAR(t_block, expected, 2e-4);
}

TEST(OutcomeDetector, AtRestOutsideTheFunnelIsNotBlocked) {
  OutcomeDetector d(criteria());
  for (double t = 0; t < 0.1; t += 1e-4) EXPECT_EQ(d.record(t, 6e-6, 2.1e-6, 9.9e-6), Outcome::Undecided);
}

TEST(OutcomeDetector, NotBlockedBeforeTheRampEnds) {
  OutcomeCriteria c = criteria();
  c.earliest_block_s = 0.05;
  OutcomeDetector d(c);
  Outcome o = Outcome::Undecided;
  double t = 0;
  for (; t < 0.2 && o == Outcome::Undecided; t += 1e-4) o = d.record(t, 14e-6, 10e-6, 18e-6);
  EXPECT_EQ(o, Outcome::Blocked);
  EXPECT_GE(t, 0.05);
}

TEST(OutcomeDetector, SlowCreepIsNotBlocked) {
  OutcomeDetector d(criteria());
  // 5 µm/s creep: 0.05 µm per window > 0.04 µm threshold.
  for (double t = 0; t < 0.5; t += 1e-4) {
    const double xc = 14e-6 + 5e-6 * t;
    EXPECT_EQ(d.record(t, xc, xc - 3.9e-6, xc + 3.9e-6), Outcome::Undecided);
  }
}

// The blocked window follows the more viscous of the two fluids: a neck creeps at the pace of the
// cytoplasm flowing through it (with a window in μ_out alone, μ_in = 5 μ_out was called blocked while still creeping).
TEST(BlockWindow, FollowsTheMoreViscousFluid) {
  Scene s;
  const RunOptions o;
  const double n = o.block_window_over_tau;
  EXPECT_EQ(n, 100.0);  // 20 τ calls creeping cells blocked (docs/results.md)
  s.fluid.mu_out_pa_s = 1.2e-3;
  const double tau_out = 1.2e-3 * s.membrane.shape.r0_m / s.membrane.gs_n_per_m;
  EXPECT_NEAR(relaxation_time_s(s, 1.2e-3), tau_out, 1e-12 * tau_out);
  s.fluid.mu_in_pa_s = 1.2e-3;
  EXPECT_NEAR(block_window_s(s, o), n * tau_out, 1e-12 * tau_out);
  s.fluid.mu_in_pa_s = 6e-3;  // ratio 5, the scene default
  EXPECT_NEAR(block_window_s(s, o), 5 * n * tau_out, 1e-12 * tau_out);
  s.fluid.mu_in_pa_s = 0.6e-3;  // a thinner cytoplasm does not shorten it below the plasma's
  EXPECT_NEAR(block_window_s(s, o), n * tau_out, 1e-12 * tau_out);
  s.membrane.gs_n_per_m *= 2;  // and it follows the membrane's stiffness
  EXPECT_NEAR(block_window_s(s, o), 0.5 * n * tau_out, 1e-12 * tau_out);
}

// An undecided run says where the cell is and what a verdict still needs: on its way, the time
// to the taper at its last speed; in the funnel, how far it moved over the last window.
TEST(UndecidedReason, SaysHowFarTheCellIsFromAVerdict) {
  RunSummary s;
  s.outcome = Outcome::Undecided;
  s.x_taper_start_m = 12e-6;
  s.block_window_s = 0.47;
  s.stop_displacement_m = 0.039e-6;
  TrajectorySample on_its_way;
  on_its_way.x_max_m = 9e-6;
  on_its_way.velocity_m_per_s = Vec3(1.5e-6, 0, 0);
  s.trajectory.push_back(on_its_way);
  EXPECT_EQ(undecided_reason(s), "the cell's front is 3.00 µm short of the taper, moving at 1.5 µm/s: about 2 s more "
                                 "to reach it");
  TrajectorySample in_funnel;
  in_funnel.x_max_m = 20.5e-6;
  s.trajectory.push_back(in_funnel);
  s.window_displacement_m = 0.31e-6;
  EXPECT_EQ(undecided_reason(s), "the cell's front is 8.50 µm into the funnel; its centre moved 0.31 µm over the last "
                                 "0.47 s window (stopped is at most 0.039 µm)");
  s.outcome = Outcome::Blocked;
  EXPECT_EQ(undecided_reason(s), "");
}

}  // namespace
}  // namespace pcrit
