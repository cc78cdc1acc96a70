#pragma once
// Builds the CriticalPressureModel a subcommand's --model names, so every subcommand
// accepts the same model names with the same rules.
#include <memory>
#include <string>
#include <vector>

#include "calibration/critical_pressure_model.hpp"
#include "calibration/surrogate_set.hpp"
#include "solver/scene/scene.hpp"

namespace pcrit::calib {

struct ModelChoice {
  std::string name = "surrogate";  // surrogate | sph | quasi-static | young-laplace
  std::vector<std::string> table_paths;  // surrogate: the F table(s) (CSV); several = a SurrogateSet;
                                         //   none = the built-in default (default_table.hpp)
  double tension_n_per_m = 0.0;    // young-laplace: cortical tension T_c (0 = not given)
  double rear_radius_m = 0.0;      // young-laplace: rear radius (0 = R0 of the scene)
};

// The tables a surrogate choice answers from, each with what messages call it: the files named,
// else the built-in default table (labelled "<its repository path> (built in)").
std::vector<SurrogateSet::Member> surrogate_tables(const ModelChoice& choice);

// Throws InputError naming the option: unknown model, a bad --table, --tension missing, or
// `sph` in a build where the SPH model is not wired (kSphNotBuiltMessage).
std::unique_ptr<CriticalPressureModel> make_model(const ModelChoice& choice, const Scene& base_scene);

}  // namespace pcrit::calib
