// The coupled run at the coarse resolution the suite can afford (d = 0.3 R0).
//  - Stokes linearity: in the chamber the cell moves with the flow, so its speed is
//    proportional to ΔP (Re ≪ 1), whatever the density scale (the two runs use different
//    ones); area, volume and the membrane's seal hold on the way.
//  - Rigid limit: a cell 100 × stiffer than a healthy one stops at the taper at a pressure
//    ten times the healthy ΔP_c, and the run stops as soon as that is known; moved sideways by the
//    rest-state probe, it comes back to rest.
//  - Passing: at three times the membrane-only ΔP_c of this resolution (≈ 13 Pa,
//    docs/results.md) the healthy cell goes through the paper's 2.4 µm × 3 µm tip, with
//    area, volume and the seal holding.
//  - Scaling law ΔP_c = (G_s/R0) F(T/R0, w/R0, κ̂): doubling G_s, κ and ΔP together (density halved, so Re and Ma
//    stay) gives the same run in units of τ = μ R0/G_s — same outcome, same blocked position —
//    so ΔP_c doubles; doubling ΔP alone does not (the control shows the test can fail).
// (Blocking of the healthy cell takes 10⁵ steps or more at d = 0.15 R0: docs/results.md.)
#include <gtest/gtest.h>

#include <cmath>

#include "solver/run/cell_run.hpp"

