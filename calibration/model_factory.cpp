#include "calibration/model_factory.hpp"

#include "calibration/default_table.hpp"
#include "calibration/sph_model.hpp"
#include "calibration/surrogate_model.hpp"
#include "calibration/surrogate_set.hpp"
#include "calibration/young_laplace.hpp"
#include "solver/common/errors.hpp"

namespace pcrit::calib {

std::vector<SurrogateSet::Member> surrogate_tables(const ModelChoice& c) {
  if (c.table_paths.empty()) return {{std::string(kDefaultTableName) + " (built in)", default_surrogate_table()}};
  std::vector<SurrogateSet::Member> members;
  for (const auto& path : c.table_paths) members.push_back({path, load_surrogate_table(path)});
  return members;
}

std::unique_ptr<CriticalPressureModel> make_model(const ModelChoice& c, const Scene& scene) {
  const double r0_m = scene.membrane.shape.r0_m;
  if (c.name == "surrogate") {
    std::vector<SurrogateSet::Member> members = surrogate_tables(c);
    if (members.size() == 1) return std::make_unique<SurrogateModel>(std::move(members.front().table), r0_m);
    return std::make_unique<SurrogateSet>(std::move(members), r0_m);
  }
  if (c.name == "young-laplace") {
    if (!(c.tension_n_per_m > 0.0))
      throw InputError("--tension-n-per-m: required with --model young-laplace, a cortical tension in (0, 1] N/m");
    return std::make_unique<YoungLaplaceModel>(c.tension_n_per_m, c.rear_radius_m > 0.0 ? c.rear_radius_m : r0_m);
  }
  if (c.name == "sph") {
    SceneCriticalPressure fn = built_in_sph_critical_pressure();
    if (!fn) throw InputError(kSphNotBuiltMessage);
    return std::make_unique<SphCriticalPressureModel>(scene, std::move(fn));
  }
  if (c.name == "quasi-static")
    return std::make_unique<SphCriticalPressureModel>(scene, quasi_static_critical_pressure(), "quasi-static");
  throw InputError("--model: '" + c.name + "' is not one of surrogate, sph, quasi-static, young-laplace");
}

}  // namespace pcrit::calib
