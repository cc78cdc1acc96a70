#pragma once
// SPH particles as plain arrays (structure of arrays), so the pair loops stream through
// memory and vectorise. Particles may be re-sorted for locality (NeighbourList); each
// keeps a stable id, and index_of_id maps it back to its current position in the arrays.
#include <cstdint>
#include <vector>

#include "solver/common/types.hpp"

namespace pcrit::sph {

// Membrane particles are ordinary SPH particles for density, pressure and viscosity (paper
// Fig. 2c), but the coupled run moves them itself; walls are fixed (Adami et al. 2012).
enum class Phase : std::uint8_t { Plasma = 0, Cytoplasm = 1, Membrane = 2, Wall = 3 };

// Bit set of phases, e.g. phase_bit(Phase::Plasma) | phase_bit(Phase::Cytoplasm).
using PhaseMask = std::uint8_t;
constexpr PhaseMask phase_bit(Phase p) { return static_cast<PhaseMask>(1u << static_cast<unsigned>(p)); }
constexpr PhaseMask kFluidPhases = phase_bit(Phase::Plasma) | phase_bit(Phase::Cytoplasm);
constexpr PhaseMask kMovingPhases = kFluidPhases | phase_bit(Phase::Membrane);

struct Particles {
  // State.
  std::vector<double> x, y, z;     // position [m]
  std::vector<double> vx, vy, vz;  // velocity [m/s] (walls: their prescribed velocity)
  std::vector<double> mass_kg, rho_kg_per_m3, p_pa, mu_pa_s;
  std::vector<Phase> phase;
  std::vector<std::uint32_t> id;           // stable id = order of insertion
  std::vector<std::uint32_t> index_of_id;  // id -> current index
  // Rates and per-step work arrays (written by the solver).
  std::vector<double> ax, ay, az;          // acceleration [m/s²]
  std::vector<double> drho_dt;             // continuity rate [kg/m³/s]
  std::vector<double> fx_ext, fy_ext, fz_ext;  // extra force per particle [N], added to m·a (coupler)
  std::vector<double> gvx, gvy, gvz;       // velocity seen by the viscous term (walls: Adami ghost velocity)
  // Kernel-corrected density gradient of the last rate evaluation [kg/m⁴], read by the next
  // one's δ-SPH term (FluidSolver::compute_rates); kept here so a re-sort carries it along.
  std::vector<double> grad_rho_x, grad_rho_y, grad_rho_z;

  std::size_t size() const { return x.size(); }
  // Appends a particle; returns its id.
  std::uint32_t add(const Vec3& pos, const Vec3& vel, double mass, double rho, double mu, Phase ph);
  // Reorders all arrays: new index i holds old particle order[i]; index_of_id is updated.
  void permute(const std::vector<std::uint32_t>& order);

  Vec3 position(std::size_t i) const { return {x[i], y[i], z[i]}; }
  Vec3 velocity(std::size_t i) const { return {vx[i], vy[i], vz[i]}; }
  std::size_t count(PhaseMask mask) const;
};

inline bool in_mask(Phase p, PhaseMask m) { return (m & phase_bit(p)) != 0; }

}  // namespace pcrit::sph
