#include "solver/sph/flow_runner.hpp"

#include <omp.h>

#include <chrono>
#include <cmath>

#include "solver/common/errors.hpp"
#include "solver/common/interrupt.hpp"
#include "solver/run/progress.hpp"

namespace pcrit::sph {

double mean_flux(const FluidSolver& s, double L) {
  const auto& p = s.particles();
  double q = 0;  // serial sum: same order on every run
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.phase[i] != Phase::Wall) q += p.mass_kg[i] / p.rho_kg_per_m3[i] * p.vx[i];
  return q / L;
}

std::vector<double> section_fluxes(const FluidSolver& s, const std::vector<double>& xs) {
  const auto& p = s.particles();
  const GaussianSmoother w{s.settings().h_m};
  std::vector<double> q(xs.size(), 0.0);
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < xs.size(); ++k)
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.phase[i] != Phase::Wall)
        q[k] += p.mass_kg[i] / p.rho_kg_per_m3[i] * p.vx[i] * w.value(s.domain().min_image(0, p.x[i] - xs[k]));
  return q;
}

double interpolate_velocity_x(const FluidSolver& s, const Vec3& r) {
  const auto& p = s.particles();
  const auto& W = s.kernel();
  double num = 0, den = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.phase[i] == Phase::Wall) continue;
    const double dx = s.domain().min_image(0, r.x() - p.x[i]);
    const double dy = s.domain().min_image(1, r.y() - p.y[i]);
    const double dz = s.domain().min_image(2, r.z() - p.z[i]);
    const double w = W.value(std::sqrt(dx * dx + dy * dy + dz * dz)) * p.mass_kg[i] / p.rho_kg_per_m3[i];
    num += w * p.vx[i];
    den += w;
  }
  return den > 0 ? num / den : 0.0;
}

