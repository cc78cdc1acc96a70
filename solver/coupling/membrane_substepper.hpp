#pragma once
// Multiple time stepping: within one fluid step the hydrodynamic force on each
// membrane particle is held fixed while the stiff elastic (Eqs. 2–6) and wall forces are
// integrated with velocity Verlet in n sub-steps, so a stiff membrane does not shrink
// the fluid step (r-RESPA, Tuckerman, Berne & Martyna 1992).
#include <vector>

#include "solver/common/types.hpp"
#include "solver/coupling/wall_repulsion.hpp"
#include "solver/membrane/membrane_model.hpp"

namespace pcrit {

class MembraneSubstepper {
 public:
  MembraneSubstepper(const MembraneModel& model, const WallRepulsion& wall, std::vector<double> mass_kg);

  // Stable sub-step from the highest mass-weighted frequency of the elastic Hessian
  // (power iteration on finite-difference Hessian–vector products) and of the wall spring:
  // dt = safety · 2/ω_max (velocity Verlet is stable for ω dt < 2).
  double stable_dt_s(const Vec3List& x, double safety = 0.5) const;

  // Advances x, v by n sub-steps of dt_fluid/n under f_hydro (fixed) + elastic + wall forces.
  void advance(Vec3List& x, Vec3List& v, const Vec3List& f_hydro, double dt_fluid_s, int n);

  // Elastic + wall force at x (for reporting / tests).
  void conservative_forces(const Vec3List& x, Vec3List& f) const;

 private:
  const MembraneModel& model_;
  const WallRepulsion& wall_;
  std::vector<double> mass_;
  Vec3List f_;       // conservative force at the current x
  bool f_valid_ = false;
  const Vec3List* last_x_ = nullptr;
};

}  // namespace pcrit
