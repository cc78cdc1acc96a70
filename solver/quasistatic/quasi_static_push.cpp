#include "solver/quasistatic/quasi_static_push.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include <Eigen/Geometry>

#include "solver/common/errors.hpp"
#include "solver/common/interrupt.hpp"
#include "solver/membrane/equilibrium.hpp"
#include "solver/membrane/stretch.hpp"
#include "solver/quasistatic/edge_wall_contact.hpp"
#include "solver/quasistatic/upstream_volume.hpp"

namespace pcrit {

const char* to_string(EquilibriumSolver s) { return s == EquilibriumSolver::Fire ? "fire" : "lbfgs"; }
const char* to_string(FireLoad l) {
  switch (l) {
    case FireLoad::Potential: return "potential";
    case FireLoad::PotentialWithoutSealPush: return "potential-without-seal-push";
    default: return "follower";
  }
}

const char* to_string(QuasiStaticOutcome o) {
  switch (o) {
    case QuasiStaticOutcome::Blocked: return "blocked";
    case QuasiStaticOutcome::Passed: return "passed";
    default: return "undecided";
  }
}

namespace {
double min_x(const Vec3List& x) {
  double v = std::numeric_limits<double>::max();
  for (const auto& p : x) v = std::min(v, p.x());
  return v;
}
double max_x(const Vec3List& x) {
  double v = std::numeric_limits<double>::lowest();
  for (const auto& p : x) v = std::max(v, p.x());
  return v;
}
}  // namespace

QuasiStaticPush::QuasiStaticPush(const Scene& scene, const QuasiStaticOptions& o)
    : funnel_(scene.geometry),
      model_(build_evans_fung_mesh(scene.membrane.shape, scene.spacing_m()), scene.membrane),
      o_(o),
      d_(scene.spacing_m()),
      sealed_(funnel_, SealedPressureParams{o.wall.range_m(d_), o.seal_margin_over_d * d_, d_, o.step_width_over_d * d_,
                                            o.seal_softness_over_d * d_}) {
  // The unloaded equilibrium, lying flat, centred in the chamber (as the coupled run starts).
  wall_.range_m = o_.wall.range_m(d_);
  if (!o.start_x_m.empty()) {
    if (o.start_x_m.size() != model_.vertex_count())
      throw InputError("start shape: " + std::to_string(o.start_x_m.size()) + " vertices, the scene's mesh has " +
                       std::to_string(model_.vertex_count()) + " (the same d and shape are needed)");
    start_ = o.start_x_m;
    return;
  }
  start_ = start_shape_m(model_, scene.cell_turn_deg, Vec3(funnel_.chamber_centre_x_m(), 0, 0));
  // Slide it downstream until the rim is within r_c of the taper's side walls (the fluid would
  // carry it there; without a seal there is no pressure difference to push it).
  auto clearance = [&](double shift) {
    double c = std::numeric_limits<double>::max();
    for (const auto& p : start_) c = std::min(c, funnel_.half_width_m(p.x() + shift) - std::abs(p.y()));
    return c - wall_.range_m;
  };
  double lo = 0.0, hi = 0.0;
  while (clearance(hi) > 0) {
    lo = hi;
    hi += 0.1 * d_;
    if (hi > funnel_.length_m())
      throw InputError("--w-um: the cell never touches the taper's side walls (taper entry " +
                       std::to_string(funnel_.taper_start_width_m() * 1e6) +
                       " µm wide); the quasi-static push needs w + 2 l2 tan θ below the cell's diameter");
  }
  for (int k = 0; k < 50; ++k) (clearance(0.5 * (lo + hi)) > 0 ? lo : hi) = 0.5 * (lo + hi);
  for (auto& p : start_) p.x() += hi;
}

double QuasiStaticPush::contact_weight(const Vec3& p) const {
  // 1 within r_c of a side wall, 0 beyond r_c + margin, smoothstep between.
  const double gap = funnel_.half_width_m(p.x()) - std::abs(p.y());
  const double g0 = wall_.range_m, g1 = wall_.range_m + o_.seal_margin_over_d * d_;
  if (gap <= g0) return 1.0;
  if (gap >= g1) return 0.0;
  const double u = (g1 - gap) / (g1 - g0);
  return u * u * (3.0 - 2.0 * u);
}

bool QuasiStaticPush::on_potential() const {
  return o_.solver == EquilibriumSolver::Lbfgs || o_.fire_load != FireLoad::Follower;
}

std::optional<double> QuasiStaticPush::seal_x_m(const Vec3List& x) const {
  if (on_potential()) {
    double s = 0.0;
    if (!sealed_.seal_m(x, s)) return std::nullopt;
    return s;
  }
  // Per side, the most downstream contact, a vertex counted back by (1 − weight) · 2d so that
  // the seal moves continuously as contacts come and go; the seal needs both sides.
  const double lowest = std::numeric_limits<double>::lowest();
  double plus = lowest, minus = lowest;
  for (const auto& p : x) {
    const double c = contact_weight(p);
    if (c <= 0.0) continue;
    double& side = p.y() > 0 ? plus : minus;
    side = std::max(side, p.x() - (1.0 - c) * 2.0 * d_);
  }
  if (plus == lowest || minus == lowest) return std::nullopt;
  return std::min(plus, minus);
}

WallRepulsionParams QuasiStaticPush::wall_at(double dp_pa) const {
  WallRepulsionParams wall = wall_;
  // The static threshold compares potentials along ΔP: their wall term must not change with ΔP. The
  // fixed load keeps a vertex's overlap below r_c/10 up to 20 G_s/R0 (26 Pa for the healthy cell);
  // 20 and 50 G_s/R0 give ΔP_c at the paper's point within one standard error of the mesh turns
  // (docs/results.md), and the softer wall is the better-conditioned minimisation.
  const double load_pa =
      on_potential() ? o_.wall_load_over_gs_per_r0 * model_.params().gs_n_per_m / model_.params().shape.r0_m : dp_pa;
  wall.stiffness_n_per_m = o_.wall.stiffness_n_per_m(model_.params().ks_n_per_m(), load_pa, d_, wall.range_m);
  return wall;
}

QuasiStaticState QuasiStaticPush::solve(double dp_pa, const Vec3List& x0, double budget_factor) const {
  QuasiStaticState s = o_.solver == EquilibriumSolver::Fire ? relax_fire(dp_pa, x0, budget_factor)
                                                            : minimise_sealed_potential(dp_pa, x0, budget_factor);
  // A cell that holds or passes only by giving up volume is not the cell of the scene: a red cell
  // keeps its volume through a transit, and k_v is a penalty, not a constraint.
  if (std::abs(s.volume_change) > o_.max_volume_change) {
    char detail[256];
    std::snprintf(detail, sizeof detail,
                  "the cell's volume changed by %+.1f %% at ΔP = %.4g Pa (%s), beyond the %.1f %% allowed "
                  "(--max-volume-change); a stiffer --kv-over-gs-per-r0 holds it",
                  100.0 * s.volume_change, dp_pa, to_string(s.outcome), 100.0 * o_.max_volume_change);
    throw NumericalError("volume_drift", s.evaluations, detail);
  }
  return s;
}

QuasiStaticState QuasiStaticPush::minimise_sealed_potential(double dp_pa, const Vec3List& x0, double budget_factor) const {
  const MembraneMesh& mesh = model_.mesh();
  const WallRepulsion repulsion(funnel_, wall_at(dp_pa));
  const EdgeWallContact edges(funnel_, mesh, repulsion.params(), o_.wall_points_per_edge);
  const double tip = funnel_.tip_x_m();
  const double gs = model_.params().gs_n_per_m;
  const double unplugged = o_.unplugged_volume_fraction * model_.rest_volume_m3();

  QuasiStaticState s;
  s.dp_pa = dp_pa;
  double seal = 0.0, loaded = 0.0;
  const double no_seal = sealed_.unsealed_line_m();
  // Π(x) = E_m + E_wall + Π_p: f = −∇Π exactly.
  const PotentialAndForces potential = [&](const Vec3List& x, Vec3List& f) {
    double e = model_.forces(x, f);
    e += repulsion(x, f) + edges(x, f);
    return e + sealed_(mesh, dp_pa, x, f, &seal, &loaded);
  };
  EquilibriumSettings es;
  es.residual_tol_n = o_.residual_over_gs_d * gs * d_;
  es.length_scale_m = d_;
  es.energy_scale_j = gs * d_ * d_;
  es.max_evaluations = static_cast<int>(budget_factor * o_.max_evaluations);
  // Passed: the whole cell downstream of the tip, or its front past the tip and (nearly) all of it
  // past its seal: it no longer plugs the pore, and the flow it held back carries it on.
  es.stop_when = [&](const Vec3List& x) {
    throw_if_interrupted();
    return min_x(x) > tip || (seal > no_seal && max_x(x) > tip && loaded < unplugged);
  };
  const Equilibrium eq = solve_equilibrium(potential, x0, es);
  if (eq.nonfinite) throw NumericalError("quasi-static-finite", eq.evaluations, "the potential or a force is not finite");
  s.x_m = eq.x_m;
  s.evaluations = eq.evaluations;
  double s_final = 0.0;
  const bool sealed = sealed_.seal_m(s.x_m, s_final);
  s.outcome = eq.stopped ? QuasiStaticOutcome::Passed
              : eq.converged && sealed ? QuasiStaticOutcome::Blocked
                                       : QuasiStaticOutcome::Undecided;
  s.seal_x_m = sealed ? s_final : std::numeric_limits<double>::quiet_NaN();
  describe(s, repulsion, edges);
  return s;
}

QuasiStaticState QuasiStaticPush::relax_fire(double dp_pa, const Vec3List& x0, double budget_factor) const {
  const MembraneMesh& mesh = model_.mesh();
  const size_t n = x0.size();
  const WallRepulsion repulsion(funnel_, wall_at(dp_pa));
  const EdgeWallContact edges(funnel_, mesh, repulsion.params(), o_.wall_points_per_edge);
  const double width = o_.step_width_over_d * d_;
  const double tip = funnel_.tip_x_m();
  const double tol = o_.residual_over_gs_d * model_.params().gs_n_per_m * d_;

  QuasiStaticState s;
  s.dp_pa = dp_pa;
  s.x_m = x0;
  s.outcome = QuasiStaticOutcome::Undecided;
  Vec3List f(n), grad, v(n, Vec3::Zero());
  std::optional<double> seal;
  double loaded_volume = 0.0;  // V_up(x_s): the volume the pressure step acts on
  // Forces with the seal read from the current shape: the pressure load −ΔP ∇V_up(x_s), or the
  // potential's (FireLoad).
  auto forces = [&](const Vec3List& x) {
    model_.forces(x, f);
    repulsion(x, f);
    edges(x, f);
    if (o_.fire_load != FireLoad::Follower) {
      double line = 0.0;
      sealed_(mesh, dp_pa, x, f, &line, &loaded_volume, o_.fire_load == FireLoad::Potential);
      seal = line > sealed_.unsealed_line_m() ? std::optional<double>(line) : std::nullopt;
    } else {
      seal = seal_x_m(x);
      loaded_volume = 0.0;
      if (seal) {
        loaded_volume = upstream_volume_m3(mesh, x, *seal, width, &grad);
        for (size_t k = 0; k < n; ++k) f[k] -= dp_pa * grad[k];
      }
    }
    double r = 0.0;
    for (const auto& fk : f) r = std::max(r, fk.norm());
    return r;
  };
  // FIRE (Bitzek et al., PRL 97, 170201, 2006) with unit masses: damped dynamics that only
  // needs forces (the seal makes the load non-conservative) and stops in the nearest
  // equilibrium. The step starts from the stiffest spring-like term and is capped so no
  // vertex moves more than 0.05 d per step.
  const MembraneParams& mp = model_.params();
  const double k_max = std::max({mp.ks_n_per_m(), mp.kd_n_per_m(), repulsion.params().stiffness_n_per_m, mp.kv_pa() * d_});
  const double dt0 = 0.2 / std::sqrt(k_max), dt_max = 10.0 * dt0, max_move = 0.05 * d_;
  double dt = dt0, alpha = 0.1;
  int since_negative = 0;
  double r = forces(s.x_m);
  // Stagnation (the coupled run's blocked test, in FIRE steps): the centroid moved less than
  // stall_over_d · d over the last stall_window steps. Near the threshold the seal, re-read
  // from the shape, keeps a residual above the tolerance while the cell no longer moves.
  std::vector<double> centroid_history;
  auto centroid_x = [&] {
    double c = 0;
    for (const auto& p : s.x_m) c += p.x();
    return c / static_cast<double>(n);
  };
  const int window_chunk = std::max(1, o_.stall_window / 2);
  const long budget = static_cast<long>(budget_factor * o_.max_evaluations);
  for (s.evaluations = 1; s.evaluations <= budget; ++s.evaluations) {
    if ((s.evaluations & 1023) == 0) throw_if_interrupted();
    if (s.evaluations % window_chunk == 0) {
      centroid_history.push_back(centroid_x());
      const size_t m = centroid_history.size();
      if (m >= 3 && std::abs(centroid_history[m - 1] - centroid_history[m - 3]) < o_.stall_over_d * d_ && seal) {
        s.outcome = QuasiStaticOutcome::Blocked;
        s.stalled = true;
        break;
      }
    }
    // Passed: the whole cell downstream of the tip, or its front past the tip and (nearly) all of
    // it past its seal, so that it no longer plugs the pore: the pressure step then has nothing
    // to act on here, and the flow it stopped holding back carries the cell on.
    if (min_x(s.x_m) > tip ||
        (max_x(s.x_m) > tip && loaded_volume < o_.unplugged_volume_fraction * model_.rest_volume_m3())) {
      s.outcome = QuasiStaticOutcome::Passed;
      break;
    }
    if (r < tol) {
      s.outcome = seal ? QuasiStaticOutcome::Blocked : QuasiStaticOutcome::Undecided;
      break;
    }
    double power = 0.0, vn = 0.0, fn = 0.0;
    for (size_t k = 0; k < n; ++k) {
      power += f[k].dot(v[k]);
      vn += v[k].squaredNorm();
      fn += f[k].squaredNorm();
    }
    vn = std::sqrt(vn);
    fn = std::sqrt(fn);
    if (power > 0) {
      for (size_t k = 0; k < n; ++k) v[k] = (1 - alpha) * v[k] + alpha * vn / fn * f[k];
      if (++since_negative > 5) {
        dt = std::min(dt * 1.1, dt_max);
        alpha *= 0.99;
      }
    } else {
      since_negative = 0;
      dt *= 0.5;
      alpha = 0.1;
      std::fill(v.begin(), v.end(), Vec3::Zero());
    }
    double vmax = 0.0;
    for (size_t k = 0; k < n; ++k) {
      v[k] += dt * f[k];
      vmax = std::max(vmax, v[k].norm());
    }
    const double h = vmax * dt > max_move ? max_move / vmax : dt;
    for (size_t k = 0; k < n; ++k) s.x_m[k] += h * v[k];
    r = forces(s.x_m);
    if (!std::isfinite(r)) throw NumericalError("quasi-static-finite", s.evaluations, "a force is not finite");
  }
  s.seal_x_m = seal.value_or(std::numeric_limits<double>::quiet_NaN());
  describe(s, repulsion, edges);
  return s;
}

void QuasiStaticPush::describe(QuasiStaticState& s, const WallRepulsion& repulsion,
                               const EdgeWallContact& edges) const {
  const MembraneMesh& mesh = model_.mesh();
  const double tip = funnel_.tip_x_m();
  s.front_x_m = max_x(s.x_m);
  s.rear_x_m = min_x(s.x_m);
  s.upstream_volume_fraction = upstream_volume_m3(mesh, s.x_m, tip, 1e-3 * d_) / model_.volume_m3(s.x_m);
  s.energies = model_.energies(s.x_m);
  Vec3List scratch(s.x_m.size(), Vec3::Zero());
  s.wall_energy_j = repulsion(s.x_m, scratch) + edges(s.x_m, scratch);
  for (const auto& e : mesh.edges) {
    const double l0 = (mesh.rest_vertices_m[e[1]] - mesh.rest_vertices_m[e[0]]).norm();
    s.max_strain = std::max(s.max_strain, std::abs((s.x_m[e[1]] - s.x_m[e[0]]).norm() / l0 - 1.0));
  }
  s.area_change = model_.area_m2(s.x_m) / model_.rest_area_m2() - 1.0;
  s.volume_change = model_.volume_m3(s.x_m) / model_.rest_volume_m3() - 1.0;
}

}  // namespace pcrit
