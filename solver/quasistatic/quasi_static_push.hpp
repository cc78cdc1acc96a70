#pragma once
// Quasi-static push of the cell through the funnel, membrane only (no fluid): an independent
// reference for what the membrane model alone (paper Eqs. 2–6 + the membrane–wall repulsion)
// needs to pass the constriction, free of every SPH choice.
//
// The fluid is replaced by the pressure field of a cell that plugs the channel: upstream of the
// seal the plasma is at ΔP, downstream at 0, the cytoplasm's pressure is the volume penalty's.
// The seal x_s is the most downstream point at which the membrane touches both side walls
// (side gap < r_c + seal margin: a film thinner than that is taken not to drain). At a given ΔP
// the membrane (E_m + wall repulsion + the load −ΔP ∇V_up(x_s), upstream_volume.hpp) is brought to
// an equilibrium (EquilibriumSolver below): blocked when one is found with the cell still
// plugging the pore; passed when the whole cell is downstream of the tip, or past the tip and no
// longer plugging it. ΔP is raised in steps from the previous equilibrium (quasi-static
// loading, solver/critical/quasi_static_evaluator.hpp) and ΔP_c found by the same bracketed
// bisection as for the coupled run.
#include <optional>
#include <vector>

#include "solver/common/types.hpp"
#include "solver/coupling/wall_repulsion.hpp"
#include "solver/geometry/funnel.hpp"
#include "solver/membrane/membrane_model.hpp"
#include "solver/quasistatic/edge_wall_contact.hpp"
#include "solver/quasistatic/sealed_pressure.hpp"
#include "solver/scene/scene.hpp"

namespace pcrit {

// How an equilibrium at one ΔP is found.
//  Lbfgs: minimise one potential, E_m + E_wall + Π_p with the sealed-pressure work Π_p of
//         sealed_pressure.hpp (the seal a smooth function of the shape, the contact weight from the
//         continuous distance to the side walls), by NLopt L-BFGS with analytic gradients. A blocked
//         state is a local minimum: the static threshold is where the loading path loses it.
//  Fire:  damped dynamics with the seal re-read from the shape at every step (a follower load),
//         the contact weight from the funnel's half-width at the vertex's x; kept as the reference
//         the static threshold is checked against.
enum class EquilibriumSolver { Lbfgs, Fire };
const char* to_string(EquilibriumSolver s);

// What FIRE relaxes. Follower: the load above. Potential: −∇Π of the L-BFGS potential, its wall at the
// same fixed load (an independent solver on the same energy). PotentialWithoutSealPush: that force less
// the push ΔP (A_cell − A_ch) ∇s on the seal line (no longer a gradient; a diagnostic of that term).
enum class FireLoad { Follower, Potential, PotentialWithoutSealPush };
const char* to_string(FireLoad l);

inline constexpr double kStaticFilmM = 0.005e-6;  // r_c of the static threshold [m]
// The fixed wall load [G_s/R0] of a static push at the coupled run's 0.1 µm film, where its plateau was
// measured (50–3200 G_s/R0 within 0.6 %; docs/results.md, "What moves the static threshold").
inline constexpr double kCoupledFilmWallLoadOverGsPerR0 = 200.0;

struct QuasiStaticOptions {
  EquilibriumSolver solver = EquilibriumSolver::Lbfgs;
  // The contact of the static threshold: the coupled run's rule with a 5 nm film, 1.8 % above the
  // exact-contact limit r_c → 0 (docs/model.md, §8). The coupled run keeps its 0.1 µm (§6).
  MembraneWallRule wall{.max_range_m = kStaticFilmM};
  int wall_points_per_edge = 0;         // side-wall contact also at this many points of each edge
                                        //   (edge_wall_contact.hpp)
  double seal_margin_over_d = 0.25;     // side gap counted as sealed: r_c + margin
  double step_width_over_d = 0.25;      // smoothing of the pressure step (upstream_volume.hpp)
  double residual_over_gs_d = 1e-3;     // equilibrium: largest vertex residual < this · G_s d
  double max_volume_change = 0.05;      // |V/V0 − 1| beyond this: NumericalError "volume_drift"
  double unplugged_volume_fraction = 0.01;  // passed also when the front is past the tip and
                                            //   less than this part of V lies upstream of the seal
  int max_evaluations = 300000;         // FIRE steps or L-BFGS evaluations per ΔP; more: "undecided"
  double seal_softness_over_d = 0.05;   // L-BFGS: of the smooth max/min that define the seal
  double wall_load_over_gs_per_r0 = 20.0;  // L-BFGS: k_w from this fixed pressure [G_s/R0] in place of
                                           //   ΔP, so that the loading path is one family of potentials
  int stall_window = 50000;             // blocked also when the centroid moves less than
  double stall_over_d = 0.01;           //   stall_over_d · d over stall_window FIRE steps
  double dp_step_pa = 0.5;              // loading increment (quasi_static_evaluator.hpp)
  FireLoad fire_load = FireLoad::Follower;
  // The loading path's start: empty, the unloaded cell slid to the taper's walls; or these vertex
  // positions of the scene's mesh (e.g. a coupled run's blocked cell, to ask whether the static
  // energy holds it there).
  Vec3List start_x_m;
};

enum class QuasiStaticOutcome { Blocked, Passed, Undecided };
const char* to_string(QuasiStaticOutcome o);

struct QuasiStaticState {
  double dp_pa = 0.0;
  QuasiStaticOutcome outcome = QuasiStaticOutcome::Blocked;
  Vec3List x_m;                  // equilibrium (blocked) or last state
  double seal_x_m = 0.0;         // x_s
  double front_x_m = 0.0, rear_x_m = 0.0;
  double upstream_volume_fraction = 1.0;  // V_up(x_tip) / V
  MembraneEnergies energies;
  double wall_energy_j = 0.0;
  double max_strain = 0.0;       // largest |L/L0 − 1| over the springs
  double area_change = 0.0, volume_change = 0.0;
  int evaluations = 0;
  bool stalled = false;          // blocked by the stagnation test, not the residual test
};

class QuasiStaticPush {
 public:
  QuasiStaticPush(const Scene& scene, const QuasiStaticOptions& options);

