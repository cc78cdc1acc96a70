// Parts of the coupled run that can be checked on their own: the membrane sub-step
// against a dense eigen-decomposition, energy conservation of the sub-stepper, the
// winding number, the wall repulsion gradient, the fluid–membrane barrier, and every
// stability guard tripped on purpose.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "solver/common/errors.hpp"
#include "solver/coupling/crossing_counter.hpp"
#include "solver/coupling/membrane_barrier.hpp"
#include "solver/coupling/membrane_substepper.hpp"
#include "solver/coupling/wall_repulsion.hpp"
#include "solver/run/stability_guards.hpp"
#include "tests/unit/sharp_tetrahedron.hpp"

namespace pcrit {
namespace {

struct Cell {
  MembraneParams params;
  MembraneMesh mesh;
  std::unique_ptr<MembraneModel> model;
  Funnel funnel{GeometryParams{}};
  Vec3List x;
  std::vector<double> mass;
  Cell(int frequency = 3) {
    mesh = build_evans_fung_mesh_frequency(params.shape, frequency);
    model = std::make_unique<MembraneModel>(mesh, params);
    x = mesh.rest_vertices_m;
    for (auto& p : x) p += Vec3(6e-6, 0, 0);  // chamber centre
    for (std::size_t k = 0; k < x.size(); ++k) mass.push_back(1e-14 * (1.0 + 0.3 * std::sin(1.0 * k)));
  }
};

TEST(MembraneSubstepper, StableDtMatchesTheDenseHessian) {
  Cell c(2);
  // Perturb so the Hessian is not the rest one.
  for (std::size_t k = 0; k < c.x.size(); ++k) c.x[k] += 2e-8 * Vec3(std::sin(3.0 * k), std::cos(5.0 * k), 0.3);
  WallRepulsion none(c.funnel, {1e-12, 0.0});  // no wall force anywhere near
  MembraneSubstepper sub(*c.model, none, c.mass);
  const int n = static_cast<int>(c.x.size());
  Eigen::MatrixXd A(3 * n, 3 * n);
  const double eps = 1e-11;
  Vec3List fp, fm;
  for (int j = 0; j < 3 * n; ++j) {
    Vec3List xp = c.x, xm = c.x;
    xp[j / 3][j % 3] += eps;
    xm[j / 3][j % 3] -= eps;
    c.model->forces(xp, fp);
    c.model->forces(xm, fm);
    for (int i = 0; i < 3 * n; ++i)
      A(i, j) = -(fp[i / 3][i % 3] - fm[i / 3][i % 3]) / (2 * eps) / std::sqrt(c.mass[i / 3] * c.mass[j / 3]);
  }
  const Eigen::MatrixXd S = 0.5 * (A + A.transpose());
  const double lambda_max = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(S).eigenvalues().cwiseAbs().maxCoeff();
  const double expected = 0.5 * 2.0 / std::sqrt(lambda_max);
  EXPECT_NEAR(sub.stable_dt_s(c.x, 0.5) / expected, 1.0, 0.02);
}

TEST(MembraneSubstepper, VerletConservesEnergyWithoutHydrodynamics) {
  Cell c(3);
  WallRepulsion none(c.funnel, {1e-12, 0.0});
  MembraneSubstepper sub(*c.model, none, c.mass);
  for (std::size_t k = 0; k < c.x.size(); ++k) c.x[k] += 3e-8 * Vec3(std::sin(3.0 * k), std::cos(5.0 * k), 0.2);
  Vec3List v(c.x.size(), Vec3::Zero()), f, zero(c.x.size(), Vec3::Zero());
  auto energy = [&]() {
    double e = c.model->forces(c.x, f);
    for (std::size_t k = 0; k < v.size(); ++k) e += 0.5 * c.mass[k] * v[k].squaredNorm();
    return e;
  };
  const double e0 = energy();
  const double dt = sub.stable_dt_s(c.x, 0.2);
  double worst = 0;
  for (int s = 0; s < 200; ++s) {
    sub.advance(c.x, v, zero, 10 * dt, 10);
    worst = std::max(worst, std::abs(energy() - e0));
  }
  EXPECT_LT(worst / e0, 0.02);
}

TEST(WindingNumber, InsideAndOutside) {
  Cell c(4);
  const Vec3 centre(6e-6, 0, 0);
  EXPECT_NEAR(winding_number(c.mesh, c.x, centre + Vec3(2.5e-6, 0, 0)), 1.0, 1e-6);  // in the rim region
  EXPECT_NEAR(winding_number(c.mesh, c.x, centre + Vec3(0, 0, 1.0e-6)), 0.0, 1e-6);  // above the dimple
  EXPECT_NEAR(winding_number(c.mesh, c.x, centre + Vec3(5e-6, 0, 0)), 0.0, 1e-6);    // beyond the rim
}

TEST(Crossings, EachWrongSideParticleWithItsDepthAndWallGap) {
  // Two particles on the wrong side, each δ past the middle of a face of the rim, one of them
  // stored one period downstream; two on their own side. find_crossings names exactly the two,
  // at the image nearest the cell, with depth δ (the face's centroid is the nearest membrane point)
  // and the wall gap of the chamber at x = 6 µm: min(T/2 − |z|, W/2 − |y|).
  Cell c(4);
  const double delta = 0.02e-6, L = c.funnel.length_m();
  // The face whose centroid lies farthest out along +x and along −y: on the rim, away from the dimple.
  auto face_point = [&](const Vec3& dir, double offset) {
    int best = 0;
    for (std::size_t t = 0; t < c.mesh.triangles.size(); ++t) {
      const auto& a = c.mesh.triangles[t], &b = c.mesh.triangles[best];
      if ((c.x[a[0]] + c.x[a[1]] + c.x[a[2]]).dot(dir) > (c.x[b[0]] + c.x[b[1]] + c.x[b[2]]).dot(dir)) best = t;
    }
    const auto& t = c.mesh.triangles[best];
    const Vec3 n = (c.x[t[1]] - c.x[t[0]]).cross(c.x[t[2]] - c.x[t[0]]).normalized();  // outward
    return Vec3((c.x[t[0]] + c.x[t[1]] + c.x[t[2]]) / 3.0 + offset * n);
  };
  const Vec3 plasma_in = face_point(Vec3(1, 0, 0), -delta), cyto_out = face_point(Vec3(0, -1, 0), delta);
  sph::Particles p;
  p.add(plasma_in, Vec3::Zero(), 1e-15, 1000, 1e-3, sph::Phase::Plasma);
  p.add(cyto_out + Vec3(L, 0, 0), Vec3::Zero(), 1e-15, 1000, 1e-3, sph::Phase::Cytoplasm);
  p.add(face_point(Vec3(1, 0, 0), delta), Vec3::Zero(), 1e-15, 1000, 1e-3, sph::Phase::Plasma);
  p.add(Vec3(6e-6 + 2.5e-6, 0, 0), Vec3::Zero(), 1e-15, 1000, 1e-3, sph::Phase::Cytoplasm);
  const std::vector<Crossing> found = find_crossings(c.mesh, c.x, p, c.funnel);
  ASSERT_EQ(found.size(), 2u);
  EXPECT_EQ(count_crossings(c.mesh, c.x, p, L), 2u);
  const Vec3 where[2] = {plasma_in, cyto_out};
  const sph::Phase phase[2] = {sph::Phase::Plasma, sph::Phase::Cytoplasm};
  const double half_t = 0.5 * c.funnel.thickness_m(), half_w = 0.5 * c.funnel.chamber_width_m();
  for (int k = 0; k < 2; ++k) {
    EXPECT_EQ(found[k].id, static_cast<std::uint32_t>(k));
    EXPECT_EQ(found[k].phase, phase[k]);
    EXPECT_NEAR((found[k].position_m - where[k]).norm(), 0.0, 1e-15);
    EXPECT_NEAR(found[k].depth_m / delta, 1.0, 1e-9);
    const double gap = std::min(half_t - std::abs(where[k].z()), half_w - std::abs(where[k].y()));
    EXPECT_NEAR(found[k].wall_gap_m, gap, 1e-12);
  }
}

// A tetrahedral "cell" (4 membrane particles) in a periodic box and one fluid particle near
// the face (0, 1, 2), placed by its signed offset along the face normal from the face centre.
struct BarrierBox {
  MembraneMesh mesh;
  Vec3List x_m;
  std::vector<std::uint32_t> vertex_id{0, 1, 2, 3};
  MembraneBarrierParams params{0.3e-6, 2e-6};
  Vec3 centre, normal;
  BarrierBox() {
    x_m = {Vec3(10e-6, 10e-6, 10e-6), Vec3(14e-6, 10e-6, 10e-6), Vec3(10e-6, 14e-6, 10e-6), Vec3(10e-6, 10e-6, 14e-6)};
    mesh.rest_vertices_m = x_m;
    mesh.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};  // outward
    centre = (x_m[0] + x_m[2] + x_m[1]) / 3.0;
    normal = (x_m[2] - x_m[0]).cross(x_m[1] - x_m[0]).normalized();  // outward normal of (0, 2, 1): −z
  }
  // Extra forces on [vertex 0..3, fluid] for a fluid particle of `phase` at `pos`.
  std::vector<Vec3> forces(const Vec3& pos, sph::Phase phase) const {
    sph::Domain dom;
    dom.lo_m = Vec3::Zero();
    dom.hi_m = Vec3::Constant(20e-6);
    dom.periodic = {true, true, true};
    sph::Particles p;
    for (const auto& x : x_m) p.add(x, Vec3::Zero(), 1e-15, 1000, 1e-3, sph::Phase::Membrane);
    p.add(pos, Vec3::Zero(), 1e-15, 1000, 1e-3, phase);
    sph::SphSettings s;
    s.h_m = 2.5e-6;
    sph::FluidSolver f(dom, std::move(p), s);
    f.update_neighbours(true);
    MembraneBarrier(mesh, vertex_id, 5).apply(params, x_m, f);
    const auto& q = f.particles();
    std::vector<Vec3> out;
    for (std::uint32_t id = 0; id < 5; ++id) {
      const std::size_t i = q.index_of_id[id];
      out.emplace_back(q.fx_ext[i], q.fy_ext[i], q.fz_ext[i]);
    }
    return out;
  }
};

TEST(MembraneBarrier, PushesFluidBackToItsOwnSideAndConservesMomentum) {
  const BarrierBox b;
  const double k = b.params.stiffness_n_per_m, rc = b.params.range_m;
  // Plasma 0.1 µm outside: pushed out with k (r_b − s); its reaction shared equally by the
  // face's three vertices (closest point = face centre, barycentric ⅓ each).
  auto f = b.forces(b.centre + 0.1e-6 * b.normal, sph::Phase::Plasma);
  EXPECT_TRUE(f[4].isApprox(k * (rc - 0.1e-6) * b.normal, 1e-9));
  for (int v : {0, 1, 2}) EXPECT_TRUE(f[v].isApprox(-f[4] / 3.0, 1e-9));
  EXPECT_EQ(f[3].norm(), 0.0);
  // Plasma that crossed (0.1 µm inside): pushed back out, harder.
  f = b.forces(b.centre - 0.1e-6 * b.normal, sph::Phase::Plasma);
  EXPECT_TRUE(f[4].isApprox(k * (rc + 0.1e-6) * b.normal, 1e-9));
  // Cytoplasm 0.1 µm inside: pushed inward; 0.4 µm inside (beyond r_b): nothing.
  f = b.forces(b.centre - 0.1e-6 * b.normal, sph::Phase::Cytoplasm);
  EXPECT_TRUE(f[4].isApprox(-k * (rc - 0.1e-6) * b.normal, 1e-9));
  f = b.forces(b.centre - 0.4e-6 * b.normal, sph::Phase::Cytoplasm);
  EXPECT_EQ(f[4].norm(), 0.0);
  // Off-centre, near an edge: total force zero, and F = −∇E by central differences.
  const Vec3 pos = b.x_m[0] + Vec3(1.0e-6, 0.02e-6, -0.15e-6);
  f = b.forces(pos, sph::Phase::Plasma);
  Vec3 total = Vec3::Zero();
  for (const auto& v : f) total += v;
  EXPECT_LT(total.norm(), 1e-12 * f[4].norm());
  auto energy = [&](const Vec3& x) {
    const Vec3 fx = b.forces(x, sph::Phase::Plasma)[4];
    return 0.5 * fx.squaredNorm() / k;  // E = ½ k (r_b − s)², |F| = k (r_b − s)
  };
  const double e = 1e-10;
  for (int a = 0; a < 3; ++a) {
    Vec3 dx = Vec3::Zero();
    dx[a] = e;
    EXPECT_NEAR(-(energy(pos + dx) - energy(pos - dx)) / (2 * e), f[4][a], 1e-6 * f[4].norm());
  }
}

TEST(MembraneBarrier, NextToASharpEdgeOrVertexPushesEachParticleTowardsItsOwnSide) {
  // Just outside the tetrahedron's edges and vertices, leaning towards one face (sharp_tetrahedron.hpp):
  // plasma there is on its own side and is pushed away from the closest point with k (r_b − s);
  // cytoplasm there is on the wrong side and is pushed back with k (r_b + s). By the closest face's
  // normal alone (a face-normal barrier) some plasma is pushed in.
  const BarrierBox b;
  const double eps = 0.05e-6, k = b.params.stiffness_n_per_m, rc = b.params.range_m;
  const SharpTetrahedron tet(eps);
  ASSERT_EQ(tet.x, b.x_m);
  for (std::size_t n = 0; n < tet.points.size(); ++n) {
    const Vec3 f_plasma = b.forces(tet.points[n], sph::Phase::Plasma)[4];
    EXPECT_TRUE(f_plasma.isApprox(k * (rc - eps) * tet.dirs[n], 1e-9)) << "point " << n;
    const Vec3 f_cyto = b.forces(tet.points[n], sph::Phase::Cytoplasm)[4];
    EXPECT_LT(f_cyto.dot(tet.dirs[n]), 0.0) << "point " << n;
    EXPECT_NEAR(f_cyto.norm() / (k * (rc + eps)), 1.0, 1e-9) << "point " << n;
  }
}

TEST(WallRepulsion, ForceIsMinusTheEnergyGradient) {
  GeometryParams sharp;  // the taper wall at exactly 14° (a rounded tip steepens it)
  sharp.tip_radius_m = 0.0;
  const Funnel funnel{sharp};
  const WallRepulsion wall(funnel, {0.3e-6, 1e-4});
  // Near the top wall; near the taper wall; far from all; in the corner of the taper wall and
  // the bottom wall, 0.1 µm from each (both push: the sum of the two walls' repulsions).
  const double hw = funnel.half_width_m(18e-6), c14 = std::cos(14 * M_PI / 180), s14 = std::sin(14 * M_PI / 180);
  const Vec3 corner = Vec3(18e-6, hw, -1.5e-6) - 0.1e-6 * Vec3(s14, c14, 0) + Vec3(0, 0, 0.1e-6);
  Vec3List x = {Vec3(6e-6, 0.5e-6, 1.35e-6), Vec3(18e-6, 2.5e-6, 0.1e-6), Vec3(6e-6, 0, 0), corner};
  Vec3List f(4, Vec3::Zero());
  const double e = wall(x, f);
  EXPECT_EQ(f[2], Vec3::Zero());  // far from every wall
  EXPECT_LT(f[0].z(), 0.0);       // pushed down, away from the top wall
  EXPECT_NEAR(f[3].z(), 1e-4 * 0.2e-6, 1e-16);                   // up, from the bottom wall
  EXPECT_NEAR(f[3].dot(Vec3(s14, c14, 0)), -1e-4 * 0.2e-6, 1e-16);  // inwards, from the taper wall
  const double o1 = 0.3e-6 - (hw - 2.5e-6) * c14;  // point 1's overlap with the taper wall
  EXPECT_NEAR(e, 0.5 * 1e-4 * (0.15e-6 * 0.15e-6 + o1 * o1 + 2 * 0.2e-6 * 0.2e-6), 1e-30);
  for (std::size_t k = 0; k < 4; ++k)
    for (int a = 0; a < 3; ++a) {
      const double h = 1e-10;
      Vec3List xp = x, xm = x, g(4, Vec3::Zero());
      xp[k][a] += h;
      xm[k][a] -= h;
      const double dE = (wall(xp, g) - wall(xm, g)) / (2 * h);
      EXPECT_NEAR(f[k][a], -dE, 1e-6 * std::max(1e-12, f[k].norm())) << k << " " << a;
    }
}

std::string guard_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const NumericalError& e) {
    return e.guard();
  }
  return "none";
}

