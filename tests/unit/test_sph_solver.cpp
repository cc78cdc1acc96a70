// The SPH solver's conservation and invariance properties: a still fluid in the funnel
// stays still; momentum is conserved in a periodic box of two phases; repeated runs with
// the same thread count agree bit for bit; the time-step limits are the stated ones; the
// fluid's wall distances, which skip the funnel outline's distance where a bound allows, are the sdf's.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <random>

#include "solver/geometry/funnel.hpp"
#include "solver/sph/flow_runner.hpp"
#include "tests/support/sph_periodic_box.hpp"

using namespace pcrit;
using namespace pcrit::sph;
using pcrit::sph::testing::periodic_box;

namespace {
Scene coarse_funnel(double dp_pa) {
  Scene s;
  s.d_over_r0 = 0.3;
  s.dp_pa = dp_pa;
  return s;
}

void run_steps(FluidSolver& s, int n) {
  for (int k = 0; k < n; ++k) s.step(s.time_step_limits().dt_s());
}
}  // namespace

TEST(SphSolver, StillFluidInTheFunnelStaysStill) {
  FlowSetup setup = make_funnel_flow(coarse_funnel(0.0));
  run_steps(*setup.solver, 300);
  // Any error in the wall pressure or the kernel sums of the cut lattice would drive
  // currents; the flow at ΔP = 5 Pa peaks at 3.5e-4 m/s.
  EXPECT_LT(setup.solver->max_speed_m_per_s(), 1e-12);
}

TEST(SphSolver, FluidWallDistancesAreTheFunnelSdfsWhereverTheParticlesWander) {
  const Scene scene = coarse_funnel(5.0);
  const Funnel funnel(scene.geometry);
  FlowSetup setup = make_funnel_flow(scene);
  FluidSolver& s = *setup.solver;
  Particles& p = s.particles();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> step(-0.15 * scene.spacing_m(), 0.15 * scene.spacing_m());
  std::size_t checked = 0;
  for (int round = 0; round < 40; ++round) {
    // A random walk: particles drift across the periodic end, towards the walls and past them.
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.phase[i] != Phase::Wall) p.x[i] += step(rng), p.y[i] += step(rng), p.z[i] += step(rng);
    s.update_neighbours();
    s.extrapolate_walls();
    const auto& dist = s.wall_distances_m();
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (p.phase[i] == Phase::Wall) continue;
      ASSERT_EQ(dist[i], std::abs(funnel.sdf(p.position(i)))) << "round " << round << ", particle id " << p.id[i];
      ++checked;
    }
  }
  EXPECT_GT(checked, 1000u);
}

TEST(SphSolver, MomentumIsConservedInAPeriodicBox) {
  FluidSolver s = periodic_box(11);
  const Vec3 p0 = s.momentum();
  double scale = 0;
  for (std::size_t i = 0; i < s.particles().size(); ++i) scale += s.particles().mass_kg[i] * s.particles().velocity(i).norm();
  run_steps(s, 100);
  EXPECT_LT((s.momentum() - p0).norm(), 1e-12 * scale);
  // …while the velocities did change (viscous mixing): the test sees real forces.
  EXPECT_GT(s.particles().count(kFluidPhases), 0u);
  double scale1 = 0;
  for (std::size_t i = 0; i < s.particles().size(); ++i) scale1 += s.particles().mass_kg[i] * s.particles().velocity(i).norm();
  EXPECT_LT(scale1, 0.9 * scale);
}

TEST(SphSolver, RepeatedRunsAreIdentical) {
  auto run = [] {
    FlowSetup setup = make_funnel_flow(coarse_funnel(5.0));
    run_steps(*setup.solver, 200);
    const auto& p = setup.solver->particles();
    std::vector<double> state;
    for (std::uint32_t id = 0; id < p.size(); ++id) {
      const std::uint32_t i = p.index_of_id[id];
      state.insert(state.end(), {p.x[i], p.y[i], p.z[i], p.vx[i], p.vy[i], p.vz[i], p.rho_kg_per_m3[i]});
    }
    return state;
  };
  const auto a = run(), b = run();
  ASSERT_EQ(a.size(), b.size());
  EXPECT_TRUE(a == b);
  double vmax = 0;
  for (std::size_t k = 3; k < a.size(); k += 7) vmax = std::max(vmax, std::abs(a[k]));
  EXPECT_GT(vmax, 1e-6);  // it moved
}

