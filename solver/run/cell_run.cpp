#include "solver/run/cell_run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>

#include "solver/common/errors.hpp"
#include "solver/common/interrupt.hpp"
#include "solver/coupling/crossing_tracker.hpp"
#include "solver/coupling/membrane_substepper.hpp"
#include "solver/run/outcome_detector.hpp"
#include "solver/run/progress.hpp"

namespace pcrit {

nlohmann::json RunOptions::to_json() const {
  nlohmann::json j = {{"t_max_s", t_max_s},
          {"ramp_over_tau", ramp_over_tau},
          {"ramp_fluid_wall_spring", ramp_fluid_wall_spring},
          {"block_window_over_tau", block_window_over_tau},
          {"block_displacement_over_r0", block_displacement_over_r0},
          {"block_rule", to_string(block_rule)},
          {"block_noise_z", block_noise_z},
          {"block_probe_m", block_probe_m},
          {"sample_interval_over_tau", sample_interval_over_tau},
          {"substep_safety", substep_safety},
          {"substep_refresh_steps", substep_refresh_steps},
          {"guards",
           {{"wall_tolerance_over_d", guards.wall_tolerance_over_d},
            {"max_edge_ratio", guards.max_edge_ratio},
            {"max_area_error", guards.max_area_error},
            {"max_volume_error", guards.max_volume_error},
            {"max_mach", guards.max_mach}}},
          {"coupling",
           {{"clearance_over_d", coupling.clearance_over_d},
            {"cell_offset_y_m", coupling.cell_offset_y_m},
            {"wall_range_over_d", coupling.wall.range_over_d},
            {"membrane_wall_contact", to_string(coupling.membrane_wall_contact)},
            {"max_range_m", coupling.wall.max_range_m},
            {"wall_stiffness_over_ks", coupling.wall.stiffness_over_ks},
            {"wall_stiffness_over_load", coupling.wall.stiffness_over_load},
            {"fluid_wall_range_over_d", coupling.fluid_wall_range_over_d},
            {"fluid_wall_stiffness_over_load", coupling.fluid_wall_stiffness_over_load},
            {"barrier_range_over_d", coupling.barrier_range_over_d},
            {"barrier_stiffness_over_load", coupling.barrier_stiffness_over_load},
            {"fluid_spring_floor_over_gs_r0", coupling.fluid_spring_floor_over_gs_r0},
            {"background_over_dp", coupling.background_over_dp},
            {"membrane_pressure", coupling.membrane_pressure_from_fluid ? "fluid" : "own"},
            {"membrane_background_pressure", coupling.membrane_background_pressure},
            {"cytoplasm_density", coupling.cytoplasm_density_from_volume ? "enclosed-volume" : "continuity"},
            {"velocity_margin", coupling.velocity_margin},
            {"pressure_mach", coupling.pressure_mach}}}};
  // Only when set, so that the runs started at the chamber's centre keep their cache keys.
  if (coupling.cell_start_x_m >= 0) j["coupling"]["cell_start_x_m"] = coupling.cell_start_x_m;
  return j;
}

nlohmann::json RunSummary::to_json() const {
  return {{"outcome", pcrit::to_string(outcome)},
          {"dp_pa", dp_pa},
          {"t_sim_s", t_sim_s},
          {"steps", steps},
          {"wall_s", wall_s},
          {"reynolds", reynolds},
          {"reynolds_physical", reynolds_physical},
          {"mach", mach},
          {"capillary", capillary},
          {"max_velocity_m_per_s", max_velocity_m_per_s},
          {"sound_speed_m_per_s", sound_speed_m_per_s},
          {"density_scale", density_scale},
          {"tau_s", tau_s},
          {"block_window_s", block_window_s},
          {"window_displacement_m", window_displacement_m >= 0 ? nlohmann::json(window_displacement_m) : nlohmann::json(nullptr)},
          {"block_rule", block_rule},
          {"funnel_entry_t_s", funnel_entry_t_s >= 0 ? nlohmann::json(funnel_entry_t_s) : nlohmann::json(nullptr)},
          {"drift_m_per_s", drift_m_per_s >= 0 ? nlohmann::json(drift_m_per_s) : nlohmann::json(nullptr)},
          {"drift_floor_m_per_s", drift_floor_m_per_s >= 0 ? nlohmann::json(drift_floor_m_per_s) : nlohmann::json(nullptr)},
          {"centre_jitter_m", centre_jitter_m >= 0 ? nlohmann::json(centre_jitter_m) : nlohmann::json(nullptr)},
          {"probe_t_s", probe_t_s >= 0 ? nlohmann::json(probe_t_s) : nlohmann::json(nullptr)},
          {"probe_dy_m", probe_dy_m},
          {"dt_s", dt_s},
          {"dt_limit", dt_limit},
          {"membrane_substeps", membrane_substeps},
          {"steps_over_fluid_limit", steps_over_fluid_limit},
          {"implicit_viscosity_iterations", implicit_iterations},
          {"fluid_crossings", fluid_crossings},
          {"fluid_crossing_particles", fluid_crossing_particles},
          {"crossing_checks", crossing_checks},
          {"crossing_check_mismatches", crossing_check_mismatches},
          {"barrier_face_side_disagreements", barrier_face_side_disagreements},
          {"fluid_crossings_deep", fluid_crossings_deep},
          {"max_crossing_depth_m", max_crossing_depth_m},
          {"barrier_range_m", barrier_range_m},
          {"max_area_error", max_area_error},
          {"max_volume_error", max_volume_error},
          {"max_strain", max_strain},
          {"particles", {{"plasma", plasma}, {"cytoplasm", cytoplasm}, {"membrane", membrane}, {"wall", walls}}},
          {"wall_repulsion_range_m", wall_range_m},
          {"wall_repulsion_stiffness_n_per_m", wall_stiffness_n_per_m},
          {"particle_steps_per_s", particle_steps_per_s}};
}

std::string undecided_reason(const RunSummary& s) {
  if (s.outcome != Outcome::Undecided || s.trajectory.empty()) return "";
  const TrajectorySample& last = s.trajectory.back();
  char text[400];
  if (last.x_max_m < s.x_taper_start_m) {
    const double u = last.velocity_m_per_s.x(), gap = s.x_taper_start_m - last.x_max_m;
    if (u > 0)
      std::snprintf(text, sizeof text,
                    "the cell's front is %.2f µm short of the taper, moving at %.3g µm/s: about %.2g s more to reach it",
                    gap / kUm, u / kUm, gap / u);
    else
      std::snprintf(text, sizeof text, "the cell's front is %.2f µm short of the taper and not moving towards it",
                    gap / kUm);
  } else if (s.block_rule == "observation" && s.funnel_entry_t_s >= 0) {
    std::snprintf(text, sizeof text,
                  "the cell's front is %.2f µm into the funnel; it entered the taper at t = %.4g s and is watched for "
                  "%.3g s from then, to t = %.4g s",
                  (last.x_max_m - s.x_taper_start_m) / kUm, s.funnel_entry_t_s, s.block_window_s,
                  s.funnel_entry_t_s + s.block_window_s);
  } else if (s.drift_floor_m_per_s >= 0) {
    std::snprintf(text, sizeof text,
                  "the cell's front is %.2f µm into the funnel; its centre drifts at %.3g µm/s over the last %.3g s window "
                  "(stopped is at most %.3g µm/s, the noise floor from the centre's measured jitter of %.3g nm)",
                  (last.x_max_m - s.x_taper_start_m) / kUm, s.drift_m_per_s / kUm, s.block_window_s,
                  s.drift_floor_m_per_s / kUm, s.centre_jitter_m / kUm * 1e3);
  } else if (s.window_displacement_m >= 0 && s.block_rule != "noise-floor") {
    std::snprintf(text, sizeof text,
                  "the cell's front is %.2f µm into the funnel; its centre moved %.3g µm over the last %.3g s window "
                  "(stopped is at most %.3g µm)",
                  (last.x_max_m - s.x_taper_start_m) / kUm, s.window_displacement_m / kUm, s.block_window_s,
                  s.stop_displacement_m / kUm);
  } else {
    std::snprintf(text, sizeof text,
                  "the cell's front is %.2f µm into the funnel; less than one %.3g s blocked window has passed",
                  (last.x_max_m - s.x_taper_start_m) / kUm, s.block_window_s);
  }
  return text;
}

CellRun::CellRun(const Scene& scene, const RunOptions& options)
    : scene_(scene), opt_(options), sys_(build_cell_in_funnel(scene, options.coupling)) {}

CellRun::CellRun(const CellRun& from, const Scene& scene)
    : scene_(scene), opt_(from.opt_), sys_(std::make_unique<CellInFunnel>(*from.sys_)), warm_(true) {
  set_driving_pressure(*sys_, scene.membrane, opt_.coupling, scene.dp_pa);
}

// Everything run() advances besides the particles, kept so that a run that stopped undecided
// goes on exactly as one longer run would have.
struct CellRun::Clock {
  Clock(const CellInFunnel& sys, const OutcomeCriteria& c)
      : crit(c),
        detector(c),
        wall(sys.repulsion()),
        sub(sys.membrane, wall, sys.mass_kg),
        omega_mem(sub.fastest_frequency_rad_per_s(sys.x_m)),
        tracker(sys.membrane.mesh(), sys.vertex_id, sys.fluid->particles().size()) {
    tracker.reset(sys.x_m, sys.fluid->particles(), sys.funnel.length_m());
  }
  OutcomeCriteria crit;
  OutcomeDetector detector;
  WallRepulsion wall;       // before sub, which holds a reference to it
  MembraneSubstepper sub;
  double omega_mem;          // the membrane's fastest frequency, refreshed every substep_refresh_steps
  CrossingTracker tracker;   // the wrong-side particles at every step
  double fluid_step_m = 0;   // bound on a fluid particle's displacement in the last step
  double t = 0, next_sample = 0, x_start = 0;
  long step = 0;
  RunSummary sum;
  std::map<std::string, long> limit_count;
  double fluid_limit_sum_s = 0;  // Σ over the steps of the fluid's own step limit
  bool undecided = false;  // the last call stopped at its t_max without an outcome
};

CellRun::~CellRun() = default;


namespace {
// Safety repulsion of plasma/cytoplasm from the walls, as an extra force (CouplingOptions).
// `stiffness_factor`: k's ramp factor (see spring_ramp in CellRun::run): lattice points seeded within
// its range of the taper's slanted walls are eased out instead of kicked (at full k from t = 0 the
// peak Re at 3 Pa was 0.55, against 0.06).
void apply_fluid_wall_repulsion(CellInFunnel& sys, double stiffness_factor) {
  WallRepulsionParams w = sys.fluid_wall;
  w.stiffness_n_per_m *= stiffness_factor;
  sph::Particles& p = sys.fluid->particles();
  const std::size_t n = p.size();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    Vec3 f = Vec3::Zero();
    if (p.phase[i] == sph::Phase::Plasma || p.phase[i] == sph::Phase::Cytoplasm)
      f = wall_repulsion_force(sys.funnel, w, p.position(i));
    p.fx_ext[i] = f.x();
    p.fy_ext[i] = f.y();
    p.fz_ext[i] = f.z();
  }
}

// Linear ramp from 0 at t = 0 to 1 at t = ramp (1 throughout when ramp = 0).
double ramp_factor(double t, double ramp) { return ramp > 0 ? std::min(1.0, t / ramp) : 1.0; }

void clear_extra_forces(sph::Particles& p) {
  std::fill(p.fx_ext.begin(), p.fx_ext.end(), 0.0);
  std::fill(p.fy_ext.begin(), p.fy_ext.end(), 0.0);
  std::fill(p.fz_ext.begin(), p.fz_ext.end(), 0.0);
}
}  // namespace

