#pragma once
// Runs a cell-free flow to steady state and measures it.
//
// Steady criterion: the mean flux Q̄ = Σ V_i u_x,i / L (the flux averaged over the period,
// exact for any velocity field) is sampled every few steps and averaged over consecutive
// windows of length W = max(τ, n h / u_est): τ the slowest relaxation time of the set-up
// (viscous T²/(π² ν) or the pressure diffusion L²/(π² D_p), D_p = ρ c² T²/(12 μ)) and
// n h / u_est the time the fastest particle needs to travel n smoothing lengths (u_est the
// set-up's peak-velocity estimate). The flow is
// steady once two consecutive window means agree within tol; the results are the averages
// over the last window. Why the travel time: in the funnel the converging flow rearranges
// the seeding lattice into a disordered packing, and Q̄ follows the packing, not τ: at
// d = 0.15 R0 it is 1.67e-15 m³/s after 2τ on the lattice, falls 17 % while the particles at
// the tip travel ≈ 4 h, then fluctuates by ±3 % (docs/results.md). A straight channel keeps
// its lattice (n = 0 there).
// Section flow rates: Q(x_k) = Σ_i V_i u_x,i G(x_i − x_k), G a normalised 1D Gaussian of width
// σ = h along x: the flux through x = x_k, smoothed over a few h (exact for a uniform Q),
// averaged over the same window.
#include <functional>
#include <string>
#include <vector>

#include "solver/sph/flow_setup.hpp"

namespace pcrit::sph {

struct FlowRunOptions {
  double steady_tol = 0.01;      // relative difference of consecutive window means
  double window_travel_h = 5.0;  // n: the window is at least the time to travel n h at u_est
  int window_blocks = 10;        // sub-blocks of the final window for the standard error
  // > 0: stop after this many windows whatever their agreement (steady = whether the last two
  // agreed): compares runs at equal particle travel, e.g. two pressures in the Stokes regime.
  int fixed_windows = 0;
  long max_steps = 2000000;
  int sample_every = 10;
  int sections = 8;
  bool show_progress = false;    // progress line on stderr (Progress)
  // Called at every sample with (t [s], Q̄ [m³/s], max |v| [m/s]), before the run can stop on
  // an interrupt: `pcrit flow --history` streams its file from here, so the rows of a run that
  // ends in a numerical failure (exit 3) or Ctrl-C are kept.
  std::function<void(double, double, double)> on_sample;
  double ramp_fraction = 0.2;  // body-force ramp length as a fraction of τ (smooth, (1 − cos)/2)
};

struct FlowResult {
  bool steady = false;
  long steps = 0;
  double time_s = 0;
  double flow_rate_m3_per_s = 0;          // mean flux Q̄, averaged over the final window
  double flow_rate_sem_m3_per_s = 0;      // its standard error (spread of the window's sub-block means)
  double flow_rate_fluctuation = 0;       // r.m.s. of Q̄(t) about the mean over the window, relative
  double window_s = 0;                    // length of the final window
  int windows = 0;                        // windows run (the last two agreed when steady)
  std::vector<double> section_x_m, section_flow_rates_m3_per_s;
  double max_velocity_m_per_s = 0;        // largest particle speed, averaged over the final window
  double peak_speed_m_per_s = 0;          // largest particle speed seen at any sample of the run
  double reynolds = 0;                    // ρ_scaled u_max T / μ (the simulated Re)
  double reynolds_physical = 0;           // ρ u_max T / μ
  double mach = 0;                        // u_max / c
  double sound_speed_m_per_s = 0;
  int sound_speed_raises = 0;             // times c was raised because u_max/c exceeded mach_max
  double max_density_deviation = 0;       // max |ρ/ρ0 − 1| over the run (fluid)
  double dt_s = 0;
  std::string dt_limit;
  TimeStepLimits limits{};
  double relaxation_time_s = 0;           // τ
  std::size_t particles = 0, fluid_particles = 0, wall_particles = 0;
  std::size_t interactions_per_step = 0;
  double wall_s = 0, particle_steps_per_s = 0;
};

FlowResult run_steady_flow(FlowSetup& setup, const FlowRunOptions& opt, double mach_max);

// Shepard-normalised SPH interpolation of u_x at a point, from the non-wall particles.
double interpolate_velocity_x(const FluidSolver& solver, const Vec3& point);
// Σ V_i u_x,i / L over non-wall particles.
double mean_flux(const FluidSolver& solver, double length_m);
// Section fluxes at the given x (see above).
std::vector<double> section_fluxes(const FluidSolver& solver, const std::vector<double>& x_m);

}  // namespace pcrit::sph