TEST(SphSolver, TimeStepLimitsAreTheStatedOnes) {
  FluidSolver s = periodic_box(5);
  s.update_neighbours();
  s.equation_of_state();
  s.extrapolate_walls();
  s.compute_rates();
  const TimeStepLimits l = s.time_step_limits();
  const double h = s.settings().h_m;
  const auto& rho = s.particles().rho_kg_per_m3;  // 1000 ± 1 %
  const double rho_min = *std::min_element(rho.begin(), rho.end());
  ASSERT_LT(rho_min, 1000.0);
  EXPECT_DOUBLE_EQ(l.viscous_s, 0.125 * h * h * rho_min / 6e-3);  // μ_max: the cytoplasm
  EXPECT_DOUBLE_EQ(l.acoustic_s, 0.25 * h / (1.0 + s.max_speed_m_per_s()));
  EXPECT_DOUBLE_EQ(l.force_s, 0.25 * std::sqrt(h / s.max_accel_m_per_s2()));
  EXPECT_EQ(l.limiting(), "viscous");
  s.set_sound_speed(100.0);
  EXPECT_EQ(s.time_step_limits().limiting(), "acoustic");
}

// The viscous limit follows the lowest density, because a particle's viscous rate goes as
// 1/ρ_i (shown on the solver's own rates), and never exceeds the one at ρ0.
TEST(SphSolver, ViscousLimitFollowsTheLowestDensity) {
  FluidSolver s = periodic_box(5);
  auto& p = s.particles();
  for (std::size_t k = 0; k < p.size(); ++k) {
    p.vx[k] = p.vy[k] = p.vz[k] = 0.0;
    p.rho_kg_per_m3[k] = 1000.0;
  }
  s.update_neighbours();  // (re-sorts: look the particle up after it)
  const std::uint32_t i = p.index_of_id[123];
  // Viscous part of a_i: the change of a_i when v_i alone goes from 0 to u (pressure and
  // the density-diffusion terms do not depend on v).
  auto viscous_accel = [&](double rho_i) -> Vec3 {  // a Vec3, not an Eigen expression of locals
    p.rho_kg_per_m3[i] = rho_i;
    s.equation_of_state();
    p.vx[i] = 0.0;
    s.extrapolate_walls();
    s.compute_rates();
    const Vec3 a0(p.ax[i], p.ay[i], p.az[i]);
    p.vx[i] = 1e-3;
    s.extrapolate_walls();  // (sets the velocities the viscous term sees)
    s.compute_rates();
    p.vx[i] = 0.0;
    return Vec3(p.ax[i], p.ay[i], p.az[i]) - a0;
  };
  const Vec3 a_full = viscous_accel(1000.0);
  const Vec3 a_thin = viscous_accel(440.0);
  ASSERT_GT(a_full.norm(), 0.0);
  EXPECT_LT(a_full.x(), 0.0);  // a drag
  EXPECT_NEAR(a_thin.norm() / a_full.norm(), 1000.0 / 440.0, 1e-9);
  const double h = s.settings().h_m;
  const double at_rho0 = 0.125 * h * h * 1000 / 6e-3;
  EXPECT_DOUBLE_EQ(s.time_step_limits().viscous_s, 0.44 * at_rho0);
  p.rho_kg_per_m3[i] = 1100.0;  // all at or above ρ0: the ρ0 bound
  EXPECT_DOUBLE_EQ(s.time_step_limits().viscous_s, at_rho0);
}

TEST(SphSolver, SoundSpeedFollowsMorrisCriteria) {
  // Velocity, pressure and viscous-balance criteria, each in turn the largest.
  EXPECT_DOUBLE_EQ(choose_sound_speed(1.0, 0.0, 1000, 0.1, 1e-6, 1e-3), 10.0);
  EXPECT_DOUBLE_EQ(choose_sound_speed(0.0, 1000.0, 1000, 0.1, 1e-6, 1e-3), 10.0);
  EXPECT_DOUBLE_EQ(choose_sound_speed(0.0, 0.0, 1000, 0.1, 1e-6, 1e-3), 2.0);
}

