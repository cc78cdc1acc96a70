#pragma once
// The paper's forward model assembled: the cell (membrane mesh) lying flat in the chamber
// upstream of the funnel, its vertices SPH particles, cytoplasm inside, plasma outside,
// wall particles in the solid (paper Fig. 2c; docs/model.md, "The coupled run"). The membrane and the SPH code
// meet only here and in the stepper.
#include <cstdint>
#include <memory>
#include <vector>

#include "solver/coupling/membrane_barrier.hpp"
#include "solver/coupling/wall_repulsion.hpp"
#include "solver/geometry/funnel.hpp"
#include "solver/membrane/membrane_model.hpp"
#include "solver/scene/scene.hpp"
#include "solver/sph/fluid_solver.hpp"

namespace pcrit {

// How the membrane is kept off the walls. Sph: membrane particles see wall particles in the SPH
// sums like any fluid particle (so they stay ≈ d/2 from the wall surface, an O(d) narrowing of
// the pore) and the repulsion acts inside r_c. Repulsion: membrane and wall particles do not
// interact in the SPH sums; only the repulsion (range r_c) holds the membrane off the wall.
// Repulsion is the default: the paper has no friction, and the SPH contact both
// drags the membrane like friction and narrows the pore by ≈ d in T and in w.
enum class MembraneWallContact { Sph, Repulsion };
inline const char* to_string(MembraneWallContact c) { return c == MembraneWallContact::Sph ? "sph" : "repulsion"; }

struct CouplingOptions {
  // Fluid lattice points closer than this (× d) to the membrane surface are removed: the
  // membrane particles carry that shell's volume (mass ρ0 · A_k · d per vertex).
  double clearance_over_d = 0.5;
  // Lateral (y) offset of the cell's centre from the chamber's midline. 0 is the paper's centred
  // cell; a small offset probes whether a blocked state is stable against asymmetric passage.
  double cell_offset_y_m = 0.0;
  // The x of the relaxed cell's centre at the start (< 0: the chamber's centre, the paper's). Further
  // down the chamber the cell reaches the taper sooner; the fluid starts at rest either way.
  double cell_start_x_m = -1.0;
  // The membrane's start: empty, the relaxed cell lying flat in the chamber (the paper's); or these
  // vertex positions (e.g. a static equilibrium in the funnel, with the fluid seeded around it at
  // rest), one per vertex of the scene's mesh. cell_offset_y_m and cell_start_x_m apply only to the relaxed start.
  Vec3List start_x_m;
  MembraneWallRule wall;  // membrane–wall repulsion range and stiffness (wall_repulsion.hpp)
  MembraneWallContact membrane_wall_contact = MembraneWallContact::Repulsion;
  // Membrane particles' pressure: their own equation of state (paper: they are SPH particles
  // like any other) or the surrounding fluid's (SphSettings::membrane_pressure_from_fluid).
  bool membrane_pressure_from_fluid = false;
  // The SPH background pressure in the membrane's pairs (SphSettings::membrane_background_pressure).
  // Off: by the walls it acted as an adhesion and moved the coupled ΔP_c from (8.2, 9.1) Pa to
  // (6.4, 7.3) Pa at d = 0.3 R0, the static threshold there being 9.15 Pa (docs/results.md).
  bool membrane_background_pressure = false;
  // The cytoplasm's density: by continuity alone (false), or relaxed after every step towards an SPH
  // volume Σ m/ρ in its start ratio to the volume the membrane encloses (true). By continuity
  // the coarse cell's cytoplasm drifted 3.6 % denser while it entered the funnel, its enclosed
  // volume held to 0.4 %: a pressure of 7.8 ΔP that no compression of the cell carries
  // (docs/results.md, "The rounded tip at d = 0.3 R0"). The gap is relaxed over τ = μ_out R0/G_s, not
  // closed at every step: closed at once, it ties the cytoplasm's pressure to the enclosed volume with
  // c²ρ0 and no lag, and the coarse cell shook itself apart within 0.015 s (strain 1.0).
  bool cytoplasm_density_from_volume = false;
  // Fluid–wall safety repulsion (not in the paper): plasma squeezed between the cell and a
  // wall at T = 3 µm was pushed into the wall (guard particle_in_wall at d = 0.15 R0).
  // Range fluid_wall_range_over_d·d (below the lattice's own d/2 distance from
  // planar walls, so a resting lattice feels nothing there), k = fluid_wall_stiffness_over_load · ΔP d.
  // A cell blocked at low ΔP lies on the taper's walls for 10⁵ steps with plasma particles caught
  // in the 0.1 µm film between membrane and wall. The membrane's elastic tension, which presses
  // that film at the taper's corner, scales with G_s, not ΔP: at 10 ΔP d alone one such particle
  // was pushed into the wall and the cell blew up (guards mach and membrane_stretch in 5 of 12
  // points of a d = 0.3 R0 sweep). Hence the floor below: k =
  // max(10 ΔP, 75 G_s/R0) d, which is 10 ΔP d above ΔP = 7.5 G_s/R0 (9.6 Pa healthy). Uniformly
  // stiffer springs (30–100 ΔP d) also stopped the blow-up but roughened a fast passage and moved
  // the narrow pore's threshold (docs/results.md). k ramps with the body force
  // (cell_run.cpp), as ΔP does.
  double fluid_wall_range_over_d = 0.3;
  double fluid_wall_stiffness_over_load = 10.0;
  // Fluid–membrane barrier (membrane_barrier.hpp): range barrier_range_over_d·d (below the
  // d/2 clearance the setup leaves, so the resting cell feels nothing),
  // k = barrier_stiffness_over_load · ΔP d (see the fluid–wall one for its value). 0: off.
  double barrier_range_over_d = 0.3;
  double barrier_stiffness_over_load = 10.0;
  // Floor on both fluid springs (fluid–wall and barrier): k ≥ fluid_spring_floor_over_gs_r0 ·
  // (G_s/R0) d (see above). Both terms scale with G_s and ΔP together, as the scaling law ΔP_c = (G_s/R0) F requires.
  double fluid_spring_floor_over_gs_r0 = 75.0;
  // Background pressure p_b = background_over_dp · ΔP (suppresses the tensile instability;
  // it also sets how strongly the particle arrangement resists rearrangement).
  double background_over_dp = 1.0;
  // Mach number of the pressure criterion of the sound speed, c ≥ √(ΔP/ρ)/Ma_p (the density
  // varies by ≈ Ma_p² under ΔP); the scene's mach-max when that is lower. Why below the 0.1 of
  // Morris et al.: at Ma_p = 0.1 the cell drifts through the chamber 10 % slower than at higher c,
  // at 0.05 within 0.5 % (docs/results.md, "Sound speed of the coupled run"). Where the viscous
  // balance asks a higher c (the explicit step on the default scene at d ≤ 0.2 R0) it costs nothing.
  double pressure_mach = 0.05;
  // Peak-velocity margin for the sound speed (a passing cell moves the fluid faster locally).
  double velocity_margin = 2.0;
};

// Everything of the assembled system but the fluid solver: plain values, so a copy (the warm
// start) cannot miss a field.
struct CellInFunnelState {
  Funnel funnel;
  MembraneModel membrane;
  WallRepulsionParams wall;          // membrane–wall (paper)
  WallRepulsionParams fluid_wall;    // fluid–wall safety net
  MembraneBarrierParams barrier;     // fluid–membrane barrier
  std::vector<std::uint32_t> vertex_id;  // SPH particle id of membrane vertex k
  Vec3List x_m;                          // membrane positions, unwrapped in x
  Vec3List v_m;
  std::vector<double> mass_kg;           // membrane particle masses
  double spacing_m = 0, h_m = 0, rho0_kg_per_m3 = 0, g_m_per_s2 = 0, u_estimate_m_per_s = 0;
  std::size_t plasma = 0, cytoplasm = 0, walls = 0;
  double cytoplasm_volume_ratio = 0;     // Σ_cytoplasm m/ρ0 over the enclosed volume, at the start

