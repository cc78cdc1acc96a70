#include "solver/membrane/stretch.hpp"

#include <algorithm>
#include <cmath>

#include "solver/common/errors.hpp"
#include "solver/membrane/equilibrium.hpp"
#include "solver/membrane/mesh.hpp"

namespace pcrit {

std::vector<int> bead_patch(const MembraneMesh& mesh, double contact_diameter_m, int sign) {
  const Vec3List& x = mesh.rest_vertices_m;
  int extreme = 0;
  for (int i = 0; i < static_cast<int>(x.size()); ++i)
    if (sign * x[i].x() > sign * x[extreme].x()) extreme = i;
  std::vector<int> ids;
  for (int i = 0; i < static_cast<int>(x.size()); ++i)
    if ((x[i] - x[extreme]).norm() <= 0.5 * contact_diameter_m) ids.push_back(i);
  return ids;
}

namespace {

double extent(const Vec3List& x, int axis) {
  double lo = 1e300, hi = -1e300;
  for (const auto& p : x) {
    lo = std::min(lo, p[axis]);
    hi = std::max(hi, p[axis]);
  }
  return hi - lo;
}

}  // namespace

StretchResult run_stretch(const MembraneModel& model, const StretchParams& sp) {
  std::vector<double> loads = sp.forces_n;
  if (loads.empty()) {
    if (sp.load_steps < 1) throw InputError("--load-steps must be >= 1");
    for (int k = 0; k <= sp.load_steps; ++k) loads.push_back(sp.max_force_n * k / sp.load_steps);
  }
  const MembraneMesh& mesh = model.mesh();
  const size_t n = mesh.rest_vertices_m.size();
  StretchResult out;
  out.patch_plus = bead_patch(mesh, sp.contact_diameter_m, +1);
  out.patch_minus = bead_patch(mesh, sp.contact_diameter_m, -1);
  out.rest_axial_m = extent(mesh.rest_vertices_m, 0);
  out.rest_transverse_m = extent(mesh.rest_vertices_m, 1);
  const double mean_edge = mesh_quality(mesh, mesh.rest_vertices_m).mean_edge_m;
  out.residual_tolerance_n = sp.residual_over_gs_d * model.params().gs_n_per_m * mean_edge;

  EquilibriumSettings es;
  es.residual_tol_n = out.residual_tolerance_n;
  es.max_evaluations = sp.max_evaluations;
  es.length_scale_m = 1e-6;  // lengths in µm, energy in G_s · µm²: variables and gradient O(1)
  es.energy_scale_j = model.params().gs_n_per_m * 1e-12;
  Vec3List applied(n, Vec3::Zero());
  const PotentialAndForces potential = [&](const Vec3List& x, Vec3List& f) {
    double e = model.forces(x, f);
    for (size_t i = 0; i < n; ++i) {
      e -= applied[i].dot(x[i]);
      f[i] += applied[i];
    }
    return e;
  };
  Vec3List x = mesh.rest_vertices_m;

  for (int k = 0; k < static_cast<int>(loads.size()); ++k) {
    const double force = loads[k];
    std::fill(applied.begin(), applied.end(), Vec3::Zero());
    for (int i : out.patch_plus) applied[i] = Vec3(force / out.patch_plus.size(), 0, 0);
    for (int i : out.patch_minus) applied[i] = Vec3(-force / out.patch_minus.size(), 0, 0);
    const Equilibrium eq = solve_equilibrium(potential, x, es);
    if (eq.nonfinite)
      throw NumericalError("stretch-energy-finite", k,
                           "membrane energy or force not finite at F = " + std::to_string(force * 1e12) + " pN");
    if (!eq.converged)
      throw NumericalError("stretch-equilibrium", k,
                           "no equilibrium at F = " + std::to_string(force * 1e12) + " pN after " +
                               std::to_string(eq.evaluations) + " evaluations (residual " +
                               std::to_string(eq.residual_n * 1e12) + " pN > tolerance " +
                               std::to_string(out.residual_tolerance_n * 1e12) + " pN)");
    x = eq.x_m;
    StretchPoint p;
    p.force_n = force;
    p.axial_m = extent(x, 0);
    p.transverse_m = extent(x, 1);
    p.area_change = model.area_m2(x) / model.rest_area_m2() - 1.0;
    p.volume_change = model.volume_m3(x) / model.rest_volume_m3() - 1.0;
    for (const auto& t : mesh.triangles) {
      auto area = [&](const Vec3List& v) { return 0.5 * (v[t[1]] - v[t[0]]).cross(v[t[2]] - v[t[0]]).norm(); };
      p.max_local_area_change = std::max(p.max_local_area_change, std::abs(area(x) / area(mesh.rest_vertices_m) - 1.0));
    }
    p.residual_n = eq.residual_n;
    p.evaluations = eq.evaluations;
    out.points.push_back(p);
    if (k + 1 == static_cast<int>(loads.size())) out.final_vertices_m = x;
  }
  return out;
}

Vec3List relaxed_shape_m(const MembraneModel& model, const StretchParams& params) {
  StretchParams p = params;
  p.forces_n = {0.0};
  return run_stretch(model, p).final_vertices_m;
}

Vec3List start_shape_m(const MembraneModel& model, double turn_deg, const Vec3& centre_m) {
  Vec3List x = relaxed_shape_m(model);
  const Eigen::AngleAxisd turn(turn_deg * M_PI / 180.0, Vec3::UnitZ());
  for (auto& p : x) p = turn * p + centre_m;
  return x;
}

}  // namespace pcrit