TEST(SphSolver, ExtraForceAndPhaseMaskReachTheRightParticles) {
  FluidSolver s = periodic_box(2);
  auto& p = s.particles();
  const std::uint32_t i = p.index_of_id[17];
  p.phase[i] = Phase::Membrane;
  const Vec3 x0 = p.position(i);
  p.fx_ext[i] = 1e-9;  // N
  s.update_neighbours();
  s.equation_of_state();
  s.extrapolate_walls();
  s.compute_rates();
  const double ax_with = p.ax[p.index_of_id[17]];
  p.fx_ext[p.index_of_id[17]] = 0;
  s.compute_rates();
  EXPECT_NEAR(ax_with - p.ax[p.index_of_id[17]], 1e-9 / p.mass_kg[p.index_of_id[17]], 1e-6 * std::abs(ax_with));
  s.integrate(1e-9, kFluidPhases);  // membrane excluded: the coupler moves it
  EXPECT_EQ(p.position(p.index_of_id[17]), x0);
}

TEST(SphSolver, ViscosityBetweenPhasesIsTheHarmonicMean) {
  // Two particles 0.8 h apart in a periodic box, one plasma (μ1) one cytoplasm (μ2), moving
  // against each other: the viscous acceleration is Morris's with 2 μ1 μ2/(μ1 + μ2).
  const double h = 1e-6, mu1 = 1.2e-3, mu2 = 6e-3, m = 1e-15, rho = 1000;
  Domain dom;
  dom.lo_m = Vec3::Zero();
  dom.hi_m = Vec3::Constant(10 * h);
  dom.periodic = {true, true, true};
  Particles p;
  p.add(Vec3(5 * h, 5 * h, 5 * h), Vec3(1e-3, 0, 0), m, rho, mu1, Phase::Plasma);
  p.add(Vec3(5.8 * h, 5 * h, 5 * h), Vec3(-1e-3, 0, 0), m, rho, mu2, Phase::Cytoplasm);
  SphSettings s;
  s.h_m = h;
  s.rho0_kg_per_m3 = rho;  // ρ = ρ0 and p_b = 0: no pressure force
  FluidSolver f(dom, std::move(p), s);
  f.update_neighbours();
  f.equation_of_state();
  f.extrapolate_walls();
  f.compute_rates();
  const WendlandC2 w(h);
  const double r = 0.8 * h, F = w.grad_over_r(r);
  const double expect = m * 2 * (2 * mu1 * mu2 / (mu1 + mu2)) / (rho * rho) * F * r * r / (r * r + 0.01 * h * h) * 2e-3;
  const auto& q = f.particles();
  EXPECT_NEAR(q.ax[q.index_of_id[0]], expect, 1e-12 * std::abs(expect));
  EXPECT_NEAR(q.ax[q.index_of_id[1]], -expect, 1e-12 * std::abs(expect));
  EXPECT_LT(expect, 0.0);  // drag: the plasma particle moving +x is slowed
}

