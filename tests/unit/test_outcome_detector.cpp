// Passed / blocked detection on synthetic trajectories.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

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
  s.block_rule = "noise-floor";
  s.drift_m_per_s = 0.42e-6;
  s.drift_floor_m_per_s = 0.012e-6;
  s.centre_jitter_m = 2.5e-9;
  EXPECT_EQ(undecided_reason(s), "the cell's front is 8.50 µm into the funnel; its centre drifts at 0.42 µm/s over the "
                                 "last 0.47 s window (stopped is at most 0.012 µm/s, the noise floor from the centre's "
                                 "measured jitter of 2.5 nm)");
  s.outcome = Outcome::Blocked;
  EXPECT_EQ(undecided_reason(s), "");
}

// The noise-floor rule on synthetic trajectories: x_c(t) plus white jitter of σ = 2 nm, sampled every
// 0.25 ms (0.25 τ at τ ≈ 1 ms), 20 samples a noise block. Over a 20 ms window (81 samples) the slope's
// standard error is σ/√(n W²/12) = 0.038 µm/s, so the floor (3 of them) is 0.115 µm/s.
OutcomeCriteria noise_floor_criteria(double window_s) {
  OutcomeCriteria c = criteria();
  c.window_s = window_s;
  c.rule = BlockRule::NoiseFloor;
  c.noise_z = 3.0;
  c.noise_block_samples = 20;
  return c;
}

constexpr double kSampleS = 2.5e-4;

template <class Path>
std::pair<Outcome, double> first_verdict(OutcomeDetector& d, Path x_of_t, double sigma_m, double t_end = 1.0) {
  std::mt19937 rng(7);
  std::normal_distribution<double> jitter(0.0, 1.0);
  for (double t = 0; t < t_end; t += kSampleS) {
    const double xc = x_of_t(t) + sigma_m * jitter(rng);
    const Outcome o = d.record(t, xc, xc - 3.9e-6, xc + 3.9e-6);
    if (o != Outcome::Undecided) return {o, t};
  }
  return {Outcome::Undecided, t_end};
}

double floor_m_per_s(double window_s, double sigma_m) {
  const double n = std::floor(window_s / kSampleS + 1e-9) + 1;
  return 3.0 * sigma_m / std::sqrt(n * (n * n - 1) / 12.0 * kSampleS * kSampleS);  // Σ(t − t̄)² of n samples
}

TEST(OutcomeDetectorNoiseFloor, MeasuresTheJitterUnderASmoothMotion) {
  OutcomeDetector d(noise_floor_criteria(0.1));
  // Decelerating through the taper at 50 → 8 µm/s: the quadratic blocks take up the motion.
  const auto [o, t] = first_verdict(d, [](double t) { return 13e-6 + 50e-6 * 0.05 * (1 - std::exp(-t / 0.05)); },
                                    2e-9, 0.0999);
  EXPECT_EQ(o, Outcome::Undecided);
  EXPECT_NEAR(d.noise_m(), 2e-9, 0.2e-9);  // median of 19 blocks of 17 degrees of freedom
}

TEST(OutcomeDetectorNoiseFloor, BlocksOnceTheDecayReachesTheFloor) {
  OutcomeDetector d(noise_floor_criteria(0.02));
  // Relaxes to x = 14 µm with τ_r = 30 ms from 1 µm away.
  const double a = 1e-6, tau = 0.03, w = 0.02;
  const auto [o, t] = first_verdict(d, [&](double t) { return 14e-6 - a * std::exp(-t / tau); }, 2e-9);
  ASSERT_EQ(o, Outcome::Blocked);
  // The drift over the window ending at t is a e^{-t/τ}(e^{W/τ} − 1)/W: blocked between the times it
  // falls to 1.7 × and to 0.5 × the floor (the slope's own noise is a third of the floor).
  const auto when = [&](double f) { return tau * std::log(a * (std::exp(w / tau) - 1) / w / (f * floor_m_per_s(w, 2e-9))); };
  EXPECT_GT(t, when(1.7));
  EXPECT_LT(t, when(0.5));
  EXPECT_NEAR(d.drift_floor_m_per_s(), floor_m_per_s(w, d.noise_m()), 1e-12);
}

TEST(OutcomeDetectorNoiseFloor, ACellThatPausesIsNotBlockedWhereTheDisplacementRuleBlocksIt) {
  // A pause at 1 µm/s for 60 ms, then the cell goes on at 100 µm/s: 0.02 µm per 20 ms window, under the
  // displacement rule's 0.04 µm, and 8.7 × the noise floor.
  auto path = [](double t) {
    if (t < 0.1) return 13e-6 + 1e-6 * t;
    if (t < 0.16) return 13.1e-6 + 1e-6 * (t - 0.1);
    return 13.16e-6 + 100e-6 * (t - 0.16);
  };
  OutcomeCriteria displacement = criteria();
  displacement.window_s = 0.02;
  OutcomeDetector by_displacement(displacement);
  EXPECT_EQ(first_verdict(by_displacement, path, 2e-9).first, Outcome::Blocked);
  OutcomeDetector by_noise(noise_floor_criteria(0.02));
  EXPECT_EQ(first_verdict(by_noise, path, 2e-9).first, Outcome::Passed);
}

