#pragma once
// What one forward run at a given ΔP tells the bisection.
#include <string>

namespace pcrit {

enum class Outcome { Passed, Blocked, Undecided };

const char* to_string(Outcome o);
Outcome outcome_from_string(const std::string& s);  // throws InputError on anything else

struct Evaluation {
  double dp_pa = 0.0;
  Outcome outcome = Outcome::Undecided;
  double t_sim_s = 0.0;       // simulated time until the outcome was known (or t_max)
  double wall_s = 0.0;        // wall-clock time of the run (0 when served from the cache)
  double t_max_factor = 1.0;  // t_max used, as a multiple of the scene's t_max
  bool warm_start = false;    // started from the blocked state of a lower ΔP
  bool cached = false;        // served from the evaluation cache, not run
  // The coupled run's numerical density scale (0 for a model without one), and the Reynolds and
  // Mach numbers it reached at its peak fluid velocity (0 when not measured).
  double density_scale = 0.0;
  double reynolds = 0.0, mach = 0.0;
};

// Anything that can decide passed/blocked at a pressure: the coupled SPH run, a cache in
// front of it, or a stand-in with a known threshold in tests.
class OutcomeEvaluator {
 public:
  virtual ~OutcomeEvaluator() = default;
  virtual Evaluation evaluate(double dp_pa, double t_max_factor) = 0;
};

}  // namespace pcrit
