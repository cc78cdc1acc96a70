#pragma once
// Fluid constants for the weakly compressible SPH model. SI units.
namespace pcrit {

namespace sph {
// How wall particles get the velocity the viscous term sees (no slip).
enum class WallVelocity {
  Adami,      // 2 v_w − ṽ (Adami et al. 2012, Eq. 22)
  Linear,     // v_w − (d_w/s̄)(ṽ − v_w): the profile continued linearly to the wall particle's depth
  Quadratic,  // v_w + u(−d_w), u(s) = α s + β s² fitted to the fluid seen (exact for Poiseuille)
};
// How the viscous term is stepped in the coupled run.
enum class ViscousStep {
  Explicit,      // every particle explicit: dt ≤ 0.125 h²ρ/μ_in, set by the cytoplasm
  ImplicitCell,  // the cell's particles (cytoplasm, membrane) implicit (ImplicitViscosity), the plasma
                 // explicit; all explicit when μ_in ≤ μ_out, where the solve would lift no limit
};
}  // namespace sph

struct FluidParams {
  double mu_out_pa_s = 1.2e-3;   // plasma viscosity
  double mu_in_pa_s = 6.0e-3;    // cytoplasm viscosity
  double rho_kg_per_m3 = 1000.0; // physical density
  double density_scale = 1.0;    // numerical density factor (allowed while Re ≤ 0.1: Stokes flow)
  double mach_max = 0.1;         // sound speed chosen so the peak Mach number stays below this
  double h_over_d = 1.3;         // smoothing length / particle spacing; kernel support is 2h
  sph::WallVelocity wall_velocity = sph::WallVelocity::Quadratic;  // the funnel walls' ghost velocity (docs/model.md)
  sph::ViscousStep viscous_step = sph::ViscousStep::ImplicitCell;  // docs/model.md, "Implicit viscosity in the cell"
};

}  // namespace pcrit
