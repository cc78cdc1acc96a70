// The implicit viscous step (ImplicitViscosity) against the exact decay of a shear wave, at steps
// past the explicit limit; momentum conservation of the mixed explicit–implicit step; and the
// step limit it leaves (the explicit particles' stiffest pair).
#include <gtest/gtest.h>

#include <cmath>

#include "solver/common/errors.hpp"
#include "solver/sph/fluid_solver.hpp"
#include "tests/support/sph_periodic_box.hpp"

using namespace pcrit;
using namespace pcrit::sph;

namespace {
constexpr double kD = 1e-6, kMu = 6e-3, kRho = 1000;

// A periodic lattice of n × n × nz particles (spacing d, h = 1.3 d), all cytoplasm, carrying the
// shear wave u_x = U sin(2π z / L_z): divergence-free, so it stays a pure viscous decay, at the
// rate ν k² in the continuum.
FluidSolver shear_wave(PhaseMask implicit, int nz) {
  const int n = 9;  // ≥ 3 (2h + skin) across, for an unambiguous minimum image
  Domain dom;
  dom.lo_m = Vec3::Zero();
  dom.hi_m = Vec3(n * kD, n * kD, nz * kD);
  dom.periodic = {true, true, true};
  Particles p;
  const double k = 2 * M_PI / (nz * kD);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int l = 0; l < nz; ++l) {
        const Vec3 r = kD * Vec3(i + 0.5, j + 0.5, l + 0.5);
        p.add(r, Vec3(1e-4 * std::sin(k * r.z()), 0, 0), kRho * kD * kD * kD, kRho, kMu, Phase::Cytoplasm);
      }
  SphSettings s;
  s.h_m = 1.3 * kD;
  s.rho0_kg_per_m3 = kRho;
  s.sound_speed_m_per_s = 1.0;
  s.background_pressure_pa = 10;
  s.lattice_spacing_m = Vec3::Constant(kD);
  s.implicit_viscosity = implicit;
  return FluidSolver(dom, std::move(p), s);
}

// Amplitude of the wave: 2 ⟨u_x sin kz⟩.
double amplitude(const FluidSolver& s, double k) {
  const auto& p = s.particles();
  double a = 0;
  for (std::size_t i = 0; i < p.size(); ++i) a += p.vx[i] * std::sin(k * p.z[i]);
  return 2 * a / static_cast<double>(p.size());
}

// Decay rate of the wave over `steps` steps of dt.
double decay_rate(FluidSolver& s, double dt, int steps, double k) {
  const double a0 = amplitude(s, k);
  for (int m = 0; m < steps; ++m) s.step(dt);
  return -std::log(std::abs(amplitude(s, k)) / a0) / (steps * dt);
}
}  // namespace

TEST(ImplicitViscosity, ShearWaveDecaysAtTheViscousRateAtStepsPastTheExplicitLimit) {
  const int nz = 24;
  const double k = 2 * M_PI / (nz * kD), rate = kMu / kRho * k * k;
  const double dt_explicit = 0.125 * std::pow(1.3 * kD, 2) * kRho / kMu;
  // Converged in dt, the implicit step decays the wave at ν k² to the operator's accuracy on
  // this lattice (k h = 0.34).
  {
    FluidSolver s = shear_wave(phase_bit(Phase::Cytoplasm), nz);
    const double t = 0.3 / rate, dt = 0.5 * dt_explicit;
    EXPECT_NEAR(decay_rate(s, dt, static_cast<int>(t / dt), k) / rate, 1.0, 0.02);
  }
  // At 20 × the explicit limit it stays stable and decays as backward Euler predicts:
  // amplitude × 1/(1 + λ dt) a step, λ the rate the converged run measured.
  FluidSolver converged = shear_wave(phase_bit(Phase::Cytoplasm), nz);
  const double lambda = decay_rate(converged, 0.1 * dt_explicit, 200, k);
  {
    FluidSolver s = shear_wave(phase_bit(Phase::Cytoplasm), nz);
    const double dt = 20 * dt_explicit;
    const int steps = 10;
    EXPECT_NEAR(decay_rate(s, dt, steps, k), std::log1p(lambda * dt) / dt, 1e-3 * lambda);
    EXPECT_GT(s.implicit_solve().iterations, 0);
    EXPECT_LT(s.implicit_solve().residual, 1e-8);
  }
  // The same step explicit grows without bound: the limit it lifts is real.
  {
    FluidSolver s = shear_wave(0, nz);
    for (std::size_t i = 0; i < s.particles().size(); ++i) s.particles().vy[i] = 1e-12 * static_cast<double>(i % 7);
    for (int m = 0; m < 20; ++m) s.step(20 * dt_explicit);
    EXPECT_GT(s.max_speed_m_per_s(), 1e3 * 1e-4);
  }
}

