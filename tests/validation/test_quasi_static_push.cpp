// Quasi-static push (membrane only), coarse mesh: a wide pore passes at a low pressure, a rigid
// cell blocks at every pressure in range, and the equilibria scale with (G_s, κ, ΔP) as the
// quasi-static limit requires (ΔP_c = (G_s/R0) F).
#include <gtest/gtest.h>

#include "solver/critical/quasi_static_evaluator.hpp"
#include "solver/quasistatic/quasi_static_push.hpp"

using namespace pcrit;

namespace {
// The follower load relaxed by FIRE, at the coupled run's 0.1 µm film, of which it is the check; the last
// test checks the default, the sealed-pressure potential at its own film.
QuasiStaticOptions coarse_options() {
  QuasiStaticOptions o;
  o.solver = EquilibriumSolver::Fire;
  o.wall.max_range_m = 0.1e-6;
  o.dp_step_pa = 2.0;
  return o;
}

CriticalResult coarse_critical(const Scene& scene, double max_dp_pa, double rel_tol) {
  CriticalOptions c;
  c.bisection.max_dp_pa = max_dp_pa;
  c.bisection.rel_tol = rel_tol;
  QuasiStaticEvaluatorOptions q;
  q.push = coarse_options();
  return critical_pressure(scene, c, quasi_static_evaluator_factory(q));
}
}  // namespace

TEST(QuasiStaticPush, AWidePorePassesAndARigidCellBlocks) {
  Scene scene;
  scene.d_over_r0 = 0.3;
  // w = 6 µm: the flat cell (7.8 µm across) folds only a little (docs/results.md: a few Pa at
  // this resolution, against ≈ 20 Pa for the paper's w = 2.4 µm).
  scene.geometry.w_m = 6e-6;
  const CriticalResult wide = coarse_critical(scene, 20.0, 0.2);
  ASSERT_EQ(wide.status, "converged");
  EXPECT_LT(wide.dp_c_pa, 4.0);
  scene.geometry.w_m = 2.4e-6;
  scene.membrane.gs_n_per_m = 1e-3;  // 200 × healthy: nothing in range deforms it enough
  const CriticalResult rigid = coarse_critical(scene, 10.0, 0.2);
  EXPECT_EQ(rigid.status, "blocks_at_max");
}

// Scaling law: ΔP_c = (G_s/R0) F(T/R0, w/R0, κ/(G_s R0²)) when k_d, k_v scale with G_s, so doubling
// G_s and κ together doubles ΔP_c. The loading step doubles with them (it is part of the path).
TEST(QuasiStaticPush, DoublingGsAndKappaDoublesTheCriticalPressure) {
  Scene scene;
  scene.d_over_r0 = 0.3;
  scene.geometry.w_m = 3.0e-6;
  const double tol = 0.02;
  const CriticalResult base = coarse_critical(scene, 200.0, tol);
  scene.membrane.gs_n_per_m *= 2;
  scene.membrane.kappa_j *= 2;
  CriticalOptions c;
  c.bisection.max_dp_pa = 400.0;
  c.bisection.rel_tol = tol;
  QuasiStaticEvaluatorOptions q;
  q.push = coarse_options();
  q.push.dp_step_pa *= 2;
  const CriticalResult doubled = critical_pressure(scene, c, quasi_static_evaluator_factory(q));
  ASSERT_EQ(base.status, "converged");
  ASSERT_EQ(doubled.status, "converged");
  EXPECT_NEAR(doubled.dp_c_pa / base.dp_c_pa, 2.0, 2.0 * tol) << base.dp_c_pa << " → " << doubled.dp_c_pa;
}

