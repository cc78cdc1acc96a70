// Quasi-static push (membrane only): the pressure-step potential against the exact cap volume
// of a sphere and against finite differences; the start state and the seal.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>

#include "solver/membrane/mesh.hpp"
#include "solver/quasistatic/quasi_static_push.hpp"
#include "solver/quasistatic/sealed_pressure.hpp"
#include "solver/quasistatic/upstream_volume.hpp"

using namespace pcrit;

namespace {

// Evans–Fung with C0 = 2 R0, C1 = C2 = 0 is the sphere of radius R0.
MembraneMesh sphere(double r_m, double edge_m) {
  EvansFungShape s;
  s.r0_m = r_m;
  s.c0_m = 2 * r_m;
  s.c1_m = 0;
  s.c2_m = 0;
  return build_evans_fung_mesh(s, edge_m);
}

// Largest |central difference of e − grad| over every coordinate of x (step eps), and the largest |grad|.
struct GradientError { double worst = 0, scale = 0; };
GradientError central_difference_error(const std::function<double(const Vec3List&)>& e, const Vec3List& x,
                                       const Vec3List& grad, double eps) {
  GradientError r;
  for (size_t k = 0; k < x.size(); ++k)
    for (int c = 0; c < 3; ++c) {
      Vec3List xp = x, xm = x;
      xp[k][c] += eps;
      xm[k][c] -= eps;
      r.worst = std::max(r.worst, std::abs((e(xp) - e(xm)) / (2 * eps) - grad[k][c]));
      r.scale = std::max(r.scale, std::abs(grad[k][c]));
    }
  return r;
}

// The push's equilibrium after 2 Pa loading steps up to dp_max (each one blocked), every vertex then
// moved at random by up to 0.02 d: a loaded shape off equilibrium, for the gradient checks.
Vec3List loaded_and_shaken(const QuasiStaticPush& push, double d, double dp_max, unsigned seed) {
  Vec3List x = push.start_m();
  for (double dp = 2.0; dp <= dp_max; dp += 2.0) {
    const QuasiStaticState s = push.solve(dp, x);
    EXPECT_EQ(s.outcome, QuasiStaticOutcome::Blocked) << dp;
    x = s.x_m;
  }
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  for (auto& p : x) p += 0.02 * d * Vec3(u(rng), u(rng), u(rng));
  return x;
}

}  // namespace

TEST(UpstreamVolume, MatchesTheSphericalCapAndTheWholeVolume) {
  const double r = 3e-6;
  const MembraneMesh m = sphere(r, 0.15e-6);
  const Vec3List& x = m.rest_vertices_m;
  const double v = mesh_volume_m3(m, x);
  EXPECT_NEAR(upstream_volume_m3(m, x, 2 * r, 1e-9), v, 1e-6 * v);  // plane beyond the cell
  EXPECT_NEAR(upstream_volume_m3(m, x, -2 * r, 1e-9), 0.0, 1e-6 * v);
  for (double a : {-0.6, -0.2, 0.0, 0.3, 0.7}) {
    const double h = r * (1 + a);  // cap upstream of x = a r
    const double exact = M_PI * h * h * (3 * r - h) / 3;
    // Mesh volume vs sphere (≈ 0.2 %) plus the centroid rule on cut triangles.
    EXPECT_NEAR(upstream_volume_m3(m, x, a * r, 0.02 * r), exact, 0.01 * 4.19 * r * r * r) << "a = " << a;
  }
}

TEST(UpstreamVolume, GradientMatchesFiniteDifferences) {
  const EvansFungShape shape;
  const MembraneMesh m = build_evans_fung_mesh(shape, 0.3 * shape.r0_m);
  Vec3List x = m.rest_vertices_m;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  for (auto& p : x) p += 0.05e-6 * Vec3(u(rng), u(rng), u(rng));
  const double xs = 0.4e-6, w = 0.3e-6, eps = 1e-11;
  Vec3List g;
  upstream_volume_m3(m, x, xs, w, &g);
  const GradientError err =
      central_difference_error([&](const Vec3List& y) { return upstream_volume_m3(m, y, xs, w); }, x, g, eps);
  EXPECT_LT(err.worst, 1e-6 * err.scale);
}

