#pragma once
// Weakly compressible SPH as separate public steps, so a coupled run can
// interleave membrane sub-steps between them:
//   (1) update_neighbours()    Verlet list (rebuilt past skin/2), Morton re-sort
//   (2) density                continuity, dρ_i/dt = ρ_i Σ_j V_j (v_i − v_j)·∇_i W_ij, computed in
//                              compute_rates() and advanced in integrate()
//   (3) equation_of_state() + extrapolate_walls()   p = c² (ρ − ρ0) + p_b; Adami et al. (2012)
//   (4) compute_rates()        pressure + Morris (1997) viscosity + body force + extra force
//   (5) integrate(dt, phases)  symplectic Euler: v += dt a, x += dt v for the chosen phases;
//                              ρ += dt dρ/dt for every non-wall particle
// Continuity rather than summation density: a lattice cut by walls and by a curved
// membrane starts at ρ0 exactly (no spurious initial pressure), and the
// membrane particles, which do not sit on the lattice, need no kernel-deficiency correction.
#include <array>
#include <cstdint>
#include <functional>
#include <string>

#include "solver/sph/domain.hpp"
#include "solver/sph/fluid_params.hpp"
#include "solver/sph/implicit_viscosity.hpp"
#include "solver/sph/kernel.hpp"
#include "solver/sph/neighbour_list.hpp"
#include "solver/sph/particles.hpp"

namespace pcrit::sph {

struct SphSettings {
  double h_m = 0.0;                  // smoothing length (support 2h)
  double rho0_kg_per_m3 = 1000.0;    // reference (numerical, i.e. scaled) density
  double sound_speed_m_per_s = 1.0;  // artificial sound speed c
  double background_pressure_pa = 0.0;
  Vec3 body_accel_m_per_s2 = Vec3::Zero();  // g (ΔP = ρ0 g L)
  double skin_over_h = 0.2;          // Verlet skin / h
  // Signed distance to the walls (< 0 in the fluid). When set, the wall ghost velocity
  // continues the fluid velocity profile (fit α s + β s²) to the depth of each wall particle
  // (see extrapolate_walls); when empty, Adami's 2 v_w − ṽ.
  std::function<double(const Vec3&)> wall_sdf;
  // Optional, for a fluid region A × [−t/2, t/2] (a 2D outline times a slab): the outline's signed
  // distance, with wall_sdf = max(side, |z| − t/2) inside both. A fluid particle then skips the side
  // distance while the bound from its last exact value (the distance is 1-Lipschitz) exceeds its
  // distance to the slab's faces, which is then its distance to the walls, exactly.
  std::function<double(const Vec3&)> wall_side_sdf;
  double wall_slab_half_thickness_m = 0.0;
  WallVelocity wall_velocity = WallVelocity::Quadratic;  // Linear/Quadratic need wall_sdf
  // Largest depth ratio d_w/s̄ of the linear mirror. 3 is the largest on a lattice (a wall layer
  // 1.5 d deep that sees only the first fluid layer at 0.5 d), so lattice results do not change.
  // At the staircase of a sloped wall a deep wall particle can see a single fluid particle almost
  // touching the wall; an uncapped ratio of 10–30 pushed that pair's viscous coupling past the
  // explicit stability limit and single particles shot off at up to 100 × the flow speed
  // (cell-free funnel, d = 0.2 R0: 1e-2 vs 3.4e-4 m/s).
  double max_mirror_ratio = 3.0;
  // δ of the density diffusion term δ h c Σ_j V_j ψ_ij·∇_iW_ij (δ-SPH: Molteni & Colagrossi 2009, ψ
  // with the kernel-corrected density gradient of Antuono et al. 2010)
  // between particles of the same fluid phase (never walls or membrane); 0 switches it off. Without
  // it a sheared disordered packing compresses and its pressure slows the flow (duct, 10 across:
  // −12 % against the lattice run).
  double density_diffusion = 0.1;
  // Spacing of the initial lattice. When set, the Morris viscous operator is normalised so
  // that it is exact for quadratic velocity fields on that lattice (its second moment
  // Σ V_j F r² r²/(r² + η²) equals −3): at h = 1.3 d the raw sum is 3 % short, which shows
  // up one to one as a 3 % too fast Poiseuille flow. One constant for all pairs, so the
  // pair forces stay antisymmetric and momentum is conserved.
  Vec3 lattice_spacing_m = Vec3::Zero();
  // When false, membrane particles and wall particles do not interact through the SPH sums
  // (pressure, viscosity, continuity); the coupled run then holds the membrane off the walls
  // by its explicit repulsion alone, so the closest approach does not grow with d (a wall
  // particle keeps any SPH particle ≈ d/2 from the wall surface).
  bool membrane_wall_pairs = true;
  // When true, a membrane particle takes the kernel-weighted mean pressure of the plasma and
  // cytoplasm around it (and the matching density), instead of its own equation of state:
  // the membrane is a sheet, not a fluid volume, so it should carry the fluid's pressure
  // without a compressibility of its own (which acts as a spurious surface tension when
  // the sheet stretches).
  bool membrane_pressure_from_fluid = false;
  // When false, a pair with a membrane particle in it takes its pressures relative to the
  // background p_b. p_b only regularises the fluid's particle order; where a membrane particle
  // does not see the walls (membrane_wall_pairs false), its kernel support is one-sided there and
  // p_b + p pulled it onto the wall with ≈ 2 (p_b + p) d² a vertex, an adhesion no fluid exerts.
  bool membrane_background_pressure = true;
  // Phases whose viscous term is stepped implicitly (ImplicitViscosity); 0: all explicit. The
  // viscous step limit then holds only for the explicit particles and their pairs.
  PhaseMask implicit_viscosity = 0;
};

struct TimeStepLimits {
  double acoustic_s, viscous_s, force_s;
  double dt_s() const;
  std::string limiting() const;  // "acoustic", "viscous" or "force"
};

class FluidSolver {
 public:
  FluidSolver(const Domain& domain, Particles particles, const SphSettings& settings);

