#pragma once
// Builds the CriticalPressureModel a subcommand's --model names, so every subcommand
// accepts the same model names with the same rules.
#include <memory>
#include <string>
#include <vector>

#include "calibration/critical_pressure_model.hpp"
#include "solver/scene/scene.hpp"

namespace pcrit::calib {

struct ModelChoice {
  std::string name = "surrogate";  // surrogate | sph | quasi-static | young-laplace
  std::vector<std::string> table_paths;  // surrogate: the F table(s) (CSV); several = a SurrogateSet
  double tension_n_per_m = 0.0;    // young-laplace: cortical tension T_c (0 = not given)
  double rear_radius_m = 0.0;      // young-laplace: rear radius (0 = R0 of the scene)
};

// Throws InputError naming the option: unknown model, --table missing or bad, --tension
// missing, or `sph` in a build where the SPH model is not wired (kSphNotBuiltMessage).
std::unique_ptr<CriticalPressureModel> make_model(const ModelChoice& choice, const Scene& base_scene);

}  // namespace pcrit::calib
