#pragma once
// Quasi-static optical-tweezers stretch of the cell, no fluid (Mills et al. 2004; Dao, Lim &
// Suresh 2003): two beads glued at opposite ends of the cell's diameter along x pull outward
// with force F each; the membrane is solved to mechanical equilibrium at each load.
#include <vector>

#include "solver/membrane/membrane_model.hpp"

namespace pcrit {

struct StretchParams {
  double max_force_n = 200e-12;     // largest bead force F
  int load_steps = 10;              // loads F = k · max/steps, k = 0..steps
  std::vector<double> forces_n;     // explicit increasing loads; when non-empty, replaces the two above
  double contact_diameter_m = 2e-6; // bead–cell contact patch (Mills et al. 2004: ≈ 2 µm)
  // Convergence test: the largest residual force on any vertex, |f_membrane + f_applied|,
  // below this fraction of G_s · d (d the mean edge length).
  double residual_over_gs_d = 1e-4;
  int max_evaluations = 400000;     // per load; exceeding it is a NumericalError
};

struct StretchPoint {
  double force_n = 0.0;
  double axial_m = 0.0;       // extent along the pulling axis x
  double transverse_m = 0.0;  // in-plane extent across it (y; the cell lies in the x–y plane)
  double area_change = 0.0;   // A/A0 − 1 (total mesh area)
  double volume_change = 0.0; // V/V0 − 1
  double max_local_area_change = 0.0;  // largest |A_j/A0_j − 1| over the triangles
  double residual_n = 0.0;    // largest vertex residual force at the returned state
  int evaluations = 0;        // force evaluations used by the solver
};

struct StretchResult {
  std::vector<StretchPoint> points;
  std::vector<int> patch_plus, patch_minus;  // vertex ids under the beads (+x, −x)
  double rest_axial_m = 0.0, rest_transverse_m = 0.0;
  double residual_tolerance_n = 0.0;
  Vec3List final_vertices_m;  // equilibrium shape at the largest load
};

// Vertices within contact_diameter/2 of the rest mesh's extreme vertex along +x (sign > 0) or −x.
std::vector<int> bead_patch(const MembraneMesh& mesh, double contact_diameter_m, int sign);

// Runs the loads in increasing order, each warm-started from the previous equilibrium;
// minimises E_m(x) − Σ f_applied · x with NLopt's L-BFGS. Throws NumericalError
// (guard "stretch-equilibrium", step = load index) if a load does not converge.
StretchResult run_stretch(const MembraneModel& model, const StretchParams& params);

// The unloaded equilibrium of the model (same solver and convergence test, F = 0). With the
// `flat` bending reference this differs from the rest mesh (docs/model.md): a coupled run
// can start from it instead of relaxing inside the fluid.
Vec3List relaxed_shape_m(const MembraneModel& model, const StretchParams& params = {});

// Where a run's cell starts: relaxed_shape_m turned by turn_deg about its axis of symmetry (z, the
// mesh's own axis through the origin) and moved to `centre_m`.
Vec3List start_shape_m(const MembraneModel& model, double turn_deg, const Vec3& centre_m);

}  // namespace pcrit
