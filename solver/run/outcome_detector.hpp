#pragma once
// Passed / blocked / undecided from the cell's trajectory.
//   passed:  the whole cell is downstream of the funnel tip (its rearmost vertex past x_tip);
//   blocked: the cell's front is in the funnel and its centre moved less than
//            `stop_displacement_m` over the last `window_s`;
//   undecided: neither by t_max (the caller decides when t_max is reached).
#include <deque>
#include <utility>

#include "solver/critical/outcome.hpp"

namespace pcrit {

struct OutcomeCriteria {
  double x_tip_m = 0.0;            // funnel tip (unwrapped x of the first tip downstream of the start)
  double x_taper_start_m = 0.0;    // where the taper begins
  double window_s = 0.0;           // time window over which "stopped" is judged
  double stop_displacement_m = 0.0;
  double earliest_block_s = 0.0;   // no "blocked" before this (e.g. while the driving ramps up)
};

class OutcomeDetector {
 public:
  explicit OutcomeDetector(const OutcomeCriteria& c) : c_(c) {}
  // Feed one sample; returns the outcome known so far (Undecided while still moving).
  Outcome record(double t_s, double x_centre_m, double x_min_m, double x_max_m);
  Outcome outcome() const { return outcome_; }
  // Centre displacement over the last window (m), or a negative value before one window has passed.
  double window_displacement_m() const { return window_disp_; }

 private:
  OutcomeCriteria c_;
  std::deque<std::pair<double, double>> history_;  // (t, x_centre) over the last window
  Outcome outcome_ = Outcome::Undecided;
  double window_disp_ = -1.0;
};

}  // namespace pcrit
