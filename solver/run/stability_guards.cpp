#include "solver/run/stability_guards.hpp"

#include <cmath>
#include <sstream>

#include "solver/common/errors.hpp"
#include "solver/common/format.hpp"

namespace pcrit {

namespace {
std::string vec(const Vec3& v) {
  std::ostringstream o;
  o << "(" << v.x() << ", " << v.y() << ", " << v.z() << ")";
  return o.str();
}
}  // namespace

MembraneErrors membrane_errors(const MembraneModel& model, const Vec3List& x) {
  MembraneErrors e;
  e.area_error = model.area_m2(x) / model.rest_area_m2() - 1.0;
  e.volume_error = model.volume_m3(x) / model.rest_volume_m3() - 1.0;
  const auto& rest = model.mesh().rest_vertices_m;
  for (const auto& ed : model.mesh().edges) {
    const double l0 = (rest[ed[0]] - rest[ed[1]]).norm();
    e.max_strain = std::max(e.max_strain, (x[ed[0]] - x[ed[1]]).norm() / l0 - 1.0);
  }
  return e;
}

MembraneErrors check_guards(long step, const GuardLimits& lim, const Funnel& funnel, double d,
                            const sph::Particles& p, const MembraneModel& model, const Vec3List& xm,
                            const Vec3List& vm, bool check_fluid_in_wall) {
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!std::isfinite(p.x[i] + p.y[i] + p.z[i] + p.vx[i] + p.vy[i] + p.vz[i] + p.rho_kg_per_m3[i]))
      throw NumericalError("non_finite", step, "SPH particle id " + std::to_string(p.id[i]) + " has a NaN or Inf");
  }
  for (std::size_t k = 0; k < xm.size(); ++k)
    if (!xm[k].allFinite() || !vm[k].allFinite())
      throw NumericalError("non_finite", step, "membrane vertex " + std::to_string(k) + " has a NaN or Inf");
  const double tol = lim.wall_tolerance_over_d * d;
  for (std::size_t k = 0; k < xm.size(); ++k) {
    const double s = funnel.sdf(xm[k]);
    if (s > tol)
      throw NumericalError("particle_in_wall", step,
                           "membrane vertex " + std::to_string(k) + " at " + vec(xm[k] / kUm) + " µm is " +
                               std::to_string(s / kUm) + " µm inside the wall (bound " + std::to_string(tol / kUm) +
                               " µm)");
  }
  if (check_fluid_in_wall)
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (p.phase[i] != sph::Phase::Plasma && p.phase[i] != sph::Phase::Cytoplasm) continue;
      const double s = funnel.sdf(p.position(i));
      if (s > tol)
        throw NumericalError("particle_in_wall", step,
                             "fluid particle id " + std::to_string(p.id[i]) + " at " + vec(p.position(i) / kUm) +
                                 " µm is " + std::to_string(s / kUm) + " µm inside the wall");
    }
  const MembraneErrors e = membrane_errors(model, xm);
  const auto& rest = model.mesh().rest_vertices_m;
  if (e.max_strain + 1.0 > lim.max_edge_ratio)
    for (const auto& ed : model.mesh().edges) {
      const double r = (xm[ed[0]] - xm[ed[1]]).norm() / (rest[ed[0]] - rest[ed[1]]).norm();
      if (r > lim.max_edge_ratio)
        throw NumericalError("membrane_stretch", step,
                             "membrane edge " + std::to_string(ed[0]) + "–" + std::to_string(ed[1]) + " is " +
                                 std::to_string(r) + " × its rest length (bound " +
                                 std::to_string(lim.max_edge_ratio) + ")");
    }
  if (std::abs(e.area_error) > lim.max_area_error)
    throw NumericalError("area_drift", step,
                         "membrane area error " + std::to_string(e.area_error) + " exceeds ±" +
                             std::to_string(lim.max_area_error));
  if (std::abs(e.volume_error) > lim.max_volume_error)
    throw NumericalError("volume_drift", step,
                         "cell volume error " + std::to_string(e.volume_error) + " exceeds ±" +
                             std::to_string(lim.max_volume_error));
  return e;
}

void check_mach(long step, const GuardLimits& lim, const Funnel& funnel, const sph::Particles& p, double peak,
                double c) {
  if (!(peak > lim.max_mach * c)) return;
  std::size_t fastest = 0;
  double v2_max = -1;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.phase[i] == sph::Phase::Wall) continue;
    const double v2 = p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i] + p.vz[i] * p.vz[i];
    if (v2 > v2_max) v2_max = v2, fastest = i;
  }
  static const char* const kPhase[] = {"plasma", "cytoplasm", "membrane", "wall"};
  const Vec3 x = p.position(fastest);
  const double s = funnel.sdf(x);  // > 0 inside the wall
  throw NumericalError("mach", step,
                       std::string(kPhase[static_cast<int>(p.phase[fastest])]) + " particle id " +
                           std::to_string(p.id[fastest]) + " at " + vec(x / kUm) + " µm (" + short_number(std::abs(s) / kUm) +
                           (s > 0 ? " µm inside the wall" : " µm from the wall") + ") moves at " +
                           short_number(std::sqrt(v2_max)) + " m/s, above " + short_number(lim.max_mach) + " × the sound speed " + short_number(c) +
                           " m/s");
}

}  // namespace pcrit