TEST(QuasiStaticPush, StartsTouchingBothSideWallsAndRestsAtZeroPressure) {
  Scene scene;
  scene.d_over_r0 = 0.3;
  const QuasiStaticPush push(scene, QuasiStaticOptions{});
  const Vec3List& x = push.start_m();
  double min_gap = 1e9;
  for (const auto& p : x) min_gap = std::min(min_gap, push.funnel().half_width_m(p.x()) - std::abs(p.y()));
  // Just touching: inside the repulsion range, not through it (the rim meets the taper at the
  // shoulder, so the gap jumps there rather than closing continuously).
  EXPECT_LE(min_gap, push.wall_range_m());
  EXPECT_GT(min_gap, 0.8 * push.wall_range_m());
  ASSERT_TRUE(push.seal_x_m(x).has_value());
  EXPECT_LT(*push.seal_x_m(x), push.funnel().tip_x_m());
  const QuasiStaticState s = push.solve(0.0, x);
  EXPECT_EQ(s.outcome, QuasiStaticOutcome::Blocked);
  EXPECT_LT(s.max_strain, 0.05);  // the relaxed shape's own strain (flat bending reference) and the touch
}


// The sealed-pressure work Π_p (sealed_pressure.hpp): its force is −∇Π_p by central differences, for
// a cell squeezed into the taper with vertices rounding the tip's corner (where the seal is clamped
// to the narrowest section and the contact weights change fastest).
TEST(SealedPressure, ForceIsMinusTheGradientOfItsPotential) {
  Scene scene;
  scene.d_over_r0 = 0.3;
  QuasiStaticOptions o;
  o.solver = EquilibriumSolver::Lbfgs;
  const QuasiStaticPush push(scene, o);
  const Funnel& funnel = push.funnel();
  const double d = scene.spacing_m(), rc = push.wall_range_m();
  const SealedPressure sealed(funnel, SealedPressureParams{rc, 0.25 * d, d, 0.25 * d, 0.05 * d});
  // A loaded equilibrium near the threshold: its front is past the narrowest section, its seal there.
  const Vec3List x = loaded_and_shaken(push, d, 6.0, 7);
  double front = -1e9;
  for (const auto& p : x) front = std::max(front, p.x());
  EXPECT_GT(front, funnel.narrowest_x_m());
  double seal = 0;
  ASSERT_TRUE(sealed.seal_m(x, seal));
  EXPECT_LE(seal, funnel.narrowest_x_m());
  EXPECT_GT(seal, funnel.narrowest_x_m() - 2 * d);
  const double dp = 10.0;
  Vec3List f(x.size(), Vec3::Zero());
  sealed(push.membrane().mesh(), dp, x, f);
  const double eps = 1e-5 * d;
  Vec3List scratch(x.size());
  auto energy = [&](const Vec3List& y) {
    std::fill(scratch.begin(), scratch.end(), Vec3::Zero());
    return sealed(push.membrane().mesh(), dp, y, scratch);
  };
  Vec3List grad(f.size());
  for (size_t k = 0; k < f.size(); ++k) grad[k] = -f[k];
  const GradientError err = central_difference_error(energy, x, grad, eps);
  EXPECT_GT(err.scale, 0.0);
  EXPECT_LT(err.worst, 1e-5 * err.scale);
}

