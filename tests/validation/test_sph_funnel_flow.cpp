// The funnel without a cell, in its statistically steady state (the mean over the last
// averaging window, see solver/sph/flow_runner.hpp): Stokes regime (flow rate ∝ ΔP), the
// same flow rate through every cross-section, start-up bounded. At d = 0.3 R0 with the
// paper scene's density scale 20, so that the particles travel the ≈ 4 h over which the
// packing settles in about a minute (d = 0.15 R0: docs/results.md, bench/sph_funnel_convergence.sh).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

#include "solver/sph/flow_runner.hpp"

using namespace pcrit;
using namespace pcrit::sph;

namespace {
FlowResult run_funnel(double dp_pa, double d_over_r0 = 0.3) {
  Scene s;
  s.dp_pa = dp_pa;
  s.d_over_r0 = d_over_r0;
  s.fluid.density_scale = 20;
  FlowSetup setup = make_funnel_flow(s);
  FlowRunOptions o;
  // Both pressures at the same particle travel: two windows of 20 h at the tip, the first one the
  // start-up transient; shorter windows do not average the packing's fluctuations of Q̄ (± 3 % over
  // 10–20 ms at this resolution): with 3 windows of 5 h the sections differ by 4 %.
  o.window_travel_h = 20;
  o.fixed_windows = 2;
  const FlowResult r = run_steady_flow(setup, o, s.fluid.mach_max);
  const auto [lo, hi] = std::minmax_element(r.section_flow_rates_m3_per_s.begin(), r.section_flow_rates_m3_per_s.end());
  std::printf("funnel ΔP = %g Pa, d = %.2f R0: Q = %.5e m³/s, sections [%.5e, %.5e] (spread %.2f %%), Re %.2e, Ma %.2e, "
              "max |ρ/ρ0 − 1| %.2e, %ld steps, %d windows, peak speed %.2e m/s\n",
              dp_pa, d_over_r0, r.flow_rate_m3_per_s, *lo, *hi, 100 * (*hi - *lo) / r.flow_rate_m3_per_s, r.reynolds,
              r.mach, r.max_density_deviation, r.steps, r.windows, r.peak_speed_m_per_s);
  return r;
}
}  // namespace

// One test, so that ctest (a process per test) runs the two pressures once: ≈ 2 × 130 s on one core.
TEST(SphFunnelFlow, StokesLinearityAndMassConservation) {
  const FlowResult a = run_funnel(2.5), b = run_funnel(5.0);
  ASSERT_EQ(a.windows, 2);
  ASSERT_EQ(b.windows, 2);
  // Stokes regime: the flow rate is proportional to ΔP.
  EXPECT_NEAR(b.flow_rate_m3_per_s / a.flow_rate_m3_per_s, 2.0, 0.02);
  EXPECT_LT(b.reynolds, 0.1);
  EXPECT_LT(b.mach, 0.1);
  // Start-up with the ramped body force: density stays within Ma² of ρ0.
  EXPECT_LT(b.max_density_deviation, 0.01);
  for (const auto& [dp, r] : {std::pair{2.5, &a}, std::pair{5.0, &b}}) {
    // No particle shoots off: the fastest particle at any sample stays near the window's typical
    // peak (before the mirror-ratio cap: 30 × at d = 0.2 R0, up to 18 × here).
    EXPECT_LT(r->peak_speed_m_per_s, 1.5 * r->max_velocity_m_per_s);
    // Mass conservation: every section carries the mean flux within 1 %, and the flux's own
    // standard error is below that. 1 %, not 0.5 %: with the quadratic wall and δ-SPH the last
    // window's s.e. here is 0.55–0.75 % (the packing's Q̄ fluctuations at 3 particles across T;
    // 0.3–0.5 % with the linear wall). The sections
    // fluctuate with Q̄, so their comparison with the same window's mean is not limited by it.
    EXPECT_LT(r->flow_rate_sem_m3_per_s, 0.01 * r->flow_rate_m3_per_s);
    for (double q : r->section_flow_rates_m3_per_s)
      EXPECT_NEAR(q / r->flow_rate_m3_per_s, 1.0, 0.01) << "ΔP = " << dp;
  }
}
