#pragma once
// Backward-Euler step of the Morris et al. (1997) viscous term for the particles of chosen
// phases (the cell: cytoplasm and membrane), the rest of the fluid explicit.
//
// Why: the explicit term is stable only for dt ≤ 0.125 h²ρ/μ, and the cytoplasm (μ_in = 5 μ_out)
// held the whole channel's step at a fifth of what the plasma needs. The cell is a quarter of the
// moving particles at d = 0.15 R0, so solving implicitly there alone costs a few sparse products a step.
//
// For an implicit particle i (V_j the neighbour's new velocity if it is implicit, its ghost or
// old velocity gv_j if not):
//     v_i' = v_i* + dt Σ_j a_ij (V_j − v_i'),   a_ij = 2 k_L μ_ij m_j |F_ij| r²/((r² + η²) ρ_i ρ_j),
// the explicit term's pair coefficient, computed in the same loop (FluidSolver::compute_rates).
// m_i a_ij is symmetric, so the system is symmetric positive definite in the mass-weighted inner
// product; it is solved by conjugate gradients with the diagonal as preconditioner, the three
// velocity components side by side. The new velocity is v* plus the pair forces at the solution,
// and an explicit particle next to the cell takes the pair's reaction with the cell's new velocity,
// dt a_ij (v_j' − v_i): every pair force is antisymmetric, and the viscous term conserves momentum
// to round-off whatever the solver's residual.
#include <array>
#include <cstdint>
#include <vector>

#include "solver/sph/neighbour_list.hpp"
#include "solver/sph/particles.hpp"

namespace pcrit::sph {

struct ImplicitSolveStats {
  int iterations = 0;
  double residual = 0;  // final ‖r‖_M / ‖b‖_M, worst of the three components
};

class ImplicitViscosity {
 public:
  ImplicitViscosity(PhaseMask phases, double tolerance = 1e-8, int max_iterations = 500)
      : phases_(phases), tol_(tolerance), max_it_(max_iterations) {}

  PhaseMask phases() const { return phases_; }

  // The implicit particles' rows from the pair coefficients a_ij of every neighbour-list entry, as
  // the rate evaluation computed them (FluidSolver::compute_rates), before the velocities change.
  void assemble(const Particles& p, const NeighbourList& nl, const std::vector<double>& pair_coef);

  // On entry p.v holds v* (the velocity after every other force) and p.gv the velocities the
  // viscous term sees at the start of the step (FluidSolver::extrapolate_walls). Solves for the
  // implicit particles' v', then gives the explicit non-wall neighbours their reaction.
  // Throws NumericalError when the solver does not converge.
  ImplicitSolveStats solve(Particles& p, double dt_s) const;

 private:
  PhaseMask phases_;
  double tol_;
  int max_it_;
  std::vector<std::uint32_t> row_;            // particle index of each implicit row
  std::vector<std::uint32_t> off_, end_;      // CSR over rows: implicit neighbours in [off_, end_)
  std::vector<std::uint32_t> col_;            // their row numbers
  std::vector<double> coef_;                  // a_ij
  std::vector<std::uint32_t> fixed_off_, fixed_end_;  // CSR over rows: neighbours held fixed (walls, explicit)
  std::vector<std::uint32_t> fixed_idx_;      // their particle index
  std::vector<double> fixed_coef_;            // a_ij
  std::vector<double> sum_;                   // Σ_j a_ij over all neighbours of a row
  std::vector<std::int32_t> row_of_;          // row of each particle, −1 if fixed
  // Work arrays of solve(), kept so that a step allocates nothing.
  using V3 = std::array<double, 3>;
  mutable std::array<std::vector<V3>, 6> work_;  // b, x, r, z, d, q
  mutable std::vector<double> diag_, mass_;
};

}  // namespace pcrit::sph
