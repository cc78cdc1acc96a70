#pragma once
// Several pressures of one bisection at once, each in a forked child process with its own copy of
// the evaluator (and whatever state it holds: a stored blocked run, a cache of stored outcomes).
// Each child decides its pressure as the serial bisection would, with the undecided retries, and
// sends every evaluation back through a pipe as one JSON line; the parent records them in the order
// of the pressures. The parent runs no OpenMP region of its own, and each child runs its own at
// `threads_per_child` threads (libgomp's pool does not survive a fork, one thread needs none).
//
// A child's NumericalError, InputError or interruption is raised again in the parent, after every
// child has ended; one that dies otherwise raises NumericalError("evaluation_process").
#include <vector>

#include "solver/critical/bisection.hpp"

namespace pcrit {

// The evaluations of each pressure (its first run and the retries of an undecided one), in order.
std::vector<std::vector<Evaluation>> evaluate_in_children(OutcomeEvaluator& evaluator, const std::vector<double>& dps_pa,
                                                          const BisectionOptions& options, int threads_per_child = 1);

}  // namespace pcrit
