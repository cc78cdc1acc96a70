// Body-force-driven Poiseuille flow against the exact solutions (plane: parabola; duct:
// White 2006 series), at 5 and 10 particles across the thickness. The bound is
// ≤ 3 % at 10 across, decreasing with resolution; 20 across is in tests/slow.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/support/sph_channel_case.hpp"

using namespace pcrit::sph;
using pcrit::sph::testing::run_channel_case;

TEST(SphPoiseuille, PlaneLinearWallConvergesToWithinThreePercent) {
  const auto c5 = run_channel_case(false, 5, WallVelocity::Linear);
  const auto c10 = run_channel_case(false, 10, WallVelocity::Linear);
  EXPECT_LT(std::abs(c10.q_error()), 0.03);
  EXPECT_LT(std::abs(c10.uc_error()), 0.03);
  EXPECT_LT(std::abs(c10.q_error()), 0.5 * std::abs(c5.q_error()));  // first order at least
  EXPECT_LT(std::abs(c10.uc_error()), std::abs(c5.uc_error()));
}

TEST(SphPoiseuille, PlaneQuadraticWallIsWithinOnePercentAtTenAcross) {
  const auto c5 = run_channel_case(false, 5, WallVelocity::Quadratic);
  const auto c10 = run_channel_case(false, 10, WallVelocity::Quadratic);
  EXPECT_LT(std::abs(c10.q_error()), 0.01);
  EXPECT_LT(std::abs(c10.uc_error()), 0.01);
  EXPECT_LT(std::abs(c10.q_error()), std::abs(c5.q_error()));
}

TEST(SphPoiseuille, DuctQuadraticWallIsWithinThreePercentAtTenAcross) {
  const auto c5 = run_channel_case(true, 5, WallVelocity::Quadratic);
  const auto c10 = run_channel_case(true, 10, WallVelocity::Quadratic);
  EXPECT_LT(std::abs(c10.q_error()), 0.03);
  EXPECT_LT(std::abs(c10.uc_error()), 0.03);
  EXPECT_LT(std::abs(c10.q_error()), std::abs(c5.q_error()));
}

TEST(SphPoiseuille, DuctLinearWallAtFiveAcross) {
  // Coarse check of the funnel's wall model in a duct (the 10-across run is in tests/slow).
  const auto c5 = run_channel_case(true, 5, WallVelocity::Linear);
  EXPECT_LT(std::abs(c5.uc_error()), 0.08);
  EXPECT_LT(std::abs(c5.q_error()), 0.2);
}

TEST(SphPoiseuille, ADisorderedPackingFlowsLikeTheLattice) {
  // Fluid particles shifted by up to ±0.3 d per axis, as the funnel's converging flow leaves
  // them. Without density diffusion the shear compresses this packing (the standard divergence
  // is not exact for a shear flow on it) and the pressure that builds up slows the duct by
  // 12 % against the lattice run; with δ-SPH (Antuono et al. 2010) it is −0.25 %.
  const auto lattice = run_channel_case(true, 10, WallVelocity::Linear);
  const auto disordered = run_channel_case(true, 10, WallVelocity::Linear, 1e-4, 0.6);
  EXPECT_LT(std::abs(disordered.q_sim / lattice.q_sim - 1), 0.01);
  EXPECT_LT(std::abs(disordered.uc_sim / lattice.uc_sim - 1), 0.02);
}
