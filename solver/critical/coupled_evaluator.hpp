#pragma once
// The coupled SPH–membrane run (solver/run) as the bisection's outcome evaluator.
// Warm start (optional): a run at ΔP above the highest blocked ΔP so far starts from that
// run's final, blocked state instead of the cell at rest upstream.
#include "solver/critical/critical_pressure.hpp"
#include "solver/run/cell_run.hpp"

namespace pcrit {

struct CoupledEvaluatorOptions {
  RunOptions run;
  bool warm_start = false;
  double progress_interval_s = 0.0;  // > 0: each run's progress on stderr (CellRun::run); not in the key
  // > 0: every run of one ΔP_c at the density scale that keeps the estimated Re at the bracket's
  // top pressure within this (density_scale_for_reynolds), at most the scene's; 0: the scene's.
  double reynolds_max = 0.1;
};

// The numerical density scale, at most the scene's and at least 1 (the physical density), at
// which the Reynolds number ρ S u T/μ_out is reynolds_max at ΔP = dp_pa, with u the velocity the
// coupled run sets its sound speed for: velocity_margin × the cell-free funnel's peak velocity at
// the tip (sph::funnel_peak_velocity_estimate).
double density_scale_for_reynolds(const Scene& scene, double dp_pa, double reynolds_max, double velocity_margin);

EvaluatorFactory coupled_evaluator_factory(const CoupledEvaluatorOptions& options);

}  // namespace pcrit
