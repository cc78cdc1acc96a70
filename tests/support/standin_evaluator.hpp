#pragma once
// A stand-in forward model with a known ΔP_c, for tests of the bisection, its store and sweeps.
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "solver/common/interrupt.hpp"
#include "solver/critical/critical_pressure.hpp"
#include "tests/support/temp_db.hpp"

namespace pcrit {

// Stand-in with ΔP_c = (G_s/R0) · 4 · (2.4 µm / w) · (3 µm / T): falls with w and T.
inline double standin_dp_c(const Scene& s) {
  return s.membrane.gs_n_per_m / s.membrane.shape.r0_m * 4.0 * (2.4e-6 / s.geometry.w_m) * (3e-6 / s.geometry.t_m);
}

struct Counter {
  int runs = 0;
  int interrupt_after = -1;  // throw Interrupted once this many runs have happened
};

inline EvaluatorFactory standin_factory(Counter& counter) {
  class Eval : public OutcomeEvaluator {
   public:
    Eval(double c, Counter& n) : c_(c), n_(n) {}
    Evaluation evaluate(double dp, double) override {
      if (n_.interrupt_after >= 0 && n_.runs >= n_.interrupt_after) throw Interrupted();
      ++n_.runs;
      Evaluation e;
      e.outcome = dp > c_ ? Outcome::Passed : Outcome::Blocked;
      return e;
    }

   private:
    double c_;
    Counter& n_;
  };
  EvaluatorFactory f;
  f.make = [&counter](const Scene& s) { return std::make_unique<Eval>(standin_dp_c(s), counter); };
  f.run_options = {{"model", "standin"}};
  return f;
}

}  // namespace pcrit