double relaxation_time_s(const Scene& scene, double mu_pa_s) {
  return mu_pa_s * scene.membrane.shape.r0_m / scene.membrane.gs_n_per_m;
}

double block_window_s(const Scene& scene, const RunOptions& opt) {
  return opt.block_window_over_tau *
         relaxation_time_s(scene, std::max(scene.fluid.mu_in_pa_s, scene.fluid.mu_out_pa_s));
}

RunSummary CellRun::run(double t_max_factor, RunObserver* observer, double progress_interval_s) {
  const auto wall0 = std::chrono::steady_clock::now();
  CellInFunnel& sys = *sys_;
  sph::FluidSolver& fluid = *sys.fluid;
  const MembraneModel& model = sys.membrane;
  const std::size_t nv = sys.x_m.size();
  const double r0 = scene_.membrane.shape.r0_m;
  const double tau = relaxation_time_s(scene_, scene_.fluid.mu_out_pa_s);
  const double t_max = opt_.t_max_s * t_max_factor;
  const double ramp = warm_ ? 0.0 : opt_.ramp_over_tau * tau;
  // The fluid–wall spring ramps over the body force's ramp, but never faster than the flow moves
  // a particle one spacing: the seeded points it eases out then move slower than the flow. For a
  // 100 × stiff cell 2 τ is 19 µs, and its G_s-sized spring floor (cell_in_funnel.hpp) kicked
  // them to peak Re 0.20 (0.064 without the floor). Both times scale as τ; for the
  // healthy cell d/u_est > 2 τ only below ≈ 3–5 Pa (4.5 ms at 1.7 Pa), far from the taper.
  // Without the ramp (ramp_fluid_wall_spring false) the spring is at full k from t = 0.
  const double spring_ramp =
      warm_ || !opt_.ramp_fluid_wall_spring ? 0.0 : std::max(ramp, sys.spacing_m / sys.u_estimate_m_per_s);
  const double sample_dt = opt_.sample_interval_over_tau * tau;

  const double L = sys.funnel.length_m();
  const bool resume = clock_ && clock_->undecided;
  if (!resume) {
    // The first funnel tip downstream of the cell's rearmost vertex (tips at x = n L): for a
    // cold start the tip of the taper ahead, for a warm start the taper the cell sits in.
    double x_rear = sys.x_m[0].x();
    for (const auto& q : sys.x_m) x_rear = std::min(x_rear, q.x());
    OutcomeCriteria c;
    c.x_tip_m = L * (std::floor(x_rear / L) + 1.0);
    c.x_taper_start_m = c.x_tip_m - scene_.geometry.l2_m;
    c.window_s = block_window_s(scene_, opt_);
    c.stop_displacement_m = opt_.block_displacement_over_r0 * r0;
    c.rule = opt_.block_rule;
    c.noise_z = opt_.block_noise_z;
    // Blocks of 5 τ: long against the particle-scale jitter, short against the cell's relaxation.
    c.noise_block_samples = std::max(4, static_cast<int>(std::lround(5.0 / opt_.sample_interval_over_tau)));
    c.earliest_block_s = ramp + c.window_s;
    clock_ = std::make_unique<Clock>(sys, c);
    clock_->x_start = sys.centre_m().x();
    RunSummary& s0 = clock_->sum;
    s0.dp_pa = scene_.dp_pa;
    s0.tau_s = tau;
    s0.block_window_s = c.window_s;
    s0.x_taper_start_m = c.x_taper_start_m;
    s0.stop_displacement_m = c.stop_displacement_m;
    s0.block_rule = to_string(c.rule);
    s0.density_scale = scene_.fluid.density_scale;
    s0.sound_speed_m_per_s = fluid.settings().sound_speed_m_per_s;
    s0.plasma = sys.plasma;
    s0.cytoplasm = sys.cytoplasm;
    s0.membrane = nv;
    s0.walls = sys.walls;
    s0.wall_range_m = sys.wall.range_m;
    s0.barrier_range_m = sys.barrier.range_m;
    s0.wall_stiffness_n_per_m = sys.wall.stiffness_n_per_m;
    if (observer) observer->on_start(sys);
  }
  Clock& clock = *clock_;
  const OutcomeCriteria& crit = clock.crit;
  OutcomeDetector& detector = clock.detector;
  MembraneSubstepper& sub = clock.sub;
  double& omega_mem = clock.omega_mem;
  RunSummary& sum = clock.sum;
  std::map<std::string, long>& limit_count = clock.limit_count;
  double &t = clock.t, &next_sample = clock.next_sample;
  long& step = clock.step;
  const long step0 = step;
  const double x_start = clock.x_start;
  clock.undecided = false;  // a guard thrown below leaves nothing to go on from

  Progress progress("simulate ΔP = " + std::to_string(scene_.dp_pa).substr(0, 5) + " Pa", progress_interval_s,
                    progress_interval_s > 0.0);
  Vec3List f_hydro(nv);
  MembraneBarrier barrier(model.mesh(), sys.vertex_id, fluid.particles().size());
  const std::size_t n_moving = fluid.particles().count(sph::kMovingPhases);
  std::vector<std::uint32_t> check_ids;
  bool check_pending = false;
  CrossingTracker& tracker = clock.tracker;
  auto sample = [&]() {
    TrajectorySample s;
    s.t_s = t;
    s.x_min_m = sys.x_m[0].x();
    s.x_max_m = s.x_min_m;
    for (std::size_t v = 0; v < nv; ++v) {
      s.centre_m += sys.x_m[v];
      s.velocity_m_per_s += sys.v_m[v];
      s.x_min_m = std::min(s.x_min_m, sys.x_m[v].x());
      s.x_max_m = std::max(s.x_max_m, sys.x_m[v].x());
    }
    s.centre_m /= static_cast<double>(nv);
    s.velocity_m_per_s /= static_cast<double>(nv);
    s.errors = check_guards(step, opt_.guards, sys.funnel, sys.spacing_m, fluid.particles(), model, sys.x_m, sys.v_m,
                            true);
    s.crossings = find_crossings(model.mesh(), sys.x_m, fluid.particles(), sys.funnel);
    // The tracker judges this state after the next neighbour update: checked against it there.
    check_ids.clear();
    for (const Crossing& c : s.crossings) check_ids.push_back(c.id);
    std::sort(check_ids.begin(), check_ids.end());
    check_pending = true;
    sum.max_area_error = std::max(sum.max_area_error, std::abs(s.errors.area_error));
    sum.max_volume_error = std::max(sum.max_volume_error, std::abs(s.errors.volume_error));
    sum.max_strain = std::max(sum.max_strain, s.errors.max_strain);
    std::size_t deep = 0;
    for (const Crossing& c : s.crossings) {
      sum.max_crossing_depth_m = std::max(sum.max_crossing_depth_m, c.depth_m);
      deep += c.depth_m > sys.barrier.range_m;
    }
    sum.fluid_crossings_deep = std::max(sum.fluid_crossings_deep, deep);
    sum.trajectory.push_back(s);
    if (observer) observer->on_sample(s, sys, step);
    const Outcome o = detector.record(t, s.centre_m.x(), s.x_min_m, s.x_max_m);
    const double along = (s.centre_m.x() - x_start) / (crit.x_tip_m + r0 - x_start);
    char status[160];
    std::snprintf(status, sizeof status, "t = %.4f s, x_c = %.2f µm, u_c = %.1f µm/s, area %+.1f %%, max strain %.2f", t,
                  s.centre_m.x() / kUm, s.velocity_m_per_s.x() / kUm, 100.0 * s.errors.area_error, s.errors.max_strain);
    progress.update(std::max(t / t_max, along), status);
    return o;
  };

  Outcome outcome = Outcome::Undecided;
  while (true) {
    if (t >= next_sample) {
      throw_if_interrupted();
      outcome = sample();
      next_sample += sample_dt;
      if (outcome == Outcome::Blocked && opt_.block_probe_m > 0 && sum.probe_t_s < 0) {
        // The probe (RunOptions::block_probe_m): shift the resting cell away from the midline and
        // judge it again over a fresh window.
        sum.probe_dy_m = sum.trajectory.back().centre_m.y() >= 0 ? opt_.block_probe_m : -opt_.block_probe_m;
        sum.probe_t_s = t;
        shift_cell(sys, Vec3(0, sum.probe_dy_m, 0));
        tracker.reset(sys.x_m, fluid.particles(), L);
        check_pending = false;
        OutcomeCriteria again = crit;
        again.earliest_block_s = t + crit.window_s;
        detector = OutcomeDetector(again);
        outcome = Outcome::Undecided;
      }
      if (outcome != Outcome::Undecided || t >= t_max) break;
    }
    fluid.set_body_force_factor(ramp_factor(t, ramp));
    // (1)–(4) fluid rates on every particle, membrane particles included.
    fluid.update_neighbours();
    // Crossings at every step, exact (crossing_tracker.hpp); at a sample also by the
    // winding number of every particle, and any difference is counted and the tracker set right.
    sum.fluid_crossings = std::max(sum.fluid_crossings, tracker.update(sys.x_m, fluid, clock.fluid_step_m));
    if (check_pending) {
      ++sum.crossing_checks;
      if (tracker.wrong_ids() != check_ids) {
        ++sum.crossing_check_mismatches;
        tracker.reset(sys.x_m, fluid.particles(), L);
      }
      check_pending = false;
    }
    fluid.equation_of_state();
    fluid.extrapolate_walls();
    if (sys.fluid_wall.range_m > 0)
      apply_fluid_wall_repulsion(sys, ramp_factor(t, spring_ramp));
    else
      clear_extra_forces(fluid.particles());
    barrier.apply(sys.barrier, sys.x_m, fluid);
    fluid.compute_rates();
    const sph::TimeStepLimits lim = fluid.time_step_limits();
    if (opt_.substep_refresh_steps > 0 && step > 0 && step % opt_.substep_refresh_steps == 0)
      omega_mem = sub.fastest_frequency_rad_per_s(sys.x_m);
    // The membrane's fast modes are sub-stepped under a held hydrodynamic force, which bounds
    // the fluid step too (MembraneSubstepper::outer_step_limit_s).
    const double dt_resonance = MembraneSubstepper::outer_step_limit_s(omega_mem);
    const double dt = std::min(lim.dt_s(), dt_resonance);
    clock.fluid_limit_sum_s += lim.dt_s();
    ++limit_count[dt < lim.dt_s() ? "membrane_resonance" : lim.limiting()];
    sum.dt_s = dt;
    // Membrane: hydrodynamic force held, elastic + wall forces sub-stepped.
    sph::Particles& p = fluid.particles();
    for (std::size_t v = 0; v < nv; ++v) {
      const std::size_t i = p.index_of_id[sys.vertex_id[v]];
      f_hydro[v] = sys.mass_kg[v] * Vec3(p.ax[i], p.ay[i], p.az[i]);
    }
    const double dt_mem = MembraneSubstepper::substep_s(omega_mem, opt_.substep_safety);
    const int n_sub = std::max(1, static_cast<int>(std::ceil(dt / dt_mem)));
    sum.membrane_substeps = std::max(sum.membrane_substeps, n_sub);
    sub.advance(sys.x_m, sys.v_m, f_hydro, dt, n_sub);
    // (5) the fluid phases; then the membrane particles take the sub-stepped state. With the
    // cell's viscous term implicit, the solve starts from the sub-stepped membrane velocity and
    // its change moves the vertices by dt Δv (Lie splitting: elastic and pressure forces, then viscous).
    const bool implicit_membrane = sph::in_mask(sph::Phase::Membrane, fluid.settings().implicit_viscosity);
    if (implicit_membrane)
      for (std::size_t v = 0; v < nv; ++v) {
        const std::size_t i = p.index_of_id[sys.vertex_id[v]];
        p.vx[i] = sys.v_m[v].x(), p.vy[i] = sys.v_m[v].y(), p.vz[i] = sys.v_m[v].z();
      }
    fluid.integrate(dt, sph::kFluidPhases);
    if (opt_.coupling.cytoplasm_density_from_volume) hold_cytoplasm_to_enclosed_volume(sys, std::min(1.0, dt / tau));
    sum.implicit_iterations = std::max(sum.implicit_iterations, fluid.implicit_solve().iterations);
    for (std::size_t v = 0; v < nv; ++v) {
      const std::size_t i = p.index_of_id[sys.vertex_id[v]];
      if (implicit_membrane) {
        const Vec3 v_new(p.vx[i], p.vy[i], p.vz[i]);
        sys.x_m[v] += dt * (v_new - sys.v_m[v]);
        sys.v_m[v] = v_new;
      }
      p.x[i] = fluid.domain().wrap(0, sys.x_m[v].x());
      p.y[i] = sys.x_m[v].y();
      p.z[i] = sys.x_m[v].z();
      p.vx[i] = sys.v_m[v].x();
      p.vy[i] = sys.v_m[v].y();
      p.vz[i] = sys.v_m[v].z();
    }
    t += dt;
    ++step;
    const double u = fluid.max_speed_m_per_s();
    clock.fluid_step_m = 1.01 * dt * u;  // symplectic Euler: each particle moved dt · v_end
    sum.max_velocity_m_per_s = std::max(sum.max_velocity_m_per_s, u);
    check_mach(step, opt_.guards, sys.funnel, p, u, sum.sound_speed_m_per_s);
  }
  clock.undecided = outcome == Outcome::Undecided;
  sum.outcome = outcome;
  sum.fluid_crossing_particles = tracker.ever();
  sum.barrier_face_side_disagreements += barrier.face_side_disagreements();
  sum.t_sim_s = t;
  sum.steps = step;
  sum.window_displacement_m = detector.window_displacement_m();
  sum.drift_m_per_s = detector.drift_m_per_s();
  sum.drift_floor_m_per_s = detector.drift_floor_m_per_s();
  sum.centre_jitter_m = detector.noise_m();
  sum.funnel_entry_t_s = detector.funnel_entry_t_s();
  if (t > 0) sum.steps_over_fluid_limit = clock.fluid_limit_sum_s / t;
  long best = -1;
  for (const auto& [name, count] : limit_count)
    if (count > best) {
      best = count;
      sum.dt_limit = name;
    }
  const double rho_num = fluid.settings().rho0_kg_per_m3;
  const double T = scene_.geometry.t_m, mu = scene_.fluid.mu_out_pa_s;
  sum.reynolds = rho_num * sum.max_velocity_m_per_s * T / mu;
  sum.reynolds_physical = scene_.fluid.rho_kg_per_m3 * sum.max_velocity_m_per_s * T / mu;
  sum.mach = sum.max_velocity_m_per_s / sum.sound_speed_m_per_s;
  sum.capillary = mu * sum.max_velocity_m_per_s / scene_.membrane.gs_n_per_m;
  sum.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  sum.particle_steps_per_s = sum.wall_s > 0 ? n_moving * static_cast<double>(step - step0) / sum.wall_s : 0;
  progress.finish(std::string(pcrit::to_string(outcome)) + " at t = " + std::to_string(t) + " s");
  if (observer) observer->on_finish(sum, sys);
  return sum;
}

}  // namespace pcrit
