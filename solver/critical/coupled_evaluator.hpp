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
};

EvaluatorFactory coupled_evaluator_factory(const CoupledEvaluatorOptions& options);

}  // namespace pcrit