namespace pcrit {
namespace {

// Density scale for Re ≤ 0.1 at the peak particle velocity: Re = 0.34 was measured at
// 6 Pa with a scale of 60, and Re ∝ ρ ΔP in the Stokes regime.
Scene coarse_scene(double dp_pa) {
  Scene s;
  s.d_over_r0 = 0.3;
  s.dp_pa = dp_pa;
  s.fluid.density_scale = 15.0 * 6.0 / dp_pa;
  return s;
}

// The suite's runs take the sound speed at Morris et al.'s pressure criterion Ma_p = 0.1, not the
// default 0.05: half the steps where that criterion sets c, for tests of linearity, blocking,
// passage and scaling at a coarse d. At 0.05 the 92-vertex cell of AHighPressurePassesThePaperPore
// tears at the tip (an edge at 3.0 × its rest length, guard membrane_stretch): at d = 0.3 R0 the
// sound speed moves a coarse passage (docs/results.md, "Sound speed of the coupled run").
RunOptions coarse_options() {
  RunOptions o;
  o.coupling.pressure_mach = 0.1;
  return o;
}

// The stiff cell's tests start it 2.5 µm down the chamber, near the last x the clearance allows at w 1.8 µm
// (8.81 µm): its run to a stop takes 0.0078 s of simulated time instead of 0.0142 s from the chamber's centre.
RunOptions taper_options() {
  RunOptions o = coarse_options();
  o.coupling.cell_start_x_m = 8.5e-6;
  return o;
}

// Mean centre velocity over [t0, t1] from the trajectory.
double mean_speed(const RunSummary& r, double t0, double t1) {
  const TrajectorySample* a = nullptr;
  const TrajectorySample* b = nullptr;
  for (const auto& s : r.trajectory) {
    if (!a && s.t_s >= t0) a = &s;
    if (s.t_s <= t1) b = &s;
  }
  return (b->centre_m.x() - a->centre_m.x()) / (b->t_s - a->t_s);
}

TEST(CoarseCellRun, ChamberSpeedIsProportionalToPressure) {
  RunOptions o = coarse_options();
  o.t_max_s = 0.03;
  double speed[2];
  for (int k = 0; k < 2; ++k) {
    CellRun run(coarse_scene(k == 0 ? 3.0 : 6.0), o);
    const RunSummary r = run.run();
    EXPECT_EQ(r.outcome, Outcome::Undecided);  // still on its way after 0.03 s
    EXPECT_LT(r.max_area_error, 0.01);
    EXPECT_LT(r.max_volume_error, 0.01);
    EXPECT_EQ(r.fluid_crossings, 0u);  // at every step
    EXPECT_EQ(r.crossing_check_mismatches, 0);
    EXPECT_LE(r.reynolds, 0.1);
    EXPECT_LE(r.mach, 0.1);
    speed[k] = mean_speed(r, 0.01, 0.03);
  }
  EXPECT_GT(speed[0], 0.0);
  EXPECT_NEAR(speed[1] / speed[0], 2.0, 0.2);
}

TEST(CoarseCellRun, RigidCellBlocksAtTheTaper) {
  Scene s = coarse_scene(50.0);
  s.geometry.w_m = 1.8e-6;  // narrower than the minimum cylindrical diameter 3.02 µm
  s.membrane.gs_n_per_m *= 100;
  s.membrane.kappa_j *= 100;
  s.fluid.mu_in_pa_s = s.fluid.mu_out_pa_s;
  s.fluid.density_scale = 2.4;  // Re ≤ 0.1 at 50 Pa (0.1002 measured at 2.5, 0.115 at 3.0)
  RunOptions o = taper_options();
  o.t_max_s = 0.03;
  // 20 τ, not the 100 τ default: under 100 τ the blocked cell sits at 50 Pa
  // five times longer, and the peak-particle Re of that dwell reached 0.31 (density scale 2.5); the
  // Re bound below is for the approach and the stop, which this window covers.
  o.block_window_over_tau = 20.0;
  CellRun run(s, o);
  const RunSummary r = run.run();
  EXPECT_EQ(r.outcome, Outcome::Blocked) << "t_sim " << r.t_sim_s << " s";
  EXPECT_LT(r.t_sim_s, o.t_max_s);
  ASSERT_FALSE(r.trajectory.empty());
  EXPECT_LT(r.trajectory.back().x_max_m, 24e-6);  // its front never reached the tip
  EXPECT_LT(r.max_area_error, 0.02);
  EXPECT_LT(r.max_volume_error, 0.02);
  EXPECT_LE(r.reynolds, 0.1);
}

TEST(CoarseCellRun, AHighPressurePassesThePaperPore) {
  Scene s = coarse_scene(40.0);  // density scale 2.25
  s.fluid.mu_in_pa_s = s.fluid.mu_out_pa_s;  // the 5 × viscous step limit would cost 5 × the steps
  // From the chamber's centre: started at 9 µm this coarse passage let 2 fluid particles through the membrane.
  RunOptions o = coarse_options();
  o.t_max_s = 0.06;  // passes at 0.031 s
  CellRun run(s, o);
  const RunSummary r = run.run();
  EXPECT_EQ(r.outcome, Outcome::Passed) << "t_sim " << r.t_sim_s << " s";
  ASSERT_FALSE(r.trajectory.empty());
  EXPECT_GT(r.trajectory.back().x_min_m, 24e-6);  // all of it downstream of the tip
  // The 92-vertex cell folds at the tip: 3.6 % measured (2.4 % with the background pressure in the
  // membrane's pairs, which held it to the walls; docs/model.md, §6).
  EXPECT_LT(r.max_area_error, 0.045);
  EXPECT_LT(r.max_volume_error, 0.02);
  EXPECT_EQ(r.fluid_crossings, 0u);  // at every step
  // The per-step count agreed with the winding number of every particle at every sample.
  EXPECT_GT(r.crossing_checks, 50);
  EXPECT_EQ(r.crossing_check_mismatches, 0);
  // Peak-particle values during the passage (bulk Re is lower): 0.20 and 0.027 measured.
  EXPECT_LE(r.reynolds, 0.3);
  EXPECT_LE(r.mach, 0.1);
}

// A stiff cell that stops in the taper at a coarse resolution (as RigidCellBlocksAtTheTaper),
// its moduli × `stiff`, at ΔP = dp_pa, with the density for Re ≤ 0.1 at (× 50, 25 Pa).
Scene stiff_scene(double stiff, double dp_pa, double density_scale) {
  Scene s = coarse_scene(dp_pa);
  s.geometry.w_m = 1.8e-6;
  s.membrane.gs_n_per_m *= stiff;
  s.membrane.kappa_j *= stiff;
  s.fluid.mu_in_pa_s = s.fluid.mu_out_pa_s;
  s.fluid.density_scale = density_scale;
  return s;
}

double tau_s(const Scene& s) { return relaxation_time_s(s, s.fluid.mu_out_pa_s); }

RunSummary run_for_taus(const Scene& s, double taus) {
  RunOptions o = taper_options();
  o.t_max_s = taus * tau_s(s);
  CellRun run(s, o);
  return run.run();
}

TEST(CoarseCellRun, RigidCellStaysBlockedAfterTheRestStateProbe) {
  // The probe (RunOptions::block_probe_m): the stopped cell is moved 0.05 µm sideways, half the
  // membrane–wall repulsion range, and judged again over a new window. The rigid cell comes back to
  // rest in the taper, so the verdict stands, one window or more after the probe.
  const Scene s = stiff_scene(100.0, 50.0, 2.5);  // RigidCellBlocksAtTheTaper's scene
  RunOptions o = taper_options();
  o.t_max_s = 0.03;
  o.block_window_over_tau = 20.0;  // as RigidCellBlocksAtTheTaper
  o.block_probe_m = 0.05e-6;
  CellRun run(s, o);
  const RunSummary r = run.run();
  EXPECT_EQ(r.outcome, Outcome::Blocked) << "t_sim " << r.t_sim_s << " s";
  ASSERT_GE(r.probe_t_s, o.ramp_over_tau * r.tau_s + r.block_window_s);  // after a first quiet window
  EXPECT_EQ(std::abs(r.probe_dy_m), o.block_probe_m);
  EXPECT_GE(r.t_sim_s, r.probe_t_s + r.block_window_s);
  EXPECT_LT(r.t_sim_s, o.t_max_s);
  ASSERT_FALSE(r.trajectory.empty());
  EXPECT_LT(r.trajectory.back().x_max_m, 24e-6);
  EXPECT_LT(r.max_area_error, 0.02);
  EXPECT_LT(r.max_volume_error, 0.02);
}

// A run that ended undecided and is asked for twice its t_max goes on from where it stopped
// (the bisection's undecided retry): the same steps, bit for bit, as one run to that time.
TEST(CoarseCellRun, AnUndecidedRunGoesOnExactlyAsOneLongerRun) {
  const Scene s = coarse_scene(6.0);
  RunOptions o = coarse_options();
  o.t_max_s = 0.002;  // the cell is still in the chamber: undecided
  CellRun fresh(s, o);
  const RunSummary a = fresh.run(2.0);
  CellRun resumed(s, o);
  const RunSummary first = resumed.run(1.0);
  ASSERT_EQ(first.outcome, Outcome::Undecided);
  const RunSummary b = resumed.run(2.0);
  ASSERT_EQ(a.outcome, Outcome::Undecided);
  EXPECT_GT(b.steps, first.steps);
  EXPECT_EQ(b.steps, a.steps);
  EXPECT_EQ(b.t_sim_s, a.t_sim_s);
  ASSERT_EQ(b.trajectory.size(), a.trajectory.size());
  for (std::size_t k = 0; k < a.trajectory.size(); ++k) {
    EXPECT_EQ(b.trajectory[k].t_s, a.trajectory[k].t_s) << k;
    EXPECT_EQ(b.trajectory[k].centre_m, a.trajectory[k].centre_m) << k;
    EXPECT_EQ(b.trajectory[k].x_max_m, a.trajectory[k].x_max_m) << k;
  }
  EXPECT_EQ(b.max_velocity_m_per_s, a.max_velocity_m_per_s);
  EXPECT_EQ(b.max_area_error, a.max_area_error);
  EXPECT_EQ(b.fluid_crossings, a.fluid_crossings);
  for (std::size_t v = 0; v < fresh.system().x_m.size(); ++v) EXPECT_EQ(resumed.system().x_m[v], fresh.system().x_m[v]) << v;
}

TEST(CoarseCellRun, DoublingModuliAndPressureTogetherGivesTheSameRun) {
  const double taus = 3200;  // 0.06 s at × 50, 0.03 s at × 100: enough to stop in the taper
  const Scene sa = stiff_scene(50, 25.0, 5.0), sb = stiff_scene(100, 50.0, 2.5);
  const RunSummary a = run_for_taus(sa, taus);
  const RunSummary b = run_for_taus(sb, taus);
  ASSERT_EQ(a.outcome, Outcome::Blocked) << to_string(a.outcome);
  EXPECT_EQ(b.outcome, a.outcome);
  const double tau_a = tau_s(sa), tau_b = tau_s(sb);
  EXPECT_NEAR(b.t_sim_s / tau_b, a.t_sim_s / tau_a, 0.01 * a.t_sim_s / tau_a);
  const double front_a = a.trajectory.back().x_max_m, front_b = b.trajectory.back().x_max_m;
  const double travel_a = a.trajectory.back().centre_m.x() - a.trajectory.front().centre_m.x();
  const double travel_b = b.trajectory.back().centre_m.x() - b.trajectory.front().centre_m.x();
  EXPECT_NEAR(travel_b, travel_a, 0.01 * travel_a);
  EXPECT_NEAR(front_b, front_a, 0.01 * travel_a);
  // Control: ΔP doubled on the × 50 cell (same density as b): it is pushed further.
  const RunSummary c = run_for_taus(stiff_scene(50, 50.0, 2.5), taus);
  const double travel_c = c.trajectory.back().centre_m.x() - c.trajectory.front().centre_m.x();
  EXPECT_GT(travel_c, travel_a + 0.05 * travel_a) << "outcome " << to_string(c.outcome);
}

}  // namespace
}  // namespace pcrit
