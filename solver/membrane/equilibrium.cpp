#include "solver/membrane/equilibrium.hpp"

#include <nlopt.hpp>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace pcrit {

namespace {

struct Problem {
  const PotentialAndForces* potential = nullptr;
  EquilibriumSettings s;
  mutable Vec3List x, f;
  mutable int evaluations = 0;
  mutable bool converged = false, nonfinite = false, stopped = false;
  mutable double residual = 0.0;
  mutable double lowest = std::numeric_limits<double>::infinity();
  mutable std::vector<double> solution;

  double operator()(const std::vector<double>& y, std::vector<double>& grad) const {
    const size_t n = x.size();
    for (size_t i = 0; i < n; ++i) x[i] = s.length_scale_m * Vec3(y[3 * i], y[3 * i + 1], y[3 * i + 2]);
    const double e = (*potential)(x, f);
    residual = 0.0;
    for (size_t i = 0; i < n; ++i) {
      residual = std::max(residual, f[i].norm());
      if (!grad.empty())
        for (int c = 0; c < 3; ++c) grad[3 * i + c] = -f[i][c] * s.length_scale_m / s.energy_scale_j;
    }
    ++evaluations;
    // NLopt turns an exception from the objective into a generic failure: record why and stop.
    if (!std::isfinite(e) || !std::isfinite(residual)) {
      nonfinite = true;
      throw nlopt::forced_stop();
    }
    if (residual < s.residual_tol_n) {
      converged = true;
      solution = y;
      throw nlopt::forced_stop();
    }
    const bool lowest_so_far = e <= lowest;
    if (lowest_so_far) lowest = e;
    if (s.stop_when && lowest_so_far && s.stop_when(x)) {
      stopped = true;
      solution = y;
      throw nlopt::forced_stop();
    }
    return e / s.energy_scale_j;
  }
};

double objective(const std::vector<double>& y, std::vector<double>& grad, void* data) {
  return (*static_cast<const Problem*>(data))(y, grad);
}

}  // namespace

Equilibrium solve_equilibrium(const PotentialAndForces& potential, const Vec3List& x0, const EquilibriumSettings& s) {
  const size_t n = x0.size();
  Problem prob;
  prob.potential = &potential;
  prob.s = s;
  prob.x.resize(n);
  prob.f.resize(n);
  std::vector<double> y(3 * n);
  for (size_t i = 0; i < n; ++i)
    for (int c = 0; c < 3; ++c) y[3 * i + c] = x0[i][c] / s.length_scale_m;
  // L-BFGS restarts from its current point when it stops on its own criteria (ftol, xtol)
  // before the residual test is met.
  while (!prob.converged && !prob.nonfinite && !prob.stopped && prob.evaluations < s.max_evaluations) {
    nlopt::opt opt(nlopt::LD_LBFGS, static_cast<unsigned>(3 * n));
    opt.set_min_objective(objective, &prob);
    opt.set_vector_storage(20);
    opt.set_maxeval(s.max_evaluations - prob.evaluations);
    opt.set_ftol_rel(1e-15);
    opt.set_xtol_rel(1e-13);
    double fmin = 0.0;
    const int before = prob.evaluations;
    try {
      opt.optimize(y, fmin);
    } catch (const nlopt::forced_stop&) {
    } catch (const nlopt::roundoff_limited&) {
    } catch (const std::runtime_error&) {  // generic NLopt failure: restart or give up below
    }
    if (prob.evaluations - before < 3 && !prob.converged && !prob.stopped) break;  // no progress possible
  }
  Equilibrium out;
  const std::vector<double>& yb = prob.converged || prob.stopped ? prob.solution : y;
  out.x_m.resize(n);
  for (size_t i = 0; i < n; ++i) out.x_m[i] = s.length_scale_m * Vec3(yb[3 * i], yb[3 * i + 1], yb[3 * i + 2]);
  out.converged = prob.converged;
  out.nonfinite = prob.nonfinite;
  out.stopped = prob.stopped;
  out.evaluations = prob.evaluations;
  out.residual_n = prob.residual;
  return out;
}

}  // namespace pcrit