TEST(StabilityGuards, EachTripsOnPurpose) {
  Cell c(3);
  sph::Particles p;
  p.add(Vec3(6e-6, 5e-6, 0), Vec3::Zero(), 1e-15, 1000, 1e-3, sph::Phase::Plasma);
  Vec3List v(c.x.size(), Vec3::Zero());
  const GuardLimits lim;
  const double d = 0.585e-6;
  auto check = [&](const sph::Particles& pp, const Vec3List& x, const Vec3List& vv, GuardLimits l = GuardLimits{}) {
    return guard_of([&] { check_guards(7, l, c.funnel, d, pp, *c.model, x, vv, true); });
  };
  EXPECT_EQ(check(p, c.x, v), "none");
  Vec3List bad_v = v;
  bad_v[3].x() = std::nan("");
  EXPECT_EQ(check(p, c.x, bad_v), "non_finite");
  sph::Particles q = p;
  q.z[0] = 3e-6;  // 1.5 µm inside the top wall
  EXPECT_EQ(check(q, c.x, v), "particle_in_wall");
  Vec3List stretched = c.x;
  stretched[5] += Vec3(0, 4e-6, 0);  // one vertex dragged 4 µm sideways
  EXPECT_EQ(check(p, stretched, v), "membrane_stretch");
  Vec3List grown = c.x;
  for (auto& r : grown) r = Vec3(6e-6, 0, 0) + 1.06 * (r - Vec3(6e-6, 0, 0));  // +12 % area, +19 % volume
  EXPECT_EQ(check(p, grown, v), "area_drift");
  GuardLimits loose_area = lim;
  loose_area.max_area_error = 0.5;
  EXPECT_EQ(check(p, grown, v, loose_area), "volume_drift");
  // The message names the guard and the step.
  try {
    check_guards(42, lim, c.funnel, d, q, *c.model, c.x, v, true);
  } catch (const NumericalError& e) {
    EXPECT_NE(std::string(e.what()).find("particle_in_wall"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("step 42"), std::string::npos);
  }
}

}  // namespace
}  // namespace pcrit