// V_ch is the integral of A_ch: dV_ch/ds by central differences equals the returned area, across the
// tip's kink and beyond the grid.
TEST(SealedPressure, ChannelVolumeIsTheIntegralOfItsArea) {
  Scene scene;
  scene.d_over_r0 = 0.3;
  const Funnel funnel(scene.geometry);
  const double d = scene.spacing_m();
  const SealedPressure sealed(funnel, SealedPressureParams{0.1e-6, 0.25 * d, d, 0.25 * d, 0.05 * d});
  for (double s : {-30e-6, 5e-6, 12.3e-6, 20e-6, 23.99e-6, 24.01e-6, 30e-6, 60e-6}) {
    double a = 0;
    sealed.channel_volume_m3(s, &a);
    const double h = 1e-9;
    const double fd = (sealed.channel_volume_m3(s + h) - sealed.channel_volume_m3(s - h)) / (2 * h);
    EXPECT_NEAR(fd, a, 1e-6 * std::max(a, 1e-12)) << "s = " << s;
  }
  double a_tip = 0;
  sealed.channel_volume_m3(funnel.tip_x_m() + 1e-6, &a_tip);  // past the tip: the tip's section
  EXPECT_NEAR(a_tip, 2 * (0.5 * funnel.tip_width_m() - 0.1e-6) * (funnel.thickness_m() - 0.2e-6), 1e-18);
}

// The side walls' repulsion along the edges (edge_wall_contact.hpp): its force is −∇E by central
// differences for a cell wrapped round the tip's corner, and it is what holds a chord off the corner
// when both of the chord's vertices stay outside the film.
TEST(EdgeWallContact, ForceIsMinusTheGradientOfItsEnergyAtTheTip) {
  Scene scene;
  scene.d_over_r0 = 0.3;
  QuasiStaticOptions o;
  o.wall.max_range_m = 0.1e-6;
  o.wall_load_over_gs_per_r0 = kCoupledFilmWallLoadOverGsPerR0;
  const QuasiStaticPush push(scene, o);
  const Funnel& funnel = push.funnel();
  const double d = scene.spacing_m();
  const Vec3List x = loaded_and_shaken(push, d, 8.0, 11);
  const WallRepulsionParams wall{push.wall_range_m(), 1e-4};
  const EdgeWallContact edges(funnel, push.membrane().mesh(), wall, 3);
  Vec3List f(x.size(), Vec3::Zero());
  const double e0 = edges(x, f);
  ASSERT_GT(e0, 0.0);
  Vec3List scratch(x.size());
  auto energy = [&](const Vec3List& y) {
    std::fill(scratch.begin(), scratch.end(), Vec3::Zero());
    return edges(y, scratch);
  };
  Vec3List grad(f.size());
  for (size_t k = 0; k < f.size(); ++k) grad[k] = -f[k];
  const GradientError err = central_difference_error(energy, x, grad, 1e-6 * d);
  EXPECT_GT(err.scale, 0.0);
  EXPECT_LT(err.worst, 1e-5 * err.scale);
}

TEST(EdgeWallContact, HoldsAChordOffTheTipsCorner) {
  Scene scene;
  scene.geometry.tip_radius_m = 1e-6;
  const Funnel funnel(scene.geometry);
  // Two vertices on either side of the rounded corner, each 0.2 µm outside the 0.1 µm film, whose chord
  // passes 35 nm inside the film: the vertices feel nothing, the chord's points do. The arc runs from
  // 15.4° upstream of its lowest point to the expansion face, 90° downstream.
  const double rho = scene.geometry.tip_radius_m, tip = funnel.tip_x_m();
  const Vec3 centre(tip - rho, 0.5 * funnel.tip_width_m() + rho, 0.0);
  const double r = rho + 0.3e-6, deg = M_PI / 180;
  const double a0 = -90 * deg - 10 * deg, a1 = -90 * deg + 60 * deg;
  MembraneMesh mesh;
  Vec3List x = {centre + r * Vec3(std::cos(a0), std::sin(a0), 0), centre + r * Vec3(std::cos(a1), std::sin(a1), 0)};
  mesh.edges = {{0, 1}};
  const WallRepulsionParams wall{0.1e-6, 1e-4};
  Vec3List f(2, Vec3::Zero());
  EXPECT_EQ(WallRepulsion(funnel, wall)(x, f), 0.0);
  EXPECT_EQ(EdgeWallContact(funnel, mesh, wall, 0)(x, f), 0.0);
  EXPECT_GT(EdgeWallContact(funnel, mesh, wall, 3)(x, f), 0.0);
  EXPECT_LT(f[0].y() + f[1].y(), 0.0);  // pushed away from the corner, back into the pore
}
