#pragma once
// ΔP_c of one cell with its mesh in several orientations about the cell's axis of symmetry.
//
// At a fixed spacing d the threshold depends on where the vertices sit against the walls (rows of
// vertices catch and slip as they slide over them), so one orientation gives one sample of that
// scatter. The replicas' mean is the estimate; their spread is the mesh's share of the error at this
// d (docs/model.md, "The static threshold").
#include <nlohmann/json.hpp>
#include <vector>

#include "solver/critical/critical_pressure.hpp"

namespace pcrit {

struct ReplicatedCritical {
  std::vector<double> rotation_deg;
  std::vector<CriticalResult> runs;
  double mean_pa = 0.0;   // over the converged replicas
  double sd_pa = 0.0;     // their sample standard deviation (0 with one)
  double error_pa = 0.0;  // standard error of the mean, sd/√n (0 with one)
  int converged = 0;      // replicas with a converged bracket
};

// The geodesic mesh is symmetric under a half turn about z and mirrored in x and y, and the funnel in
// y, so turns in [0°, 90°] are its distinct orientations: replica k is turned by k · 90°/count.
double replica_rotation_deg(int k, int count);

// Replica k runs the bisection on the scene with its cell turned by replica_rotation_deg(k, count)
// more (Scene::cell_turn_deg); replicas after the first start their bracket from the first one's
// ΔP_c, expanding by 1.25.
ReplicatedCritical critical_pressure_replicas(const Scene& scene, const CriticalOptions& options,
                                              const EvaluatorFactory& factory, int count,
                                              const EvaluationCallback& on_evaluation = {});

nlohmann::json to_json(const ReplicatedCritical& r);

}  // namespace pcrit
