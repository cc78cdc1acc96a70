// Convergence table of Poiseuille flow at 5, 10 and 20 particles across (docs/results.md).
#include <gtest/gtest.h>

#include <cmath>

#include "tests/support/sph_channel_case.hpp"

using namespace pcrit::sph;
using pcrit::sph::testing::run_channel_case;

namespace {
void converges(bool duct, WallVelocity w) {
  const auto c5 = run_channel_case(duct, 5, w), c10 = run_channel_case(duct, 10, w), c20 = run_channel_case(duct, 20, w);
  EXPECT_LT(std::abs(c10.q_error()), 0.03);
  EXPECT_LT(std::abs(c20.q_error()), std::abs(c10.q_error()));
  EXPECT_LT(std::abs(c10.q_error()), std::abs(c5.q_error()));
  EXPECT_LT(std::abs(c20.uc_error()), 0.03);
}
}  // namespace

TEST(SphPoiseuilleSlow, PlaneLinear) { converges(false, WallVelocity::Linear); }
TEST(SphPoiseuilleSlow, PlaneQuadratic) { converges(false, WallVelocity::Quadratic); }
TEST(SphPoiseuilleSlow, DuctLinear) { converges(true, WallVelocity::Linear); }
TEST(SphPoiseuilleSlow, DuctQuadratic) { converges(true, WallVelocity::Quadratic); }

// The same duct from a disordered packing (fluid particles shifted by up to ±0.3 d per axis):
// the flow where the funnel's converging flow has turned the lattice into a disordered
// packing. With the standard continuity equation it ran 8–13 % too slow at every resolution
// (session 5); the kernel-corrected one (session 6) converges like the lattice.
TEST(SphPoiseuilleSlow, DuctFromDisorderedPacking) {
  for (WallVelocity w : {WallVelocity::Linear, WallVelocity::Quadratic}) {
    const auto c5 = run_channel_case(true, 5, w, 1e-4, 0.6), c10 = run_channel_case(true, 10, w, 1e-4, 0.6),
               c20 = run_channel_case(true, 20, w, 1e-4, 0.6);
    EXPECT_LT(std::abs(c5.q_error()), 0.15);
    EXPECT_LT(std::abs(c10.q_error()), 0.03);
    EXPECT_LT(std::abs(c20.q_error()), 0.03);
    EXPECT_LT(std::abs(c20.uc_error()), 0.03);
  }
}
