#pragma once
// A fully periodic box of 10³ lattice sites, positions jittered by ±0.1 d, random velocities
// and densities; every third particle is cytoplasm (5× the plasma viscosity). `implicit`: the
// phases whose viscous term is stepped implicitly (SphSettings::implicit_viscosity).
#include <random>

#include "solver/sph/fluid_solver.hpp"

namespace pcrit::sph::testing {

inline FluidSolver periodic_box(unsigned seed, PhaseMask implicit = 0) {
  const double d = 1e-6, h = 1.3 * d;
  Domain dom;
  dom.lo_m = Vec3::Zero();
  dom.hi_m = Vec3::Constant(10 * d);
  dom.periodic = {true, true, true};
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  Particles p;
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j)
      for (int k = 0; k < 10; ++k) {
        const Vec3 r = d * (Vec3(i + 0.5, j + 0.5, k + 0.5) + 0.1 * Vec3(u(rng), u(rng), u(rng)));
        const bool cyto = (i + j + k) % 3 == 0;
        p.add(r, 1e-3 * Vec3(u(rng), u(rng), u(rng)), 1e-15, 1000 * (1 + 0.01 * u(rng)), cyto ? 6e-3 : 1.2e-3,
              cyto ? Phase::Cytoplasm : Phase::Plasma);
      }
  SphSettings s;
  s.h_m = h;
  s.rho0_kg_per_m3 = 1000;
  s.sound_speed_m_per_s = 1.0;
  s.background_pressure_pa = 10;
  s.implicit_viscosity = implicit;
  return FluidSolver(dom, std::move(p), s);
}

}  // namespace pcrit::sph::testing