  CellInFunnelState(const Funnel& f, const MembraneModel& m) : funnel(f), membrane(m) {}
};

struct CellInFunnel : CellInFunnelState {
  std::unique_ptr<sph::FluidSolver> fluid;

  CellInFunnel(const Funnel& f, const MembraneModel& m) : CellInFunnelState(f, m) {}
  // Deep copy (the fluid solver included): the state a warm start continues from.
  CellInFunnel(const CellInFunnel& o) : CellInFunnelState(o), fluid(std::make_unique<sph::FluidSolver>(*o.fluid)) {}
  CellInFunnel& operator=(const CellInFunnel&) = delete;
  WallRepulsion repulsion() const { return WallRepulsion(funnel, wall); }
  // Centre of the cell (mean of the vertices), unwrapped.
  Vec3 centre_m() const;
};

std::unique_ptr<CellInFunnel> build_cell_in_funnel(const Scene& scene, const CouplingOptions& options);

// Everything that follows ΔP: the body force g (ΔP = ρ g L), the background pressure and the
// ΔP-dependent repulsion stiffnesses. Used at build time and when a warm start changes ΔP.
void set_driving_pressure(CellInFunnel& sys, const MembraneParams& membrane, const CouplingOptions& options,
                          double dp_pa);

// Relaxes the cytoplasm's densities, all by one factor, towards Σ m/ρ over it = cytoplasm_volume_ratio ×
// the membrane's enclosed volume (CouplingOptions::cytoplasm_density_from_volume): the factor that
// would close the gap, raised to `fraction` (dt over the relaxation time). Mass is untouched.
void hold_cytoplasm_to_enclosed_volume(CellInFunnel& sys, double fraction);

// Moves the cell rigidly by `delta_m`: its membrane particles and the cytoplasm, velocities kept;
// the plasma stays. The probe of a resting cell (RunOptions::block_probe_m) uses it.
void shift_cell(CellInFunnel& sys, const Vec3& delta_m);

}  // namespace pcrit