// Two phases, the cytoplasm implicit and the plasma explicit, random velocities on a jittered
// lattice (tests/support/sph_periodic_box.hpp): every pair force, including those across the
// boundary of the implicit set, is antisymmetric whatever the solver's residual, so Σ m v changes
// only by round-off.
TEST(ImplicitViscosity, MixedStepConservesMomentum) {
  FluidSolver s = pcrit::sph::testing::periodic_box(3, phase_bit(Phase::Cytoplasm));
  const double h = s.settings().h_m;
  const Vec3 p0 = s.momentum();
  double scale = 0;
  for (std::size_t i = 0; i < s.particles().size(); ++i) scale += s.particles().mass_kg[i] * s.particles().velocity(i).norm();
  // The step the solver allows: past the cytoplasm's explicit limit, at the plasma's.
  s.update_neighbours();
  s.equation_of_state();
  s.extrapolate_walls();
  s.compute_rates();
  const double dt = s.time_step_limits().viscous_s;
  EXPECT_GT(dt, 2.5 * 0.125 * h * h * 990 / 6e-3);
  for (int m = 0; m < 50; ++m) s.step(dt);
  EXPECT_LT((s.momentum() - p0).norm(), 1e-12 * scale);
  double scale1 = 0;
  for (std::size_t i = 0; i < s.particles().size(); ++i) scale1 += s.particles().mass_kg[i] * s.particles().velocity(i).norm();
  EXPECT_LT(scale1, 0.5 * scale);  // the viscous forces were real
  EXPECT_TRUE(std::isfinite(scale1));
}

// With the cytoplasm implicit, the limit is 0.125 h² ρ_min / μ_ij for the stiffest pair an
// explicit particle has, the harmonic mean of the plasma's and the cytoplasm's viscosity.
TEST(ImplicitViscosity, StepLimitIsTheExplicitParticlesStiffestPair) {
  FluidSolver s = shear_wave(0, 12);
  for (std::size_t i = 0; i < s.particles().size(); i += 2) {
    s.particles().phase[i] = Phase::Plasma;
    s.particles().mu_pa_s[i] = 1.2e-3;
  }
  EXPECT_DOUBLE_EQ(s.explicit_pair_viscosity_pa_s(), 6e-3);
  SphSettings set = s.settings();
  set.implicit_viscosity = phase_bit(Phase::Cytoplasm);
  FluidSolver imp(s.domain(), s.particles(), set);
  EXPECT_DOUBLE_EQ(imp.explicit_pair_viscosity_pa_s(), 2 * 1.2e-3 * 6e-3 / (7.2e-3));
  const double h = set.h_m;
  EXPECT_DOUBLE_EQ(imp.time_step_limits().viscous_s, 0.125 * h * h * kRho / (2 * 1.2e-3 * 6e-3 / 7.2e-3));
  set.implicit_viscosity = kFluidPhases;  // nothing explicit: no viscous limit
  FluidSolver all(s.domain(), s.particles(), set);
  EXPECT_TRUE(std::isinf(all.time_step_limits().viscous_s));
}
