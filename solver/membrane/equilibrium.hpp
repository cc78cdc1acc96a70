#pragma once
// Mechanical equilibrium of a membrane under a conservative load: minimise Π(x) with NLopt's
// L-BFGS until the largest residual force |−∇Π| on any vertex is below a tolerance (used by the
// optical-tweezers stretch and the static threshold of the quasi-static push).
#include <functional>

#include "solver/common/types.hpp"

namespace pcrit {

// Returns Π(x) [J] and writes f = −∇Π [N] (f has x's size on entry).
using PotentialAndForces = std::function<double(const Vec3List& x, Vec3List& f)>;

struct EquilibriumSettings {
  double residual_tol_n = 0.0;
  int max_evaluations = 400000;
  // Scales that make variables and gradient O(1) for the optimiser.
  double length_scale_m = 1e-6;
  double energy_scale_j = 1e-18;
  // Checked at every evaluation that is the lowest Π so far (a point the search would keep, not a
  // rejected trial of a line search): true ends the search there (e.g. the cell has passed).
  std::function<bool(const Vec3List& x)> stop_when;
};

struct Equilibrium {
  Vec3List x_m;             // the equilibrium (or NLopt's best point when not converged)
  bool converged = false;
  bool nonfinite = false;   // Π or a force was NaN/Inf: x_m is the last finite iterate
  bool stopped = false;     // stop_when said so: x_m is that point
  int evaluations = 0;
  double residual_n = 0.0;  // largest vertex residual at the last evaluation
};

Equilibrium solve_equilibrium(const PotentialAndForces& potential, const Vec3List& x0_m, const EquilibriumSettings& s);

}  // namespace pcrit