TEST(OutcomeDetectorNoiseFloor, TheFloorFollowsTheNoise) {
  // The same 0.05 µm/s creep is below the floor at σ = 2 nm (0.115 µm/s) and above it at 0.2 nm (0.0115).
  auto creep = [](double t) { return 14e-6 + 0.05e-6 * t; };
  OutcomeDetector noisy(noise_floor_criteria(0.02));
  EXPECT_EQ(first_verdict(noisy, creep, 2e-9).first, Outcome::Blocked);
  OutcomeDetector quiet(noise_floor_criteria(0.02));
  EXPECT_EQ(first_verdict(quiet, creep, 0.2e-9, 0.3).first, Outcome::Undecided);
  EXPECT_NEAR(quiet.drift_m_per_s(), 0.05e-6, 0.01e-6);
}

TEST(OutcomeDetectorNoiseFloor, ANoiselessCellAtRestIsBlocked) {
  OutcomeDetector d(noise_floor_criteria(0.02));
  const auto [o, t] = first_verdict(d, [](double) { return 14e-6; }, 0.0);
  EXPECT_EQ(o, Outcome::Blocked);
  EXPECT_NEAR(t, 0.02, 1e-3);  // the first sample a window after the start
  EXPECT_EQ(d.noise_m(), 0.0);
}

// The observation rule: blocked when not through one window after the front entered the taper, whatever
// the cell does meanwhile.
OutcomeCriteria observation_criteria(double window_s) {
  OutcomeCriteria c = criteria();
  c.window_s = window_s;
  c.rule = BlockRule::Observation;
  return c;
}

TEST(OutcomeDetectorObservation, ACellAtRestIsBlockedOneWindowAfterItsFrontEnteredTheTaper) {
  // Approaches x = 14 µm as in BlocksWhenItStopsInTheFunnel; its front (x_c + 3.9 µm) passes the taper's
  // start, 12 µm, when 8 e^{−t/5 ms} = 5.9 µm.
  auto path = [](double t) { return 14e-6 - 8e-6 * std::exp(-t / 0.005); };
  const double t_entry = 0.005 * std::log(8.0 / 5.9);
  OutcomeDetector d(observation_criteria(0.1));
  const auto [o, t] = first_verdict(d, path, 0.0);
  ASSERT_EQ(o, Outcome::Blocked);
  EXPECT_NEAR(d.funnel_entry_t_s(), t_entry, kSampleS);
  EXPECT_NEAR(t, t_entry + 0.1, 2 * kSampleS);
  // The displacement rule over the same window had stopped it earlier: a rest test, not a clock.
  OutcomeCriteria at_rest = criteria();
  at_rest.window_s = 0.02;
  OutcomeDetector by_displacement(at_rest);
  EXPECT_LT(first_verdict(by_displacement, path, 0.0).second, t_entry + 0.1);
}

TEST(OutcomeDetectorObservation, ACreepPassesUnderALongObservationAndIsBlockedUnderAShortOne) {
  // In the taper at 14 µm and creeping at 20 µm/s: the rear (x_c − 3.9 µm) clears the tip, 24 µm, at 0.695 s.
  auto creep = [](double t) { return 14e-6 + 20e-6 * t; };
  OutcomeDetector long_watch(observation_criteria(1.0));
  const auto [o_long, t_long] = first_verdict(long_watch, creep, 2e-9);
  EXPECT_EQ(o_long, Outcome::Passed);
  EXPECT_NEAR(t_long, 0.695, 2 * kSampleS);
  OutcomeDetector short_watch(observation_criteria(0.5));
  const auto [o_short, t_short] = first_verdict(short_watch, creep, 2e-9);
  EXPECT_EQ(o_short, Outcome::Blocked);
  EXPECT_NEAR(t_short, 0.5, 2 * kSampleS);  // in the funnel from the first sample
}

TEST(OutcomeDetectorObservation, ACellThatNeverReachesTheTaperIsNotBlocked) {
  OutcomeDetector d(observation_criteria(0.01));
  for (double t = 0; t < 0.1; t += 1e-4) EXPECT_EQ(d.record(t, 6e-6, 2.1e-6, 9.9e-6), Outcome::Undecided);
  EXPECT_LT(d.funnel_entry_t_s(), 0.0);
}

TEST(UndecidedReason, UnderTheObservationRuleSaysWhenTheWatchEnds) {
  RunSummary s;
  s.outcome = Outcome::Undecided;
  s.x_taper_start_m = 12e-6;
  s.block_window_s = 0.3;
  s.block_rule = "observation";
  s.funnel_entry_t_s = 0.125;
  TrajectorySample in_funnel;
  in_funnel.x_max_m = 20.5e-6;
  s.trajectory.push_back(in_funnel);
  EXPECT_EQ(undecided_reason(s), "the cell's front is 8.50 µm into the funnel; it entered the taper at t = 0.125 s "
                                 "and is watched for 0.3 s from then, to t = 0.425 s");
}

}  // namespace
}  // namespace pcrit
