// Funnel signed distance (paper Fig. 3): sign and value at known points, the shoulder rule,
// periodic wrap, and the seeded fluid volume against the analytic one.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include "solver/geometry/funnel.hpp"
#include "solver/geometry/seeding.hpp"

namespace pcrit {
namespace {

constexpr double um = 1e-6;
const double kTan14 = std::tan(14.0 * M_PI / 180.0);

// T = 3, w = 2.4, l = 7.6/12/4.4 µm, 14°, with the sharp tip whose distances are checked by hand below.
GeometryParams paper() {
  GeometryParams p;
  p.tip_radius_m = 0.0;
  return p;
}

TEST(FunnelGeometry, DerivedDimensionsFollowTheShoulderRule) {
  for (double w : {1.8, 2.4, 3.0}) {
    GeometryParams p = paper();
    p.w_m = w * um;
    const Funnel f(p);
    EXPECT_NEAR(f.chamber_width_m(), (w + 9.6) * um, 1e-15);
    EXPECT_NEAR(f.length_m(), 24.0 * um, 1e-15);
    EXPECT_NEAR(f.taper_start_width_m(), (w + 2 * 12 * kTan14) * um, 1e-15);
    // Shoulders stay constant as w changes (paper): 1.81 µm upstream, 4.8 µm downstream.
    EXPECT_NEAR(f.upstream_shoulder_m(), (9.6 - 2 * 12 * kTan14) / 2 * um, 1e-15);
    EXPECT_NEAR(f.upstream_shoulder_m() / um, 1.808, 1e-3);
    EXPECT_NEAR(f.downstream_shoulder_m() / um, 4.8, 1e-12);
  }
}

TEST(FunnelGeometry, SdfInTheChamber) {
  const Funnel f(paper());
  // Chamber centre (x = 6 µm): nearest wall is the z slab at T/2 = 1.5 µm.
  EXPECT_NEAR(f.sdf(Vec3(6 * um, 0, 0)), -1.5 * um, 1e-12);
  // Near the side wall y = W/2 = 6 µm.
  EXPECT_NEAR(f.sdf(Vec3(6 * um, 5.5 * um, 0)), -0.5 * um, 1e-12);
  // Inside the top wall, 0.2 µm above it.
  EXPECT_NEAR(f.sdf(Vec3(6 * um, 0, 1.7 * um)), 0.2 * um, 1e-12);
  // Outside an edge of the channel (beyond both the side and the top wall): Euclidean.
  EXPECT_NEAR(f.sdf(Vec3(6 * um, 6.3 * um, 1.9 * um)), std::hypot(0.3, 0.4) * um, 1e-12);
}

TEST(FunnelGeometry, SdfInTheTaperAt14Degrees) {
  GeometryParams p = paper();
  p.t_m = 50 * um;  // thick slab, so only the side walls matter at z = 0
  const Funnel f(p);
  const double x = 18 * um;  // middle of the taper [12, 24)
  const double h = 1.2 * um + (24 * um - x) * kTan14;
  EXPECT_NEAR(f.half_width_m(x), h, 1e-15);
  // A point on the centre line: distance to the inclined wall is h cos14°.
  EXPECT_NEAR(f.sdf(Vec3(x, 0, 0)), -h * std::cos(14.0 * M_PI / 180.0), 1e-12);
  // Points offset along the wall normal by ±0.1 µm.
  const Vec3 n(kTan14 * std::cos(14.0 * M_PI / 180.0) * 0 + std::sin(14.0 * M_PI / 180.0),
               std::cos(14.0 * M_PI / 180.0), 0);  // outward normal of the upper taper wall
  const Vec3 on_wall(x, h, 0);
  EXPECT_NEAR(f.sdf(on_wall + 0.1 * um * n), 0.1 * um, 1e-12);
  EXPECT_NEAR(f.sdf(on_wall - 0.1 * um * n), -0.1 * um, 1e-12);
  EXPECT_NEAR(f.normal(on_wall - 0.1 * um * n).dot(n), 1.0, 1e-6);
}

class SdfGradient : public ::testing::TestWithParam<double> {};

TEST_P(SdfGradient, IsTheCentralDifferenceOfTheSdf) {
  // The analytic gradient (closest wall point) against central differences of the exact sdf,
  // at points of the fluid and the solid near the walls, skipping the medial axis and the
  // slab's edges, where the sdf has a kink and no gradient; with a sharp and a rounded tip.
  GeometryParams p = paper();
  p.tip_radius_m = GetParam() * um;
  const Funnel f(p);
  std::srand(7);
  auto u = [] { return std::rand() / double(RAND_MAX); };
  int checked = 0;
  for (int k = 0; k < 4000 && checked < 500; ++k) {
    const Vec3 p((-2 + 28 * u()) * um, (-7 + 14 * u()) * um, (-2 + 4 * u()) * um);
    const double h = 1e-4 * um;
    Vec3 fd;
    for (int a = 0; a < 3; ++a) {
      Vec3 e = Vec3::Zero();
      e[a] = h;
      fd[a] = (f.sdf(p + e) - f.sdf(p - e)) / (2 * h);
    }
    Vec3 fd2;  // the same at twice the step: differs where a kink lies within reach
    for (int a = 0; a < 3; ++a) {
      Vec3 e = Vec3::Zero();
      e[a] = 2 * h;
      fd2[a] = (f.sdf(p + e) - f.sdf(p - e)) / (4 * h);
    }
    if ((fd - fd2).norm() > 1e-6 || std::abs(fd.norm() - 1.0) > 1e-6) continue;
    Vec3 g;
    const double s = f.sdf(p, &g);
    EXPECT_NEAR(s, f.sdf(p), 0.0);
    EXPECT_LT((g - fd).norm(), 1e-6) << "at (" << p.transpose() / um << ") µm";
    ++checked;
  }
  EXPECT_EQ(checked, 500);
}

INSTANTIATE_TEST_SUITE_P(TipRadii, SdfGradient, ::testing::Values(0.0, 0.5, 1.0));

TEST(FunnelGeometry, RoundedTipKeepsTheNarrowestWidthAndIsTangentToBothWalls) {
  GeometryParams p = paper();
  p.t_m = 50 * um;
  const double rho = 1.0 * um;
  p.tip_radius_m = rho;
  const Funnel f(p);
  const double L = 24 * um;
  // The narrowest half-width, found by scanning, is w/2 at x = L − ρ.
  double hmin = 1.0, xmin = 0.0;
  for (int i = 0; i <= 200000; ++i) {
    const double x = 12 * um + i * (12 * um / 200000);
    if (f.half_width_m(x - 1e-15) < hmin) { hmin = f.half_width_m(x - 1e-15); xmin = x; }
  }
  EXPECT_NEAR(hmin, 1.2 * um, 1e-12);
  EXPECT_NEAR(xmin, L - rho, 1e-10);
  EXPECT_NEAR(f.narrowest_x_m(), L - rho, 1e-18);
  // The taper still starts at the paper's width; its wall meets the arc at a steeper angle.
  EXPECT_NEAR(f.taper_start_width_m(), (2.4 + 2 * 12 * kTan14) * um, 1e-15);
  const double angle = f.taper_wall_angle_deg() * M_PI / 180.0, tan_wall = std::tan(angle);
  EXPECT_NEAR(f.taper_wall_angle_deg(), 15.39, 0.01);
  EXPECT_NEAR(f.half_width_m(12 * um + 1e-12), f.taper_start_width_m() / 2, 1e-12);
  // Tangent to the taper wall: value and slope continuous where the arc starts.
  const double xa = L - rho * (1 + std::sin(angle)), e = 1e-9 * um;
  EXPECT_NEAR(f.half_width_m(xa - e), f.half_width_m(xa + e), 3 * e * tan_wall);
  const double slope_before = (f.half_width_m(xa - e) - f.half_width_m(xa - 2 * e)) / e;
  const double slope_after = (f.half_width_m(xa + 2 * e) - f.half_width_m(xa + e)) / e;
  EXPECT_NEAR(slope_before, -tan_wall, 1e-4);
  EXPECT_NEAR(slope_after, -tan_wall, 1e-4);
  EXPECT_NEAR(f.half_width_m(18 * um) - f.half_width_m(19 * um), tan_wall * um, 1e-15);
  // Points along a normal of the arc, 0.1 µm either side of it (centre (L − ρ, w/2 + ρ)).
  for (double deg : {-100.0, -90.0, -45.0, -10.0}) {
    const double a = deg * M_PI / 180.0;
    const Vec3 dir(std::cos(a), std::sin(a), 0);
    const Vec3 centre(L - rho, 1.2 * um + rho, 0);
    EXPECT_NEAR(f.sdf(centre + (rho + 0.1 * um) * dir), -0.1 * um, 1e-12) << deg;
    EXPECT_NEAR(f.sdf(centre + (rho - 0.1 * um) * dir), 0.1 * um, 1e-12) << deg;
    EXPECT_NEAR(f.normal(centre + (rho + 0.1 * um) * dir).dot(-dir), 1.0, 1e-9) << deg;
  }
  // The sealed profile holds w/2 past the narrowest section and follows the taper before it.
  EXPECT_NEAR(f.taper_half_width_m(L + 3 * um), 1.2 * um, 1e-18);
  EXPECT_NEAR(f.taper_half_width_m(L - 0.5 * rho), 1.2 * um, 1e-18);
  EXPECT_NEAR(f.taper_half_width_m(18 * um), f.half_width_m(18 * um), 1e-18);
  EXPECT_NEAR(f.taper_half_width_m(6 * um), f.half_width_m(18 * um) + 12 * um * tan_wall, 1e-15);
}

TEST(FunnelGeometry, RoundedTipFluidVolumeIsTheQuadratureOfTheHalfWidth) {
  for (double rho : {0.0, 0.5, 1.0, 2.0}) {
    GeometryParams p = paper();
    p.tip_radius_m = rho * um;
    const Funnel f(p);
    // Simpson's rule on 2 T ∫ h(x) dx over one unit, split at the taper's start (h jumps there).
    auto simpson = [&](double a, double b) {
      const int n = 200000;
      const double hstep = (b - a) / n;
      double sum = f.half_width_m(a + 1e-18) + f.half_width_m(b - 1e-18);
      for (int i = 1; i < n; ++i) sum += (i % 2 ? 4.0 : 2.0) * f.half_width_m(a + i * hstep);
      return sum * hstep / 3.0;
    };
    const double v = 2.0 * p.t_m * (simpson(0.0, 12 * um) + simpson(12 * um, 24 * um));
    EXPECT_NEAR(v / f.fluid_volume_m3(), 1.0, 1e-9) << "rho = " << rho;
  }
}

TEST(FunnelGeometry, SdfAtTheTipAndTheExpansionCorners) {
  GeometryParams p = paper();
  p.t_m = 50 * um;
  const Funnel f(p);
  // Just upstream of the tip, on the centre line: the tip corner (24, 1.2) is nearest.
  EXPECT_NEAR(f.half_width_m(24 * um - 1e-12), 1.2 * um, 1e-12 * kTan14 + 1e-18);
  EXPECT_LT(f.sdf(Vec3(23.99 * um, 0, 0)), 0.0);
  // Just downstream of the tip (x = 0.1 in the next unit), y = 1.0 µm (inside the opening):
  // nearest the tip corner (x = 0 ≡ 24, y = 1.2): distance hypot(0.1, 0.2); it is fluid.
  EXPECT_NEAR(f.sdf(Vec3(0.1 * um, 1.0 * um, 0)), -std::hypot(0.1, 0.2) * um, 1e-12);
  // Above the opening (y = 1.5 µm) the expansion face x = 0 is nearest: 0.1 µm.
  EXPECT_NEAR(f.sdf(Vec3(0.1 * um, 1.5 * um, 0)), -0.1 * um, 1e-12);
  // Inside the downstream shoulder block (x = 23.9, y = 3 µm): solid, nearest the expansion face x = 24.
  EXPECT_NEAR(f.sdf(Vec3(23.9 * um, 3.0 * um, 0)), 0.1 * um, 1e-12);
  // Upstream shoulder step at x = 12: corner (12, 4.192) and the face at x = 12.
  const double ht = 1.2 + 12 * kTan14;
  EXPECT_NEAR(f.sdf(Vec3(11.9 * um, 5.0 * um, 0)), -0.1 * um, 1e-12);
  EXPECT_NEAR(f.sdf(Vec3(12.0 * um, ht * um + 0.3 * um, 0)), 0.0, 1e-12);
}

TEST(FunnelGeometry, PeriodicWrap) {
  const Funnel f(paper());
  const double L = f.length_m();
  for (double x : {0.3, 5.0, 12.5, 20.0, 23.9}) {
    for (double y : {0.0, 1.0, 4.5}) {
      const Vec3 p(x * um, y * um, 0.4 * um);
      EXPECT_NEAR(f.sdf(p), f.sdf(p + Vec3(L, 0, 0)), 1e-15);
      EXPECT_NEAR(f.sdf(p), f.sdf(p - Vec3(3 * L, 0, 0)), 1e-15);
    }
  }
  EXPECT_NEAR(f.wrap_x(-0.5 * um), L - 0.5 * um, 1e-15);
  EXPECT_NEAR(f.wrap_x(L + 0.5 * um), 0.5 * um, 1e-15);
}

TEST(FunnelGeometry, AnalyticFluidVolume) {
  const Funnel f(paper());
  // T (a W + l2 (w + l2 tan14°)) with a = 12 µm, W = 12 µm, w = 2.4 µm.
  EXPECT_NEAR(f.fluid_volume_m3() / (um * um * um), 3.0 * (12 * 12 + 12 * (2.4 + 12 * kTan14)), 1e-9);
}

class SeededVolume : public ::testing::TestWithParam<std::tuple<double, double, double>> {};

TEST_P(SeededVolume, WithinTwoPercentOfAnalytic) {
  const auto [t, w, d_over_r0] = GetParam();
  GeometryParams p = paper();
  p.t_m = t * um;
  p.w_m = w * um;
  const Funnel f(p);
  const double d = d_over_r0 * 3.9 * um;
  const SeededParticles s = seed_particles(f, d, 2.6 * d);
  const double v = s.fluid.size() * s.particle_volume_m3;
  EXPECT_NEAR(v / f.fluid_volume_m3(), 1.0, 0.02) << "T=" << t << " w=" << w << " d/R0=" << d_over_r0;
  for (const auto& q : s.fluid) ASSERT_LT(f.sdf(q), 0.0);
  for (const auto& q : s.wall) {
    ASSERT_GE(f.sdf(q), 0.0);
    ASSERT_LE(f.sdf(q), 2.6 * d);
  }
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(s.spacing_m[a] / d, 1.0, 0.15);
}

INSTANTIATE_TEST_SUITE_P(Scenes, SeededVolume,
                         ::testing::Values(std::make_tuple(3.0, 2.4, 0.15), std::make_tuple(3.0, 1.8, 0.15),
                                           std::make_tuple(3.6, 3.0, 0.15), std::make_tuple(3.0, 2.4, 0.3),
                                           std::make_tuple(3.0, 2.4, 0.1)));

}  // namespace
}  // namespace pcrit