  // The relaxed cell moved along x until its rim touches the taper's side walls.
  const Vec3List& start_m() const { return start_; }
  // Equilibrium at ΔP from x0 (quasi-static: x0 should be the equilibrium of a lower ΔP);
  // budget_factor scales the FIRE step budget (max_evaluations; undecided beyond it).
  QuasiStaticState solve(double dp_pa, const Vec3List& x0_m, double budget_factor = 1.0) const;

  // Seal x_s of a shape (none if the membrane does not touch both side walls).
  std::optional<double> seal_x_m(const Vec3List& x) const;
  // FIRE's contact weight: 1 where a vertex touches a side wall (within r_c), 0 beyond r_c + seal
  // margin, from the half-width at its x (the L-BFGS seal's is SealedPressure::contact_weight).
  double contact_weight(const Vec3& p) const;
  const Funnel& funnel() const { return funnel_; }
  const MembraneModel& membrane() const { return model_; }
  double wall_range_m() const { return wall_.range_m; }

 private:
  QuasiStaticState relax_fire(double dp_pa, const Vec3List& x0_m, double budget_factor) const;
  QuasiStaticState minimise_sealed_potential(double dp_pa, const Vec3List& x0_m, double budget_factor) const;
  void describe(QuasiStaticState& s, const WallRepulsion& repulsion, const EdgeWallContact& edges) const;
  // The potential Π's seal and fixed wall (L-BFGS, or FIRE on −∇Π), not the follower load's.
  bool on_potential() const;
  WallRepulsionParams wall_at(double dp_pa) const;  // the repulsion with its stiffness at ΔP (FIRE) or fixed (L-BFGS)

  Funnel funnel_;
  MembraneModel model_;
  QuasiStaticOptions o_;
  double d_;
  WallRepulsionParams wall_;  // stiffness set per ΔP
  Vec3List start_;
  SealedPressure sealed_;
};

}  // namespace pcrit
