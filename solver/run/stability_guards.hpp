#pragma once
// Guards against a numerical blow-up: each throws NumericalError naming the
// guard, the step and the particle, so nothing from a broken run is reported as a result.
//   non_finite        NaN or Inf in a position or velocity
//   particle_in_wall  a fluid or membrane particle deeper than `wall_tolerance_over_d`·d in the solid
//   membrane_stretch  a membrane edge longer than `max_edge_ratio` × its rest length
//   area_drift        |A − A0|/A0 above `max_area_error`
//   volume_drift      |V − V0|/V0 above `max_volume_error`
//   mach              a particle faster than `max_mach` × the sound speed (checked every step by the run)
#include "solver/common/types.hpp"
#include "solver/geometry/funnel.hpp"
#include "solver/membrane/membrane_model.hpp"
#include "solver/sph/particles.hpp"

namespace pcrit {

struct GuardLimits {
  double wall_tolerance_over_d = 0.5;
  double max_edge_ratio = 3.0;
  double max_area_error = 0.10;
  double max_volume_error = 0.10;
  double max_mach = 0.5;  // weak compressibility breaks down well before Ma = 1
};

struct MembraneErrors {
  double area_error = 0, volume_error = 0, max_strain = 0;  // relative; strain = max L/L0 − 1
};

MembraneErrors membrane_errors(const MembraneModel& model, const Vec3List& x);

// Throws NumericalError if any guard trips; returns the membrane errors it computed.
MembraneErrors check_guards(long step, const GuardLimits& limits, const Funnel& funnel, double spacing_m,
                            const sph::Particles& particles, const MembraneModel& model, const Vec3List& x_membrane,
                            const Vec3List& v_membrane, bool check_fluid_in_wall);

// The `mach` guard: throws NumericalError if `peak_speed` exceeds max_mach × sound speed, naming
// the fastest moving particle (id, phase, position, distance from the wall) so a blow-up can be
// found. Called every step by the run with the speed it already computed; the search runs only
// when the guard trips.
void check_mach(long step, const GuardLimits& limits, const Funnel& funnel, const sph::Particles& particles,
                double peak_speed_m_per_s, double sound_speed_m_per_s);

}  // namespace pcrit
