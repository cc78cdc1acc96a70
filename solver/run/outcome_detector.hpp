#pragma once
// Passed / blocked / undecided from the cell's trajectory.
//   passed:  the whole cell is downstream of the funnel tip (its rearmost vertex past x_tip);
//   blocked: the cell's front is in the funnel and, by the rule (BlockRule), its centre has stopped over
//            the last `window_s` or it has not passed within `window_s` of its front entering the taper;
//   undecided: neither by t_max (the caller decides when t_max is reached).
#include <deque>
#include <utility>
#include <vector>

#include "solver/critical/outcome.hpp"

namespace pcrit {

// What "stopped over the window" means.
//   Displacement: the centre moved less than a fixed stop_displacement_m.
//   NoiseFloor:   the centre's drift, the least-squares slope of x_c(t) over the window's samples, is
//                 within noise_z standard errors of zero. The standard error is σ_x / √Σ(t − t̄)², with
//                 σ_x the centre's jitter as the run itself measures it: the r.m.s. residual of a
//                 quadratic fitted to each block of noise_block_samples samples, the median over the
//                 blocks that end within the window. The quadratic takes up the slow motion, so σ_x is
//                 the particle-scale noise on the position of a cell at rest. The slope uses every
//                 sample, so its noise is far below that of the displacement between the window's
//                 ends, and one noisy sample cannot end a run.
//   Observation:  no test of rest: blocked when the cell has not passed one window after its front
//                 entered the taper. ΔP_c is then the least ΔP that passes within that observation time,
//                 as an assay measures it that watches each cell at the constriction for a fixed time.
//                 A cell near the threshold creeps for hundreds of τ before it passes or rests
//                 (docs/results.md, "The blocked verdict"), so a verdict that waits for rest has no fixed
//                 end; this one has, and ΔP_c(t_obs) falls with t_obs.
enum class BlockRule { Displacement, NoiseFloor, Observation };
const char* to_string(BlockRule r);

struct OutcomeCriteria {
  double x_tip_m = 0.0;            // funnel tip (unwrapped x of the first tip downstream of the start)
  double x_taper_start_m = 0.0;    // where the taper begins
  double window_s = 0.0;           // time window over which "stopped" is judged
  double earliest_block_s = 0.0;   // no "blocked" before this (e.g. while the driving ramps up)
  BlockRule rule = BlockRule::Displacement;
  double stop_displacement_m = 0.0;  // Displacement
  double noise_z = 3.0;              // NoiseFloor
  int noise_block_samples = 20;      // NoiseFloor
};

class OutcomeDetector {
 public:
  explicit OutcomeDetector(const OutcomeCriteria& c) : c_(c) {}
  // Feed one sample; returns the outcome known so far (Undecided while still moving).
  Outcome record(double t_s, double x_centre_m, double x_min_m, double x_max_m);
  Outcome outcome() const { return outcome_; }
  // Centre displacement over the last window (m), or a negative value before one window has passed.
  double window_displacement_m() const { return window_disp_; }
  // NoiseFloor, at the last sample once a window has passed (else negative): the drift |slope|, its
  // floor noise_z × its standard error, and σ_x.
  double drift_m_per_s() const { return drift_; }
  double drift_floor_m_per_s() const { return drift_floor_; }
  double noise_m() const { return noise_; }
  // When the cell's front first entered the taper (negative before it has).
  double funnel_entry_t_s() const { return t_entry_; }

 private:
  void measure_noise(double t_s);
  bool drift_within_noise();

  OutcomeCriteria c_;
  std::deque<std::pair<double, double>> history_;  // (t, x_centre) over the last window
  std::vector<std::pair<double, double>> block_;   // the noise block being filled
  std::deque<std::pair<double, double>> block_noise_;  // (t at the block's end, its r.m.s. residual)
  Outcome outcome_ = Outcome::Undecided;
  double window_disp_ = -1.0;
  double drift_ = -1.0, drift_floor_ = -1.0, noise_ = -1.0;
  double t_entry_ = -1.0;
};

}  // namespace pcrit
