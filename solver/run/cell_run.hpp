#pragma once
// One forward run of the paper's model: the cell in the funnel driven by ΔP until it passes,
// blocks, or t_max (docs/model.md, "The coupled run"), with stability guards and membrane sub-steps.
// Time scales are in units of τ = μ_out R0 / G_s, the membrane's viscous relaxation time,
// so they follow the cell when G_s changes; the blocked window in units of the slower
// τ_cell = max(μ_in, μ_out) R0 / G_s (block_window_s).
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "solver/coupling/cell_in_funnel.hpp"
#include "solver/coupling/crossing_counter.hpp"
#include "solver/critical/outcome.hpp"
#include "solver/run/outcome_detector.hpp"
#include "solver/run/stability_guards.hpp"
#include "solver/scene/scene.hpp"

namespace pcrit {

struct RunOptions {
  double t_max_s = 0.4;                      // simulated time limit (then "undecided")
  double ramp_over_tau = 2.0;                // body force ramps linearly from 0 over this time
  bool ramp_fluid_wall_spring = true;        // the fluid–wall spring ramps too (cell_run.cpp); false: full k at t = 0
  double block_window_over_tau = 100.0;      // "stopped" is judged over this window [τ_cell] (why 100: block_window_s)
  double block_displacement_over_r0 = 0.01;  // centre displacement over the window below this → stopped
  // How "stopped" is judged (outcome_detector.hpp): a fixed displacement, or (noise floor) a drift within
  // block_noise_z standard errors of zero, from the jitter the run measures (docs/model.md §6, "Outcome").
  BlockRule block_rule = BlockRule::Displacement;
  double block_noise_z = 3.0;
  // Probe of the rest state (0: off). When the cell first comes to rest in the funnel it is moved
  // sideways by this much, away from the midline (the side its centre already leans to), and
  // judged again over a new window: blocked only if it comes to rest again. Near the threshold a
  // cell can rest in the neck for 0.2 s and then go through after a slow sideways drift
  // (docs/results.md), so a verdict after one quiet window may be a wait.
  double block_probe_m = 0.0;
  double sample_interval_over_tau = 0.25;    // trajectory sampling and outcome checks
  double substep_safety = 0.5;               // membrane sub-step = safety · 2/ω_max
  int substep_refresh_steps = 500;           // re-estimate ω_max this often
  GuardLimits guards;
  CouplingOptions coupling;

