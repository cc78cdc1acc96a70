#include "calibration/design.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlopt.hpp>

#include "solver/common/errors.hpp"

namespace pcrit::calib {

void validate_design_options(const DesignOptions& o) {
  if (!(o.healthy_gs_n_per_m > 0.0)) throw InputError("--healthy-gs: must be > 0 N/m");
  if (!(o.stiff_gs_n_per_m > o.healthy_gs_n_per_m))
    throw InputError("--stiff-gs: must exceed --healthy-gs (" + std::to_string(o.healthy_gs_n_per_m) + " N/m)");
  if (!(o.spread_cv >= 0.0 && o.spread_cv < 1.0)) throw InputError("--spread-cv: must be in [0, 1)");
  if (!(o.t_lo_m > 0.0 && o.t_hi_m > o.t_lo_m)) throw InputError("--t-range: needs 0 < lo < hi [µm]");
  if (!(o.w_lo_m > 0.0 && o.w_hi_m > o.w_lo_m)) throw InputError("--w-range: needs 0 < lo < hi [µm]");
  if (!(o.max_dp_pa > 0.0)) throw InputError("--max-dp-pa: must be > 0 Pa");
  if (!(o.dp_resolution_pa >= 0.0)) throw InputError("--dp-resolution-pa: must be ≥ 0 Pa");
  if (o.map_n < 2 || o.map_n > 401) throw InputError("--map-n: must be in [2, 401]");
}

DesignEvaluation evaluate_design(const CriticalPressureModel& model, const DesignOptions& o, double t_m, double w_m) {
  DesignEvaluation e;
  auto dp = [&](double gs) {
    const Prediction p = model.predict({t_m, w_m, gs, o.kappa_j});
    e.censored = e.censored || p.censored;
    return p.dp_c_pa;
  };
  auto spread = [&](double gs) { return 0.5 * std::abs(dp(gs * (1.0 + o.spread_cv)) - dp(gs * (1.0 - o.spread_cv))); };
  e.t_m = t_m;
  e.w_m = w_m;
  e.dp_c_healthy_pa = dp(o.healthy_gs_n_per_m);
  e.dp_c_stiff_pa = dp(o.stiff_gs_n_per_m);
  e.sd_healthy_pa = spread(o.healthy_gs_n_per_m);
  e.sd_stiff_pa = spread(o.stiff_gs_n_per_m);
  e.sd_resolution_pa = o.dp_resolution_pa / std::sqrt(12.0);
  const double noise = std::sqrt(e.sd_healthy_pa * e.sd_healthy_pa + e.sd_stiff_pa * e.sd_stiff_pa +
                                 e.sd_resolution_pa * e.sd_resolution_pa);
  e.separation = noise > 0.0 ? (e.dp_c_stiff_pa - e.dp_c_healthy_pa) / noise : 0.0;
  e.constraint_pa = e.dp_c_stiff_pa + 2.0 * e.sd_stiff_pa - o.max_dp_pa;
  // Censored: the optimisers see a violated constraint (a margin of 10 % of ΔP_max past 0).
  if (e.censored) e.constraint_pa = std::max(e.constraint_pa, 0.0) + 0.1 * o.max_dp_pa;
  return e;
}

namespace {
struct Ctx {
  const CriticalPressureModel* model;
  const DesignOptions* o;
  int evaluations = 0;
};
// Coordinates in µm: the optimiser's tolerances are then in a sensible unit.
double penalised(const std::vector<double>& x, std::vector<double>&, void* data) {
  auto* c = static_cast<Ctx*>(data);
  ++c->evaluations;
  const DesignEvaluation e = evaluate_design(*c->model, *c->o, x[0] * 1e-6, x[1] * 1e-6);
  return -e.separation + (e.constraint_pa > 0.0 ? 10.0 * (1.0 + e.constraint_pa / c->o->max_dp_pa) : 0.0);
}
double negative_separation(const std::vector<double>& x, std::vector<double>&, void* data) {
  auto* c = static_cast<Ctx*>(data);
  ++c->evaluations;
  return -evaluate_design(*c->model, *c->o, x[0] * 1e-6, x[1] * 1e-6).separation;
}
double constraint(const std::vector<double>& x, std::vector<double>&, void* data) {
  auto* c = static_cast<Ctx*>(data);
  return evaluate_design(*c->model, *c->o, x[0] * 1e-6, x[1] * 1e-6).constraint_pa / c->o->max_dp_pa;
}
}  // namespace

DesignResult optimise_design(const CriticalPressureModel& model, const DesignOptions& o) {
  validate_design_options(o);
  Ctx ctx{&model, &o};
  const std::vector<double> lo = {o.t_lo_m * 1e6, o.w_lo_m * 1e6}, hi = {o.t_hi_m * 1e6, o.w_hi_m * 1e6};
  std::vector<double> x = {0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1])};
  double f = 0.0;

  nlopt::opt global(nlopt::GN_DIRECT_L, 2);
  global.set_lower_bounds(lo);
  global.set_upper_bounds(hi);
  global.set_min_objective(penalised, &ctx);
  global.set_maxeval(600);
  try {
    global.optimize(x, f);
  } catch (const nlopt::roundoff_limited&) {
  }

  nlopt::opt local(nlopt::LN_COBYLA, 2);
  local.set_lower_bounds(lo);
  local.set_upper_bounds(hi);
  local.set_min_objective(negative_separation, &ctx);
  local.add_inequality_constraint(constraint, &ctx, 1e-10);
  local.set_xtol_abs(1e-7);
  local.set_maxeval(2000);
  local.set_initial_step(std::vector<double>{0.01 * (hi[0] - lo[0]), 0.01 * (hi[1] - lo[1])});
  std::vector<double> xl = x;
  try {
    local.optimize(xl, f);
  } catch (const nlopt::roundoff_limited&) {
  }

  DesignResult r;
  for (double t : {o.t_lo_m, o.t_hi_m})
    for (double w : {o.w_lo_m, o.w_hi_m})
      for (double g : {o.healthy_gs_n_per_m * (1 - o.spread_cv), o.stiff_gs_n_per_m * (1 + o.spread_cv)}) {
        const Prediction p = model.predict({t, w, g, o.kappa_j});
        if (p.has_note()) {
          char buf[120];
          std::snprintf(buf, sizeof buf, "at T = %.3g µm, w = %.3g µm, G_s = %.3g N/m: ", t * 1e6, w * 1e6, g);
          r.warnings.push_back(buf + p.note);
        }
      }
  const DesignEvaluation eg = evaluate_design(model, o, x[0] * 1e-6, x[1] * 1e-6);
  DesignEvaluation el = evaluate_design(model, o, xl[0] * 1e-6, xl[1] * 1e-6);
  if (!el.feasible() && eg.feasible()) {
    // COBYLA may end just past the edge of the feasible set, e.g. of a censored region, where the
    // constraint jumps: bisect back along the segment to the (feasible) global result.
    double a = 0.0, b = 1.0;
    for (int n = 0; n < 40; ++n) {
      const double m = 0.5 * (a + b);
      const DesignEvaluation e =
          evaluate_design(model, o, (x[0] + m * (xl[0] - x[0])) * 1e-6, (x[1] + m * (xl[1] - x[1])) * 1e-6);
      ++ctx.evaluations;
      (e.feasible() ? a : b) = m;
    }
    el = evaluate_design(model, o, (x[0] + a * (xl[0] - x[0])) * 1e-6, (x[1] + a * (xl[1] - x[1])) * 1e-6);
  }
  // Keep the local result unless it lost feasibility or separation.
  r.optimum = (el.feasible() && (!eg.feasible() || el.separation >= eg.separation)) ? el : eg;
  r.found_feasible = r.optimum.feasible();
  // The corners above can all lie inside while the optimum does not: a gap between the tables of a
  // SurrogateSet (w 2.0–2.4 µm for the shipped SPH tables), where the answer is the nearest table's
  // edge, clamped. A flat clamped plateau can then be what the optimiser climbs onto.
  // One warning for the optimum, naming each population the model clamps there.
  std::string outside_gs, outside_notes;
  for (double g : {o.healthy_gs_n_per_m, o.stiff_gs_n_per_m}) {
    const Prediction p = model.predict({r.optimum.t_m, r.optimum.w_m, g, o.kappa_j});
    if (p.outside_distance > 0.0) {
      char buf[32];
      std::snprintf(buf, sizeof buf, "%s%.3g", outside_gs.empty() ? "" : ", ", g);
      outside_gs += buf;
      if (outside_notes.find(p.note) == std::string::npos) outside_notes += (outside_notes.empty() ? "" : "; ") + p.note;
    }
  }
  if (!outside_gs.empty()) {
    char buf[200];
    std::snprintf(buf, sizeof buf,
                  "the optimum T = %.3g µm, w = %.3g µm lies outside the model's domain (G_s = %s N/m), so its "
                  "ΔP_c there is clamped, not computed; narrow the box to where the model answers: ",
                  r.optimum.t_m * 1e6, r.optimum.w_m * 1e6, outside_gs.c_str());
    r.warnings.push_back(buf + outside_notes);
  }
  // Within 1e-3 of the smaller span of a bound; the model's edge where 1e-2 beyond lies outside it.
  const double near_m = 1e-3 * std::min(o.t_hi_m - o.t_lo_m, o.w_hi_m - o.w_lo_m);
  auto on_bound = [&](const char* name, double dt_m, double dw_m) {
    const Prediction beyond =
        model.predict({r.optimum.t_m + dt_m, r.optimum.w_m + dw_m, o.healthy_gs_n_per_m, o.kappa_j});
    r.on_bounds.push_back(std::string(name) + " bound" +
                          (beyond.outside_distance > 0.0 ? ", which is the model's edge" : ""));
  };
  if (r.optimum.t_m - o.t_lo_m <= near_m) on_bound("--t-range low", -10 * near_m, 0);
  if (o.t_hi_m - r.optimum.t_m <= near_m) on_bound("--t-range high", 10 * near_m, 0);
  if (r.optimum.w_m - o.w_lo_m <= near_m) on_bound("--w-range low", 0, -10 * near_m);
  if (o.w_hi_m - r.optimum.w_m <= near_m) on_bound("--w-range high", 0, 10 * near_m);
  r.evaluations = ctx.evaluations;
  for (int i = 0; i < o.map_n; ++i)
    for (int j = 0; j < o.map_n; ++j) {
      const double t = o.t_lo_m + (o.t_hi_m - o.t_lo_m) * i / (o.map_n - 1);
      const double w = o.w_lo_m + (o.w_hi_m - o.w_lo_m) * j / (o.map_n - 1);
      r.map.push_back(evaluate_design(model, o, t, w));
    }
  return r;
}

}  // namespace pcrit::calib