  Particles& particles() { return p_; }
  const Particles& particles() const { return p_; }
  const Domain& domain() const { return domain_; }
  const SphSettings& settings() const { return s_; }
  const WendlandC2& kernel() const { return kernel_; }
  const NeighbourList& neighbour_list() const { return nl_; }
  // |wall sdf| of each particle (by index) as the last extrapolate_walls() used it.
  const std::vector<double>& wall_distances_m() const { return wall_dist_; }

  void set_sound_speed(double c_m_per_s) { s_.sound_speed_m_per_s = c_m_per_s; }
  void set_background_pressure(double pb_pa) { s_.background_pressure_pa = pb_pa; }
  void set_body_accel(const Vec3& g_m_per_s2) { s_.body_accel_m_per_s2 = g_m_per_s2; }
  // Factor on the body force (a ramp from 0 to 1 at the start of a run).
  void set_body_force_factor(double f) { body_factor_ = f; }
  double body_force_factor() const { return body_factor_; }
  double viscous_normalisation() const { return visc_norm_; }

  // (1) Returns whether the list was rebuilt (then indices may have changed: use index_of_id).
  bool update_neighbours(bool force = false);
  // (3) Pressure of every non-wall particle from its density.
  void equation_of_state();
  // (3) Wall pressure, density and ghost velocity from the fluid around each wall particle
  //     (Adami, Hu & Adams 2012, Eqs. 22 and 27; walls at rest, wall acceleration 0).
  //     With settings.wall_sdf the ghost velocity is v_w + u(−d_w), u(s) = α s + β s² the
  //     kernel-weighted least-squares fit of the fluid velocity (relative to the wall) against
  //     the fluid's distance s to the wall, d_w the wall particle's depth: the no-slip
  //     profile continued into the wall (Morris et al. 1997 mirror it linearly, pair by
  //     pair; here per wall particle, so the loop stays a gather).
  void extrapolate_walls();
  // (4) a and dρ/dt of every non-wall particle.
  void compute_rates();
  // (5) Advances the particles of `phases` (never walls); density of all non-wall particles.
  //     With implicit phases (SphSettings::implicit_viscosity) the implicit particles' velocities
  //     are solved for after every other force: those of `phases` from v + dt a, the others (the
  //     membrane, moved by the coupled run) from the velocity the caller left in the arrays.
  void integrate(double dt_s, PhaseMask phases = kFluidPhases);
  // The last implicit solve (iterations 0 when none ran).
  const ImplicitSolveStats& implicit_solve() const { return implicit_stats_; }
  // (1)–(5) for the fluid phases; returns dt used.
  void step(double dt_s);

  TimeStepLimits time_step_limits() const;
  double max_speed_m_per_s() const;
  double max_accel_m_per_s2() const;
  // The largest pair viscosity an explicit particle sees (the viscous step limit's μ): with no
  // implicit phase, the largest viscosity.
  double explicit_pair_viscosity_pa_s() const;
  double min_density_kg_per_m3() const;  // over non-wall particles
  // Σ m v over non-wall particles [kg m/s].
  Vec3 momentum() const;
  // Pair interactions per step: pairs within 2h seen by the rates and wall loops.
  std::size_t interactions_per_step() const;

 private:
  Domain domain_;
  Particles p_;
  SphSettings s_;
  WendlandC2 kernel_;
  NeighbourList nl_;
  double body_factor_ = 1.0;
  double visc_norm_ = 1.0;
  // Work arrays of compute_rates: per-particle factors of the pair terms, and the buffer the
  // new ∇ρ is written to (Particles::grad_rho_* holds the one read).
  std::vector<double> vol_, pover_, pover_rel_;
  std::vector<std::int32_t> kind_;
  std::vector<double> next_grx_, next_gry_, next_grz_;
  std::vector<double> wall_dist_;  // |sdf|: depth of walls (fixed), distance of fluid (per step)
  bool wall_depth_valid_ = false;  // wall entries of wall_dist_ match the current particle order
  // Per particle id: the last exactly computed |side distance| and where (SphSettings::wall_side_sdf).
  struct SideDistance {
    double abs_m = -1.0, x = 0, y = 0, z = 0;  // abs_m < 0: none yet
  };
  std::vector<SideDistance> side_dist_;
  double fluid_wall_distance_m(std::size_t i);
  std::vector<double> explicit_;   // 1 for a particle whose viscous term is explicit (walls too), 0 if implicit
  std::vector<double> pair_coef_;  // viscous coefficient a_ij of every neighbour-list entry (implicit phases only)
  ImplicitViscosity implicit_;
  ImplicitSolveStats implicit_stats_;
};

}  // namespace pcrit::sph
