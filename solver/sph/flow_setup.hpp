#pragma once
// Ready-to-run SPH systems without a cell: the periodic funnel of the scene, and straight
// channels (plane Poiseuille: periodic in x and y, walls in z; rectangular duct: walls in
// y and z) that validate the solver independently of the funnel.
#include <memory>

#include "solver/geometry/funnel.hpp"
#include "solver/scene/scene.hpp"
#include "solver/sph/fluid_solver.hpp"

namespace pcrit::sph {

// Numbers a run needs besides the particles: the driving and the scales that set c and the window.
struct FlowSetup {
  std::unique_ptr<FluidSolver> solver;
  double length_m = 0;            // periodic length along x (ΔP = ρ0 g L)
  double dp_pa = 0;               // pressure drop per period
  double thickness_m = 0;         // smallest channel dimension (Re length, viscous time)
  double u_estimate_m_per_s = 0;  // peak velocity estimate (Poiseuille), sets c
  double particle_volume_m3 = 0;
  double rho_physical_kg_per_m3 = 0;
  double density_scale = 1;
  double mu_pa_s = 0;
};

struct ChannelSpec {
  bool duct = false;          // false: plane channel (periodic in y); true: duct with walls in y
  double thickness_m = 0;     // gap between the z walls
  double width_m = 0;         // duct: gap between the y walls; plane: periodic width
  double length_m = 0;        // periodic length along x
  double spacing_m = 0;       // lattice spacing (adjusted per axis to fit whole layers)
  double h_over_d = 1.3;
  double g_m_per_s2 = 0;      // body force along x
  double rho_kg_per_m3 = 1000;
  double mu_pa_s = 1e-3;
  double mach_max = 0.1;
  WallVelocity wall_velocity = WallVelocity::Linear;  // the funnel's choice
  bool normalise_viscosity = true;        // SphSettings::lattice_spacing_m
  // Fluid particles displaced from the lattice by up to ± jitter d/2 per axis (fixed seed):
  // a disordered packing like the one the funnel's converging flow makes of its lattice.
  double jitter = 0.0;
};

// Sound speed (Morris, Fox & Zhu 1997, §2.3): c ≥ U/Ma and c ≥ sqrt(Δp/ρ)/Ma keep
// |Δρ|/ρ ≲ Ma²; raised further up to 2 μ/(h ρ), where the acoustic limit equals the
// viscous one, since a stiffer fluid costs nothing while the viscous limit sets dt.
double choose_sound_speed(double u_est_m_per_s, double dp_est_pa, double rho_kg_per_m3, double mach_max, double h_m,
                          double mu_max_pa_s);

FlowSetup make_channel_flow(const ChannelSpec& spec);
// The scene's funnel filled with plasma, driven by ΔP = scene.dp_pa; density scaled by
// fluid.density_scale with g = ΔP/(ρ_scaled L), so ΔP is the physical one.
FlowSetup make_funnel_flow(const Scene& scene);
// The funnel's periodic box and solver settings (shared with the coupled run, which adds
// the cell's particles): sound speed from the velocity estimate, the viscosity that bounds the
// explicit step, and a pressure criterion √(ΔP/ρ)/pressure_mach when pressure_mach > 0.
Domain funnel_domain(const Funnel& funnel, double h_m, double d_m);
SphSettings funnel_settings(const Scene& scene, const Funnel& funnel, const Vec3& lattice_spacing_m,
                            double u_estimate_m_per_s, double mu_max_pa_s, double pressure_mach);
// Peak velocity estimate for the funnel: lubrication, the unit as rectangular ducts in
// series (duct series per slice), peak = duct centre-line velocity at the tip.
double funnel_peak_velocity_estimate(const Scene& scene);

}  // namespace pcrit::sph
