#include "solver/coupling/cell_in_funnel.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <utility>

#include "solver/common/errors.hpp"
#include "solver/common/point_triangle.hpp"
#include "solver/coupling/crossing_counter.hpp"
#include "solver/geometry/seeding.hpp"
#include "solver/membrane/stretch.hpp"
#include "solver/sph/flow_setup.hpp"

namespace pcrit {

namespace {
// One third of the area of the triangles around each vertex.
std::vector<double> vertex_areas(const MembraneMesh& mesh, const Vec3List& x) {
  std::vector<double> a(x.size(), 0.0);
  for (const auto& t : mesh.triangles) {
    const double at = 0.5 * (x[t[1]] - x[t[0]]).cross(x[t[2]] - x[t[0]]).norm();
    for (int v : t) a[v] += at / 3.0;
  }
  return a;
}

// The start shape x moved by dx along the channel: its rear's x and its least distance to the side walls.
std::pair<double, double> rear_and_clearance_m(const Funnel& funnel, const Vec3List& x, double dx) {
  double rear = std::numeric_limits<double>::max(), gap = rear;
  for (const Vec3& q : x) {
    rear = std::min(rear, q.x() + dx);
    gap = std::min(gap, -funnel.side_sdf_m(q.x() + dx, q.y()));
  }
  return {rear, gap};
}

// A start further down the chamber keeps the cell's rear in the unit whose tip judges the outcome (x ≥ 0)
// and the whole cell one spacing d clear of the side walls, so that no wall force acts at t = 0. `shape` is
// the relaxed cell centred at x_start; the other centres are its translates (start_shape_m relaxes once).
void check_start_x(const Funnel& funnel, const Vec3List& shape, double y, double d, double x_start) {
  const double x0 = funnel.chamber_centre_x_m();
  const double lo = x0 - rear_and_clearance_m(funnel, shape, x0 - x_start).first;
  double hi = x0;  // the largest clear x, scanned down the funnel in steps of d/20 (the centre is clear: the offset's bound)
  while (hi + d / 20 < funnel.tip_x_m() && rear_and_clearance_m(funnel, shape, hi + d / 20 - x_start).second >= d)
    hi += d / 20;
  if (x_start >= lo && x_start <= hi) return;
  char buf[300];
  std::snprintf(buf, sizeof buf,
                "cell_start_x_um = %g is out of range: %.3g to %.3g µm at cell_offset_y_um = %g (the relaxed cell's rear "
                "at x >= 0, and the cell one spacing clear of the side walls)",
                x_start * 1e6, lo * 1e6, hi * 1e6, y * 1e6);
  throw InputError(buf);
}
}  // namespace

Vec3 CellInFunnel::centre_m() const {
  Vec3 c = Vec3::Zero();
  for (const auto& p : x_m) c += p;
  return c / static_cast<double>(x_m.size());
}

std::unique_ptr<CellInFunnel> build_cell_in_funnel(const Scene& scene, const CouplingOptions& o) {
  const Funnel funnel(scene.geometry);
  const double d = scene.spacing_m();
  const double h = scene.fluid.h_over_d * d;
  const EvansFungShape& shape = scene.membrane.shape;
  const MembraneMesh mesh = build_evans_fung_mesh(shape, d);
  auto sys = std::make_unique<CellInFunnel>(funnel, MembraneModel(mesh, scene.membrane));
  sys->spacing_m = d;
  sys->h_m = h;

  // The cell lies flat (axis z), centred in the chamber, in the unloaded equilibrium of its
  // own energy: with the paper's flat bending reference the Evans–Fung mesh is not one (the
  // rim grows by 3 %, docs/model.md, Membrane), and relaxing inside the fluid would be the
  // first part of every run.
  const bool moved = o.cell_start_x_m >= 0;
  Vec3 centre(moved ? o.cell_start_x_m : funnel.chamber_centre_x_m(), o.cell_offset_y_m, 0.0);
  if (o.start_x_m.empty()) {
    sys->x_m = start_shape_m(sys->membrane, scene.cell_turn_deg, centre);
  } else {
    if (o.start_x_m.size() != mesh.rest_vertices_m.size())
      throw InputError("start shape: " + std::to_string(o.start_x_m.size()) + " vertices, the scene's mesh has " +
                       std::to_string(mesh.rest_vertices_m.size()));
    sys->x_m = o.start_x_m;
    centre = Vec3::Zero();
    for (const auto& q : sys->x_m) centre += q / static_cast<double>(sys->x_m.size());
  }
  double z_lo = 0, z_hi = 0, r_max = 0;
  for (const auto& q : sys->x_m) {
    z_lo = std::min(z_lo, q.z());
    z_hi = std::max(z_hi, q.z());
    r_max = std::max(r_max, std::hypot(q.x() - centre.x(), q.y() - centre.y()));
  }
  // The offset cell must start clear of the side walls by one spacing (no wall force at t = 0).
  const double max_offset = 0.5 * funnel.chamber_width_m() - r_max - d;
  if (o.start_x_m.empty() && !(std::abs(o.cell_offset_y_m) <= max_offset)) {
    char buf[200];
    std::snprintf(buf, sizeof buf, "cell_offset_y_um = %g is out of range: |offset| <= %.3g µm (chamber half-width "
                  "minus the cell's radius and one spacing)", o.cell_offset_y_m * 1e6, std::max(0.0, max_offset) * 1e6);
    throw InputError(buf);
  }
  if (o.start_x_m.empty() && moved)
    check_start_x(funnel, sys->x_m, o.cell_offset_y_m, d, o.cell_start_x_m);
  sys->v_m.assign(sys->x_m.size(), Vec3::Zero());

  const double rho0 = scene.fluid.rho_kg_per_m3 * scene.fluid.density_scale;
  sys->rho0_kg_per_m3 = rho0;
  const SeededParticles seeded = seed_particles(funnel, d, 2.0 * h);
  const double mu_out = scene.fluid.mu_out_pa_s, mu_in = scene.fluid.mu_in_pa_s;
  const double mu_membrane = 0.5 * (mu_in + mu_out);  // the membrane particles sit on both sides

  sph::Particles p;
  const double m_fluid = rho0 * seeded.particle_volume_m3;
  const double clearance = o.clearance_over_d * d;
  const double reach = r_max + clearance;
  std::size_t removed = 0;
  for (const auto& r : seeded.fluid) {
    const Vec3 q = r - centre;
    const double rho = std::hypot(q.x(), q.y());
    if (rho < reach && q.z() > z_lo - clearance && q.z() < z_hi + clearance) {
      double dist = std::numeric_limits<double>::max();
      for (const auto& t : mesh.triangles)
        dist = std::min(dist, (r - closest_point_on_triangle(r, sys->x_m[t[0]], sys->x_m[t[1]], sys->x_m[t[2]]).point).norm());
      if (dist < clearance) {
        ++removed;
        continue;
      }
      if (winding_number(mesh, sys->x_m, r) > 0.5) {
        p.add(r, Vec3::Zero(), m_fluid, rho0, mu_in, sph::Phase::Cytoplasm);
        ++sys->cytoplasm;
        continue;
      }
    }
    p.add(r, Vec3::Zero(), m_fluid, rho0, mu_out, sph::Phase::Plasma);
    ++sys->plasma;
  }
  // The membrane particles carry exactly the mass of the fluid shell they replace, shared by
  // vertex area, so the channel holds the mass of the seeded lattice.
  const std::vector<double> area = vertex_areas(mesh, sys->x_m);
  double total_area = 0;
  for (double a : area) total_area += a;
  for (std::size_t k = 0; k < sys->x_m.size(); ++k) {
    sys->mass_kg.push_back(m_fluid * static_cast<double>(removed) * area[k] / total_area);
    sys->vertex_id.push_back(p.add(sys->x_m[k], Vec3::Zero(), sys->mass_kg.back(), rho0, mu_membrane,
                                   sph::Phase::Membrane));
  }
  for (const auto& r : seeded.wall) p.add(r, Vec3::Zero(), m_fluid, rho0, mu_out, sph::Phase::Wall);
  sys->walls = seeded.wall.size();
  sys->cytoplasm_volume_ratio =
      m_fluid / rho0 * static_cast<double>(sys->cytoplasm) / sys->membrane.volume_m3(sys->x_m);

  // Wall repulsion (see CouplingOptions).
  sys->wall.range_m = o.wall.range_m(d);
  sys->fluid_wall.range_m = o.fluid_wall_range_over_d * d;
  sys->barrier.range_m = o.barrier_range_over_d * d;

  // Fluid: the cell-free funnel's box and settings (sph::make_funnel_flow), with the cell's particles.
  sys->u_estimate_m_per_s = o.velocity_margin * sph::funnel_peak_velocity_estimate(scene);
  // With the cell's viscous term implicit, the step and the sound speed answer only to the
  // stiffest pair an explicit (plasma) particle has: plasma with cytoplasm across the membrane.
  // A cytoplasm no more viscous than the plasma leaves that pair no stiffer than the plasma's own:
  // then the solve would lift nothing, and every particle stays explicit.
  const double mu_max = std::max({mu_in, mu_out, mu_membrane});
  const double mu_pair = 2.0 * mu_out * mu_max / (mu_out + mu_max);
  const bool implicit_cell = scene.fluid.viscous_step == sph::ViscousStep::ImplicitCell && mu_pair < mu_max;
  const double mu_step = implicit_cell ? mu_pair : mu_max;
  sph::SphSettings settings = sph::funnel_settings(scene, funnel, seeded.spacing_m, sys->u_estimate_m_per_s, mu_step,
                                                   std::min(scene.fluid.mach_max, o.pressure_mach));
  if (implicit_cell) settings.implicit_viscosity = sph::phase_bit(sph::Phase::Cytoplasm) | sph::phase_bit(sph::Phase::Membrane);
  settings.membrane_wall_pairs = o.membrane_wall_contact == MembraneWallContact::Sph;
  settings.membrane_pressure_from_fluid = o.membrane_pressure_from_fluid;
  settings.membrane_background_pressure = o.membrane_background_pressure;
  // The coupled run keeps the uncapped mirror it was validated with: with the cap the coarse
  // 6 Pa run's peak Re rose from ≤ 0.1 to 0.112 (not understood; see docs/model.md).
  settings.max_mirror_ratio = std::numeric_limits<double>::infinity();
  sys->fluid = std::make_unique<sph::FluidSolver>(sph::funnel_domain(funnel, h, d), std::move(p), settings);
  set_driving_pressure(*sys, scene.membrane, o, scene.dp_pa);
  return sys;
}

void set_driving_pressure(CellInFunnel& sys, const MembraneParams& membrane, const CouplingOptions& o, double dp_pa) {
  const double d = sys.spacing_m;
  sys.g_m_per_s2 = dp_pa / (sys.rho0_kg_per_m3 * sys.funnel.length_m());  // ΔP = ρ g L with the scaled density
  sys.wall.stiffness_n_per_m = o.wall.stiffness_n_per_m(membrane.ks_n_per_m(), dp_pa, d, sys.wall.range_m);
  const double floor_pa = o.fluid_spring_floor_over_gs_r0 * membrane.gs_n_per_m / membrane.shape.r0_m;
  sys.fluid_wall.stiffness_n_per_m = std::max(o.fluid_wall_stiffness_over_load * dp_pa, floor_pa) * d;
  sys.barrier.stiffness_n_per_m = std::max(o.barrier_stiffness_over_load * dp_pa, floor_pa) * d;
  sys.fluid->set_body_accel(Vec3(sys.g_m_per_s2, 0, 0));
  sys.fluid->set_background_pressure(o.background_over_dp * dp_pa);
}

void hold_cytoplasm_to_enclosed_volume(CellInFunnel& sys, double fraction) {
  sph::Particles& p = sys.fluid->particles();
  double volume = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.phase[i] == sph::Phase::Cytoplasm) volume += p.mass_kg[i] / p.rho_kg_per_m3[i];
  const double target = sys.cytoplasm_volume_ratio * sys.membrane.volume_m3(sys.x_m);
  if (!(volume > 0 && target > 0)) return;
  const double factor = std::pow(volume / target, fraction);
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.phase[i] == sph::Phase::Cytoplasm) p.rho_kg_per_m3[i] *= factor;
}

void shift_cell(CellInFunnel& sys, const Vec3& delta_m) {
  sph::Particles& p = sys.fluid->particles();
  const sph::Domain& box = sys.fluid->domain();
  for (std::size_t v = 0; v < sys.x_m.size(); ++v) sys.x_m[v] += delta_m;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.phase[i] != sph::Phase::Membrane && p.phase[i] != sph::Phase::Cytoplasm) continue;
    p.x[i] = box.wrap(0, p.x[i] + delta_m.x());
    p.y[i] += delta_m.y();
    p.z[i] += delta_m.z();
  }
}

}  // namespace pcrit
