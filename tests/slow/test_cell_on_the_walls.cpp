// A point of the d = 0.3 R0 SPH table (session 9) whose first run blew up: the cell, blocked at
// 4.9 Pa with its front in a 2.8 µm pore, lies on the taper's walls for 10⁵ steps. With the
// default fluid–wall and barrier springs (10 ΔP d) a plasma particle caught between membrane and
// wall is pushed into the wall at t ≈ 0.21 s and a membrane particle flies off at 0.24 m/s (guard
// mach, step 148 099). With the SPH table's springs (30 ΔP d, bench/sph_table_sweep.sh) it stays
// blocked and calm (docs/results.md, session 10). Slow (≈ 170 s on one core): run by hand.
#include <gtest/gtest.h>

#include "solver/run/cell_run.hpp"

namespace pcrit {
namespace {

TEST(CoarseCellRunSlow, ACellLyingOnTheWallsAtLowPressureStaysCalm) {
  Scene s;
  s.d_over_r0 = 0.3;
  s.dp_pa = 4.933919076133839;
  s.geometry.t_m = 2.6e-6;
  s.geometry.w_m = 2.8e-6;
  s.membrane.kappa_j = 0.5e-19;
  s.fluid.mu_in_pa_s = s.fluid.mu_out_pa_s;
  s.fluid.density_scale = 7.5;
  RunOptions o;
  o.coupling.fluid_wall_stiffness_over_load = 30;  // as bench/sph_table_sweep.sh
  o.coupling.barrier_stiffness_over_load = 30;
  o.t_max_s = 0.3;  // blocked at 0.236 s (2026-12-14)
  CellRun run(s, o);
  const RunSummary r = run.run();  // a guard would throw NumericalError here
  EXPECT_EQ(r.outcome, Outcome::Blocked) << "t_sim " << r.t_sim_s << " s";
  EXPECT_GT(r.t_sim_s, 0.22);  // past the failure with the default springs
  EXPECT_EQ(r.fluid_crossings, 0u);
  EXPECT_LT(r.max_area_error, 0.01);
  EXPECT_LT(r.max_volume_error, 0.01);
  EXPECT_LE(r.reynolds, 0.1);  // peak particle: 0.024 measured
  EXPECT_LE(r.mach, 0.1);      // 0.006 measured; the blow-up ran at 0.93
}

}  // namespace
}  // namespace pcrit