  nlohmann::json to_json() const;  // everything here, for cache keys and summaries
};

// τ = μ R0 / G_s [s]: the membrane's viscous relaxation time in a fluid of viscosity μ. The unit of
// a run's time scales: μ_out for the ramp and the sampling, max(μ_in, μ_out) for the blocked window.
double relaxation_time_s(const Scene& scene, double mu_pa_s);

// Window over which a cell that has stopped is judged blocked: block_window_over_tau ·
// max(μ_in, μ_out) R0/G_s. A neck creeps at the pace of the cytoplasm that flows through it, so a
// cytoplasm more viscous than the plasma needs a window as much longer. With the window in units of
// μ_out alone, a cell with μ_in = 5 μ_out at 9 Pa (d = 0.3 R0, the paper's pore) was called blocked
// at 0.326 s while still creeping into the tip; under a 5 × window it crept 1.9 µm further and came
// to rest where the μ_in = μ_out cell blocks. A 20 τ_cell window is too short: near the
// threshold a cell pauses or creeps at 1–6 µm/s in the neck for 0.05–0.13 s and then goes through
// (d = 0.3 R0, μ_in = μ_out: 7.49 and 8.24 Pa blocked under 20 τ, passed under 100 τ; 6.0, 7.1 Pa blocked
// under 100 and 300 τ alike, docs/results.md), so the default is 100 τ_cell.
double block_window_s(const Scene& scene, const RunOptions& opt);

struct TrajectorySample {
  double t_s = 0;
  Vec3 centre_m = Vec3::Zero();
  Vec3 velocity_m_per_s = Vec3::Zero();
  double x_min_m = 0, x_max_m = 0;
  MembraneErrors errors;
  std::vector<Crossing> crossings;  // fluid particles on the wrong side of the membrane
};

struct RunSummary {
  Outcome outcome = Outcome::Undecided;
  double dp_pa = 0, t_sim_s = 0, wall_s = 0;
  long steps = 0;
  double reynolds = 0, reynolds_physical = 0, mach = 0, capillary = 0;  // at the peak fluid velocity
  double max_velocity_m_per_s = 0, sound_speed_m_per_s = 0, density_scale = 1, tau_s = 0;
  double block_window_s = 0;  // the window of the blocked criterion (block_window_s())
  double x_taper_start_m = 0;               // where the funnel the outcome is judged in begins
  double stop_displacement_m = 0;           // at most this over the window is stopped (displacement rule)
  std::string block_rule;                   // to_string(BlockRule)
  // Noise-floor rule, at the last sample (< 0: none yet): the centre's drift over the window, the
  // drift that counts as zero, and the centre's measured jitter σ_x (OutcomeDetector).
  double drift_m_per_s = -1, drift_floor_m_per_s = -1, centre_jitter_m = -1;
  double window_displacement_m = -1;        // the centre's displacement over the last window (< 0: none yet)
  double funnel_entry_t_s = -1;             // when the cell's front first entered the taper (< 0: not yet)
  double probe_t_s = -1;      // when the rest-state probe moved the cell (< 0: it did not)
  double probe_dy_m = 0;      // the probe's sideways shift (signed)
  double dt_s = 0;           // last fluid step
  std::string dt_limit;      // criterion that set it most often
  int membrane_substeps = 0; // largest number of sub-steps per fluid step
  // Steps taken over the steps the fluid's own limits would have needed for the same time: above 1
  // where the membrane's fastest mode held dt (MembraneSubstepper::outer_step_limit_s).
  double steps_over_fluid_limit = 1;
  int implicit_iterations = 0;  // most conjugate-gradient iterations of the cell's implicit viscous step
  // Wrong-side fluid particles (cytoplasm outside, plasma inside): the largest count at any fluid
  // step, and how many particles were on the wrong side at any step (crossing_tracker.hpp).
  std::size_t fluid_crossings = 0;
  std::size_t fluid_crossing_particles = 0;
  // Samples at which the per-step count was checked against the winding number of every
  // particle, and at how many it differed (then the winding number is taken; expected 0).
  long crossing_checks = 0, crossing_check_mismatches = 0;
  // Particle-steps at which the fluid–membrane barrier's side (the pseudonormal's) differed from
  // the closest face's normal, the side a face-normal barrier would take (membrane_barrier.hpp).
  long barrier_face_side_disagreements = 0;
  // Of them, the largest count at any sample deeper past the membrane than the fluid–membrane
  // barrier's range, where nothing pushes them back (docs/model.md); and the deepest at any sample.
  std::size_t fluid_crossings_deep = 0;
  double max_crossing_depth_m = 0;
  double barrier_range_m = 0;
  double max_area_error = 0, max_volume_error = 0, max_strain = 0;
  std::size_t plasma = 0, cytoplasm = 0, membrane = 0, walls = 0;
  double wall_range_m = 0, wall_stiffness_n_per_m = 0;
  double particle_steps_per_s = 0;
  std::vector<TrajectorySample> trajectory;

  nlohmann::json to_json() const;  // without the trajectory
};

// Where an undecided run left the cell and what a verdict still needs, in words; "" after an outcome.
std::string undecided_reason(const RunSummary& s);

// Receives samples (and may write frames); all optional.
class RunObserver {
 public:
  virtual ~RunObserver() = default;
  virtual void on_start(const CellInFunnel&) {}
  virtual void on_sample(const TrajectorySample&, const CellInFunnel&, long /*step*/) {}
  virtual void on_finish(const RunSummary&, const CellInFunnel&) {}
};

// A run in progress; keeps its state so a higher pressure can start from it (warm start).
class CellRun {
 public:
  CellRun(const Scene& scene, const RunOptions& options);
  // Continues from `from`'s current state with the pressure of `scene` (warm start): the
  // body force and the ΔP-dependent wall stiffness are updated, the clock restarts.
  CellRun(const CellRun& from, const Scene& scene);

  ~CellRun();

  // Runs until an outcome or until t_max · t_max_factor; throws NumericalError on a guard.
  // Called again after it ended undecided, it goes on from where it stopped to the new
  // t_max · t_max_factor: the same steps, bit for bit, as one run to that time, so a longer
  // retry (the bisection's undecided policy) does not repeat what was simulated. The summary
  // covers the whole run from t = 0 except wall_s, which is this call's. After an outcome,
  // a call starts the clock again from the current state. progress_interval_s > 0: progress on
  // stderr, a bar on a terminal, else a plain line at most every progress_interval_s of wall time.
  RunSummary run(double t_max_factor = 1.0, RunObserver* observer = nullptr, double progress_interval_s = 0.0);
  const CellInFunnel& system() const { return *sys_; }

 private:
  struct Clock;  // what a run that stopped undecided needs to go on (cell_run.cpp)
  Scene scene_;
  RunOptions opt_;
  std::unique_ptr<CellInFunnel> sys_;
  bool warm_ = false;
  std::unique_ptr<Clock> clock_;
};

}  // namespace pcrit
