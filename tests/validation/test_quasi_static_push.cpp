// Quasi-static push (membrane only), coarse mesh: a wide pore passes at a low pressure, a rigid
// cell blocks at every pressure in range, and ΔP_c scales with (G_s, κ) as the quasi-static
// limit requires (DESIGN §3).
#include <gtest/gtest.h>

#include "solver/quasistatic/quasi_static_push.hpp"

using namespace pcrit;

namespace {
QuasiStaticOptions coarse_options() {
  QuasiStaticOptions o;
  o.dp_step_pa = 2.0;
  o.dp_max_pa = 10.0;
  o.rel_tol = 0.2;
  return o;
}
}  // namespace

TEST(QuasiStaticPush, AWidePorePassesAndARigidCellBlocks) {
  Scene scene;
  scene.d_over_r0 = 0.3;
  const QuasiStaticOptions o = coarse_options();
  scene.geometry.w_m = 6e-6;  // wider than the cell is thick: a flat cell slides through
  const QuasiStaticCritical wide = QuasiStaticPush(scene, o).critical();
  ASSERT_TRUE(wide.dp_c_pa.has_value());
  EXPECT_LT(*wide.dp_c_pa, 2.0);
  scene.geometry.w_m = 2.4e-6;
  scene.membrane.gs_n_per_m = 1e-3;  // 200 × healthy: nothing in range deforms it enough
  const QuasiStaticCritical rigid = QuasiStaticPush(scene, o).critical();
  EXPECT_FALSE(rigid.dp_c_pa.has_value());
}

TEST(QuasiStaticPush, DoublingModuliDoublesTheCriticalPressure) {
  Scene scene;
  scene.d_over_r0 = 0.3;
  scene.geometry.w_m = 3.0e-6;
  QuasiStaticOptions o = coarse_options();
  o.dp_max_pa = 40.0;
  o.rel_tol = 0.02;
  const QuasiStaticCritical base = QuasiStaticPush(scene, o).critical();
  scene.membrane.gs_n_per_m *= 2;
  scene.membrane.kappa_j *= 2;
  o.dp_step_pa *= 2;
  o.dp_max_pa *= 2;
  const QuasiStaticCritical doubled = QuasiStaticPush(scene, o).critical();
  ASSERT_TRUE(base.dp_c_pa.has_value());
  ASSERT_TRUE(doubled.dp_c_pa.has_value());
  EXPECT_GT(*base.dp_c_pa, o.dp_step_pa / 2);  // not the first step: the test can tell
  EXPECT_NEAR(*doubled.dp_c_pa / *base.dp_c_pa, 2.0, 2.0 * 2 * o.rel_tol);
}
