#pragma once
// Membrane–wall repulsion (paper: a short-range repulsion when a membrane particle is closer
// than a threshold to the wall; no friction). Potential E = ½ k_w (r_c − s)² for s < r_c, summed
// over the side walls (s = distance to the funnel's outline) and the z walls (s = T/2 − |z|),
// force along each wall's normal only.
#include "solver/common/types.hpp"
#include "solver/geometry/funnel.hpp"

namespace pcrit {

struct WallRepulsionParams {
  double range_m = 0.0;            // r_c
  double stiffness_n_per_m = 0.0;  // k_w
};

// How range and stiffness follow the scene: shared by the coupled run and the quasi-static push.
struct MembraneWallRule {
  // r_c: the paper's d, but never more than max_range_m, one physical film thickness for every
  // scene. The repulsion narrows the channel by ≈ 2 r_c in T and in w; a range that followed
  // the scene (e.g. the gap the resting cell leaves to the z walls) would narrow thick channels
  // more than thin ones and turn ΔP_c's trend with T around. 0.1 µm: a lubricating film, not a
  // fifth of the pore. With 0.3 µm the 2.4 µm × 3 µm tip acted like 1.8 × 2.4 µm and the
  // membrane-only ΔP_c was 3.4 × higher (docs/results.md). The
  // resting cell (2.30 µm thick) feels no wall down to T = 2.5 µm; thinner, it starts squeezed.
  // A film thinner than d is taken as asked (the contact limit r_c → 0 of docs/results.md), never
  // raised to a floor.
  double range_over_d = 1.0;
  double max_range_m = 0.1e-6;
  // k_w = max(stiffness_over_ks · k_s, stiffness_over_load · ΔP d² / r_c): stiff enough to hold
  // the pressure load on a vertex at a fraction of r_c; scales with G_s and ΔP together.
  double stiffness_over_ks = 10.0;
  double stiffness_over_load = 10.0;

  double range_m(double d) const;
  double stiffness_n_per_m(double ks_n_per_m, double dp_pa, double d, double range_m) const;
};

// Force on one particle at p (zero beyond the range); adds the energy to *energy if given.
Vec3 wall_repulsion_force(const Funnel& funnel, const WallRepulsionParams& w, const Vec3& p, double* energy = nullptr);

class WallRepulsion {
 public:
  WallRepulsion(const Funnel& funnel, const WallRepulsionParams& p) : funnel_(funnel), p_(p) {}
  // Adds the repulsion to f (x unwrapped; the funnel is periodic). Returns the energy [J].
  double operator()(const Vec3List& x, Vec3List& f) const;
  const WallRepulsionParams& params() const { return p_; }

 private:
  const Funnel& funnel_;
  WallRepulsionParams p_;
};

}  // namespace pcrit