// Every term scales with (G_s, κ, ΔP) together, so the blocked equilibrium at (2 G_s, 2 κ, 2 ΔP)
// is the one at (G_s, κ, ΔP): the exact form of ΔP_c = (G_s/R0) F(…). (ΔP_c itself is found to
// within the budget-limited creep band near the threshold, docs/results.md, so the test compares
// equilibria.) The control, ΔP doubled alone, must move the cell measurably.
TEST(QuasiStaticPush, DoublingModuliAndPressureGivesTheSameEquilibrium) {
  Scene scene;
  scene.d_over_r0 = 0.3;
  scene.geometry.w_m = 3.0e-6;
  const QuasiStaticOptions o = coarse_options();
  const QuasiStaticPush base(scene, o);
  const QuasiStaticState b = base.solve(2.0, base.start_m());
  const QuasiStaticState control = base.solve(4.0, base.start_m());
  scene.membrane.gs_n_per_m *= 2;
  scene.membrane.kappa_j *= 2;
  const QuasiStaticPush doubled(scene, o);
  const QuasiStaticState s = doubled.solve(4.0, doubled.start_m());
  ASSERT_EQ(b.outcome, QuasiStaticOutcome::Blocked);
  ASSERT_EQ(s.outcome, QuasiStaticOutcome::Blocked);
  const double d = scene.spacing_m();
  double worst = 0;
  for (size_t k = 0; k < b.x_m.size(); ++k) worst = std::max(worst, (b.x_m[k] - s.x_m[k]).norm());
  EXPECT_LT(worst, 1e-2 * d);
  EXPECT_GT(control.front_x_m - b.front_x_m, 0.5 * d) << "doubling ΔP alone must push the cell on";
}

// The same scaling law for the static threshold of the sealed-pressure potential (L-BFGS), where it is
// exact to the bisection's tolerance: every term of Π scales with (G_s, κ, ΔP).
TEST(QuasiStaticPush, TheStaticThresholdDoublesWithGsAndKappa) {
  Scene scene;
  scene.d_over_r0 = 0.3;
  const double tol = 1e-3;
  auto threshold = [&](double scale) {
    Scene s = scene;
    s.membrane.gs_n_per_m *= scale;
    s.membrane.kappa_j *= scale;
    CriticalOptions c;
    c.bisection.max_dp_pa = 200.0 * scale;
    c.bisection.rel_tol = tol;
    QuasiStaticEvaluatorOptions q;
    q.push = coarse_options();
    q.push.solver = EquilibriumSolver::Lbfgs;
    q.push.wall = QuasiStaticOptions{}.wall;  // the potential's own 5 nm film
    q.push.dp_step_pa *= scale;
    return critical_pressure(s, c, quasi_static_evaluator_factory(q));
  };
  const CriticalResult base = threshold(1.0), doubled = threshold(2.0);
  ASSERT_EQ(base.status, "converged");
  ASSERT_EQ(doubled.status, "converged");
  EXPECT_NEAR(doubled.dp_c_pa / base.dp_c_pa, 2.0, 2.0 * tol) << base.dp_c_pa << " → " << doubled.dp_c_pa;
}

// FIRE relaxing the potential's force (another solver on the same energy) finds the L-BFGS fold to within
// its bracket's width (5 %; FIRE also calls a stalled cell blocked); the follower load, whose seal is read
// from the funnel's half-width and which lacks the fluid's push on the seal line, holds the cell well past
// it (docs/results.md, "The static threshold's contact").
TEST(QuasiStaticPush, FireOnThePotentialFindsTheLbfgsFold) {
  Scene scene;
  scene.d_over_r0 = 0.3;
  auto threshold = [&](EquilibriumSolver solver, FireLoad load, double tol) {
    CriticalOptions c;
    c.bisection.max_dp_pa = 100.0;
    c.bisection.rel_tol = tol;
    QuasiStaticEvaluatorOptions q;
    q.push = coarse_options();  // the coupled run's 0.1 µm film, where FIRE is quick
    q.push.wall_load_over_gs_per_r0 = kCoupledFilmWallLoadOverGsPerR0;
    q.push.solver = solver;
    q.push.fire_load = load;
    return critical_pressure(scene, c, quasi_static_evaluator_factory(q));
  };
  const CriticalResult lbfgs = threshold(EquilibriumSolver::Lbfgs, FireLoad::Follower, 1e-3);
  const CriticalResult fire = threshold(EquilibriumSolver::Fire, FireLoad::Potential, 0.05);
  const CriticalResult follower = threshold(EquilibriumSolver::Fire, FireLoad::Follower, 0.05);
  ASSERT_EQ(lbfgs.status, "converged");
  ASSERT_EQ(fire.status, "converged");
  ASSERT_EQ(follower.status, "converged");
  EXPECT_NEAR(fire.dp_c_pa, lbfgs.dp_c_pa, 0.05 * lbfgs.dp_c_pa) << "[" << fire.lo_pa << ", " << fire.hi_pa << "]";
  EXPECT_GT(follower.lo_pa, 1.2 * lbfgs.dp_c_pa);
}