FlowResult run_steady_flow(FlowSetup& setup, const FlowRunOptions& opt, double mach_max) {
  FluidSolver& s = *setup.solver;
  const auto& p = s.particles();
  const double rho0 = s.settings().rho0_kg_per_m3, mu = setup.mu_pa_s;
  const double T = setup.thickness_m, L = setup.length_m;
  const double nu = mu / rho0;
  auto relaxation_time = [&] {
    const double c = s.settings().sound_speed_m_per_s;
    const double dp_diff = rho0 * c * c * T * T / (12.0 * mu);
    return std::max(T * T / (M_PI * M_PI * nu), L * L / (M_PI * M_PI * dp_diff));
  };
  FlowResult r;
  r.particles = p.size();
  r.wall_particles = p.count(phase_bit(Phase::Wall));
  r.fluid_particles = r.particles - r.wall_particles;
  std::vector<double> xs(opt.sections);
  for (int k = 0; k < opt.sections; ++k) xs[k] = (k + 0.5) * L / opt.sections;
  r.section_x_m = xs;
  r.section_flow_rates_m3_per_s.assign(opt.sections, 0.0);

  double tau = relaxation_time();
  double t = 0;
  const double ramp_end = opt.ramp_fraction * tau;
  // The current averaging window: [w_start, w_start + w_len).
  struct Window {
    double start = -1, len = 0;
    long n = 0;
    double q = 0, q2 = 0, umax = 0;
    std::vector<double> sections, block_q;
    std::vector<long> block_n;
    double mean() const { return n > 0 ? q / n : 0.0; }
  };
  // Window length from the set-up's peak-velocity estimate, not the measured u_max: it scales
  // exactly with ΔP in the Stokes regime (equal windows cover equal particle travel) and single-
  // particle velocity spikes do not shorten it.
  const double u_window = setup.u_estimate_m_per_s;
  auto open_window = [&](Window& w) {
    w = Window{};
    w.start = t;
    const double travel = u_window > 0 ? opt.window_travel_h * s.settings().h_m / u_window : 0.0;
    w.len = std::max(tau, travel);
    w.sections.assign(opt.sections, 0.0);
    w.block_q.assign(std::max(1, opt.window_blocks), 0.0);
    w.block_n.assign(w.block_q.size(), 0);
  };
  Window cur, done;
  double prev_mean = 0;
  bool have_prev = false;
  Progress progress("flow ΔP = " + std::to_string(setup.dp_pa).substr(0, 5) + " Pa", 10.0, opt.show_progress);
  const auto t0 = std::chrono::steady_clock::now();
  long step = 0;
  for (; step < opt.max_steps; ++step) {
    s.set_body_force_factor(t >= ramp_end || ramp_end <= 0 ? 1.0 : 0.5 * (1.0 - std::cos(M_PI * t / ramp_end)));
    s.update_neighbours();
    s.equation_of_state();
    s.extrapolate_walls();
    s.compute_rates();
    const TimeStepLimits lim = s.time_step_limits();
    const double dt = lim.dt_s();
    if (!std::isfinite(dt) || dt <= 0) throw NumericalError("time step", step, "dt = " + std::to_string(dt));
    s.integrate(dt, kFluidPhases);
    t += dt;
    r.limits = lim;
    if ((step + 1) % opt.sample_every != 0) continue;
    const double umax = s.max_speed_m_per_s();
    if (!std::isfinite(umax)) throw NumericalError("velocity finite", step, "max |v| is not finite");
    double drho = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.phase[i] != Phase::Wall) drho = std::max(drho, std::abs(p.rho_kg_per_m3[i] / rho0 - 1.0));
    r.max_density_deviation = std::max(r.max_density_deviation, drho);
    if (drho > 0.2) throw NumericalError("density deviation", step, "max |rho/rho0 - 1| = " + std::to_string(drho) + " > 0.2");
    // The sound speed follows the measured peak velocity (Ma ≤ mach_max), never falls.
    if (umax > mach_max * s.settings().sound_speed_m_per_s) {
      s.set_sound_speed(1.25 * umax / mach_max);
      ++r.sound_speed_raises;
      tau = relaxation_time();
    }
    const double q = mean_flux(s, L);
    if (opt.on_sample) opt.on_sample(t, q, umax);
    r.peak_speed_m_per_s = std::max(r.peak_speed_m_per_s, umax);
    throw_if_interrupted();
    if (cur.start >= 0) {  // at least two windows; the fraction restarts with each new one
      char status[96];
      std::snprintf(status, sizeof status, "t = %.3g s, Q = %.4g m³/s, window %d", t, q, r.windows + 1);
      progress.update(std::min(0.99, (t - cur.start) / cur.len / (have_prev ? 1.0 : 2.0)), status);
    }
    if (t < ramp_end) continue;
    if (cur.start < 0) open_window(cur);
    const auto sec = section_fluxes(s, xs);
    for (int k = 0; k < opt.sections; ++k) cur.sections[k] += sec[k];
    cur.q += q, cur.q2 += q * q, cur.umax += umax, ++cur.n;
    const std::size_t b = std::min(cur.block_q.size() - 1,
                                   static_cast<std::size_t>((t - cur.start) / cur.len * cur.block_q.size()));
    cur.block_q[b] += q, ++cur.block_n[b];
    if (t < cur.start + cur.len) continue;
    ++r.windows;
    const double m = cur.mean();
    done = cur;
    // A still fluid (ΔP = 0) agrees too: |0 − 0| ≤ tol · 0.
    const bool agree = have_prev && std::abs(m - prev_mean) <= opt.steady_tol * std::abs(m);
    if (agree && (opt.fixed_windows == 0 || r.windows >= opt.fixed_windows)) {
      r.steady = true;
      ++step;
      break;
    }
    prev_mean = m, have_prev = true;
    if (opt.fixed_windows > 0 && r.windows >= opt.fixed_windows) {
      ++step;
      break;
    }
    open_window(cur);
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  progress.finish(r.steady ? "steady" : "NOT steady");
  if (!r.steady && cur.n > 0) done = cur;  // not steady: the last (partial) window
  if (done.n == 0) {  // no sample after the ramp: report the last state
    r.section_flow_rates_m3_per_s = section_fluxes(s, xs);
    r.flow_rate_m3_per_s = mean_flux(s, L);
    r.max_velocity_m_per_s = s.max_speed_m_per_s();
  } else {
    const double n = static_cast<double>(done.n), mean = done.mean();
    for (int k = 0; k < opt.sections; ++k) r.section_flow_rates_m3_per_s[k] = done.sections[k] / n;
    r.flow_rate_m3_per_s = mean;
    r.max_velocity_m_per_s = done.umax / n;
    r.flow_rate_fluctuation = mean != 0 ? std::sqrt(std::max(0.0, done.q2 / n - mean * mean)) / std::abs(mean) : 0.0;
    r.window_s = done.len;
    // Standard error from the sub-block means (blocks of a window are nearly independent
    // once a block is longer than the correlation time of the fluctuations).
    double sb = 0, sb2 = 0;
    int nb = 0;
    for (std::size_t k = 0; k < done.block_q.size(); ++k)
      if (done.block_n[k] > 0) {
        const double bm = done.block_q[k] / done.block_n[k];
        sb += bm, sb2 += bm * bm, ++nb;
      }
    if (nb > 1) {
      const double bmean = sb / nb;
      r.flow_rate_sem_m3_per_s = std::sqrt(std::max(0.0, (sb2 / nb - bmean * bmean) * nb / (nb - 1)) / nb);
    }
  }
  r.steps = step;
  r.time_s = t;
  r.relaxation_time_s = tau;
  r.sound_speed_m_per_s = s.settings().sound_speed_m_per_s;
  r.mach = r.max_velocity_m_per_s / r.sound_speed_m_per_s;
  r.reynolds = rho0 * r.max_velocity_m_per_s * T / mu;
  r.reynolds_physical = setup.rho_physical_kg_per_m3 * r.max_velocity_m_per_s * T / mu;
  r.dt_s = r.limits.dt_s();
  r.dt_limit = r.limits.limiting();
  r.interactions_per_step = s.interactions_per_step();
  r.wall_s = wall;
  r.particle_steps_per_s = wall > 0 ? static_cast<double>(r.particles) * step / wall : 0.0;
  return r;
}

}  // namespace pcrit::sph
