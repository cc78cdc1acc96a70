#pragma once
// Membrane–wall repulsion (paper: a short-range repulsion when a membrane particle is closer
// than a threshold to the wall; no friction). Potential E = ½ k_w (r_c − s)² for s < r_c,
// s = −sdf the distance from the vertex to the wall, force along the wall normal only.
#include "solver/common/types.hpp"
#include "solver/geometry/funnel.hpp"

namespace pcrit {

struct WallRepulsionParams {
  double range_m = 0.0;            // r_c
  double stiffness_n_per_m = 0.0;  // k_w
};

// How range and stiffness follow the scene: shared by the coupled run and the quasi-static push.
struct MembraneWallRule {
  // r_c: the paper's d, but never more than `rest_gap_fraction` of the gap the undeformed cell
  // leaves to the z walls, so the cell is not squeezed at rest (at T = 3 µm that gap is
  // 0.22 µm < d); never less than `min_range_over_d`·d.
  double range_over_d = 1.0;
  double rest_gap_fraction = 0.9;
  double min_range_over_d = 0.1;
  // k_w = max(stiffness_over_ks · k_s, stiffness_over_load · ΔP d² / r_c): stiff enough to hold
  // the pressure load on a vertex at a fraction of r_c; scales with G_s and ΔP together.
  double stiffness_over_ks = 10.0;
  double stiffness_over_load = 10.0;

  // r_c for a cell at rest at cell_m (its z extent gives the gap to the z walls).
  double range_m(double d, const Funnel& funnel, const Vec3List& cell_m) const;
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