TEST(SphSolver, MembraneWallPairsCanBeLeftToTheRepulsion) {
  // A membrane and a plasma particle, each 0.6 h from a wall particle and moving along it, with
  // a background pressure: with membrane_wall_pairs the membrane particle is pushed and dragged
  // by the wall like the plasma one; without, it feels nothing from the wall, the plasma
  // particle still does.
  const double h = 1e-6, m = 1e-15, rho = 1000;
  Domain dom;
  dom.lo_m = Vec3::Zero();
  dom.hi_m = Vec3::Constant(20 * h);
  dom.periodic = {true, true, true};
  auto accel = [&](bool pairs) {
    Particles p;
    p.add(Vec3(5 * h, 5 * h, 5 * h), Vec3::Zero(), m, rho, 1.2e-3, Phase::Wall);
    p.add(Vec3(5 * h, 5 * h, 5.6 * h), Vec3(1e-3, 0, 0), m, rho, 1.2e-3, Phase::Membrane);
    p.add(Vec3(15 * h, 15 * h, 15 * h), Vec3::Zero(), m, rho, 1.2e-3, Phase::Wall);
    p.add(Vec3(15 * h, 15 * h, 15.6 * h), Vec3(1e-3, 0, 0), m, rho, 1.2e-3, Phase::Plasma);
    SphSettings s;
    s.h_m = h;
    s.rho0_kg_per_m3 = rho;
    s.background_pressure_pa = 10.0;
    s.membrane_wall_pairs = pairs;
    FluidSolver f(dom, std::move(p), s);
    f.update_neighbours();
    f.equation_of_state();
    f.extrapolate_walls();
    f.compute_rates();
    const auto& q = f.particles();
    return std::pair{Vec3(q.ax[q.index_of_id[1]], q.ay[q.index_of_id[1]], q.az[q.index_of_id[1]]),
                     Vec3(q.ax[q.index_of_id[3]], q.ay[q.index_of_id[3]], q.az[q.index_of_id[3]])};
  };
  const auto [mem_on, plasma_on] = accel(true);
  const auto [mem_off, plasma_off] = accel(false);
  EXPECT_GT(mem_on.z(), 0.0);   // pushed off the wall
  EXPECT_LT(mem_on.x(), 0.0);   // dragged (no-slip)
  EXPECT_EQ(mem_off.norm(), 0.0);
  EXPECT_EQ(plasma_off, plasma_on);
  EXPECT_TRUE(plasma_on.isApprox(mem_on, 1e-12));  // same configuration, same force, when the pairs are on
}

// A sheet of membrane particles on a slab of plasma with nothing above it: the sheet's kernel
// support is one-sided, as a membrane vertex's is by a wall it does not see. In a still fluid at
// the background pressure p_b the sheet is pulled into the empty side by p_b alone; with the
// membrane's pairs relative to p_b (membrane_background_pressure false) it feels nothing. With
// the densities perturbed, leaving p_b out of the membrane's pairs gives the membrane exactly what
// p_b = 0 gives, and the pair forces stay antisymmetric.
TEST(SphSolver, TheBackgroundPressureCanBeLeftOutOfTheMembranesPairs) {
  const double d = 1e-6, m = 1e-15, rho0 = 1000;
  Domain dom;
  dom.lo_m = Vec3::Zero();
  dom.hi_m = Vec3(10 * d, 10 * d, 20 * d);
  dom.periodic = {true, true, false};
  auto rates = [&](double pb, bool membrane_pb, double jitter) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1, 1);
    Particles p;
    for (int i = 0; i < 10; ++i)
      for (int j = 0; j < 10; ++j)
        for (int k = 0; k < 6; ++k)
          p.add(d * Vec3(i + 0.5, j + 0.5, k + 5.5), Vec3::Zero(), m, rho0 * (1 + jitter * u(rng)), 1.2e-3,
                k == 5 ? Phase::Membrane : Phase::Plasma);
    SphSettings s;
    s.h_m = 1.3 * d;
    s.rho0_kg_per_m3 = rho0;
    s.sound_speed_m_per_s = 1.0;
    s.background_pressure_pa = pb;
    s.membrane_background_pressure = membrane_pb;
    FluidSolver f(dom, std::move(p), s);
    f.update_neighbours();
    f.equation_of_state();
    f.compute_rates();
    return f.particles();
  };
  const auto sheet_az = [](const Particles& q) {
    double sum = 0;
    for (std::size_t i = 0; i < q.size(); ++i)
      if (q.phase[i] == Phase::Membrane) sum += q.az[i];
    return sum;
  };
  EXPECT_GT(sheet_az(rates(10.0, true, 0.0)), 0.0);  // pulled up, into the empty side
  const Particles still = rates(10.0, false, 0.0);
  for (std::size_t i = 0; i < still.size(); ++i)
    if (still.phase[i] == Phase::Membrane) EXPECT_EQ(still.az[i], 0.0) << i;
  const Particles off = rates(10.0, false, 0.01), zero = rates(0.0, true, 0.01);
  Vec3 momentum = Vec3::Zero();
  double scale = 0;
  for (std::size_t i = 0; i < off.size(); ++i) {
    const Vec3 a(off.ax[i], off.ay[i], off.az[i]);
    momentum += off.mass_kg[i] * a;
    scale += off.mass_kg[i] * a.norm();
    if (off.phase[i] != Phase::Membrane) continue;
    const Vec3 b(zero.ax[i], zero.ay[i], zero.az[i]);
    EXPECT_TRUE(a.isApprox(b, 1e-9)) << i << ": " << a.transpose() << " against " << b.transpose();
  }
  EXPECT_LT(momentum.norm(), 1e-12 * scale);
}

