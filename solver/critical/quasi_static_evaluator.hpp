#pragma once
// The quasi-static membrane push (solver/quasistatic) as the bisection's outcome evaluator, so
// `critical`, `sweep`, their SQLite cache and resume work the same over either forward model.
//
// A ΔP is reached by quasi-static loading: from the equilibrium of the highest ΔP below it that
// blocked so far (the unloaded cell at first), ΔP is raised in steps of dp_step_pa, each step
// relaxed from the last. Every blocked step's equilibrium is kept, so a later, lower ΔP of the
// bisection starts from the equilibrium just below it: the states are those of one continuous
// loading path, whatever order the bisection asks in. A step that passes ends the ramp:
// a cell that passes at a lower pressure passes at the one asked for. t_max_factor scales the
// FIRE step budget (the undecided policy's "longer run").
#include <functional>

#include "solver/critical/critical_pressure.hpp"
#include "solver/quasistatic/quasi_static_push.hpp"

namespace pcrit {

struct QuasiStaticEvaluatorOptions {
  QuasiStaticOptions push;
  // false: every ΔP is ramped from the unloaded cell (a cold start, to check the warm one).
  bool warm_start = true;
  std::function<void(const QuasiStaticState&)> on_state;  // each relaxed step (progress, details)
};

EvaluatorFactory quasi_static_evaluator_factory(const QuasiStaticEvaluatorOptions& options);

// Everything in the options that can change an outcome, for cache keys and summaries.
nlohmann::json to_json(const QuasiStaticOptions& o);

}  // namespace pcrit