// The δ-SPH density diffusion (Antuono et al. 2010) on a disordered packing: zero for a linear
// density field (the kernel-corrected gradient makes it so), a one-particle bump decays, and the
// pair sums are antisymmetric (Σ V_i dρ_i/dt = 0).
TEST(SphSolver, DensityDiffusionIgnoresLinearFieldsAndDampsABump) {
  const double d = 1e-6, h = 1.3 * d, rho0 = 1000, eps = 1e-3;
  const int n = 14;
  Domain dom;
  dom.lo_m = Vec3::Constant(-d);
  dom.hi_m = Vec3::Constant((n + 1) * d);
  dom.periodic = {false, false, false};
  const Vec3 a = Vec3(0.3, -0.8, 0.5) / (n * d);  // density gradient direction and scale
  SphSettings set;
  set.h_m = h;
  set.rho0_kg_per_m3 = rho0;
  set.sound_speed_m_per_s = 1.0;
  set.density_diffusion = 0.1;
  const double scale = set.density_diffusion * h * set.sound_speed_m_per_s * rho0 * eps / (h * h);
  auto solve = [&](bool bump) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-0.3, 0.3);
    Particles p;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        for (int k = 0; k < n; ++k) {
          const Vec3 r = d * (Vec3(i + 0.5, j + 0.5, k + 0.5) + Vec3(u(rng), u(rng), u(rng)));
          const bool centre = i == n / 2 && j == n / 2 && k == n / 2;
          const double rho = bump ? rho0 * (1 + (centre ? eps : 0)) : rho0 * (1 + eps * a.dot(r));
          p.add(r, Vec3::Zero(), rho0 * d * d * d, rho, 1e-3, Phase::Plasma);
        }
    FluidSolver f(dom, std::move(p), set);
    // The δ-SPH term reads ∇ρ from the previous evaluation (compute_rates); the first one
    // starts from ∇ρ = 0, so only the second sees the field's gradient.
    f.compute_rates();
    const double first = f.particles().drho_dt[f.particles().index_of_id[n * n * n / 2 + n * n / 2 + n / 2]];
    f.compute_rates();
    return std::make_pair(std::move(f), first);
  };
  {
    const auto [f, first] = solve(false);
    EXPECT_GT(std::abs(first), 1e-3 * scale);  // without the gradient the linear field diffuses
    const auto& q = f.particles();
    double worst = 0;
    for (std::size_t i = 0; i < q.size(); ++i) {
      const Vec3 r = q.position(i);
      if ((r.array() < 2.5 * h).any() || (r.array() > n * d - 2.5 * h).any()) continue;  // full support only
      worst = std::max(worst, std::abs(q.drho_dt[i]));
    }
    EXPECT_LT(worst, 1e-9 * scale);
  }
  {
    const auto [f, first] = solve(true);
    const auto& q = f.particles();
    double sum = 0, sum_abs = 0, centre = 0;
    for (std::size_t i = 0; i < q.size(); ++i) {
      const double v = q.mass_kg[i] / q.rho_kg_per_m3[i];
      sum += v * q.drho_dt[i], sum_abs += v * std::abs(q.drho_dt[i]);
      if (q.rho_kg_per_m3[i] > rho0) centre = q.drho_dt[i];
    }
    EXPECT_LT(centre, -0.1 * scale);  // the bump decays
    EXPECT_LT(std::abs(sum), 1e-12 * sum_abs);
  }
}
