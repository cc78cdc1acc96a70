#include "calibration/sph_model.hpp"

#include "solver/common/errors.hpp"
#include "solver/critical/coupled_evaluator.hpp"
#include "solver/critical/quasi_static_evaluator.hpp"

namespace pcrit::calib {

SphCriticalPressureModel::SphCriticalPressureModel(Scene base, SceneCriticalPressure dp_c_of_scene, std::string name)
    : base_(std::move(base)), dp_c_of_scene_(std::move(dp_c_of_scene)), name_(std::move(name)) {
  if (!dp_c_of_scene_) throw InputError(kSphNotBuiltMessage);
}

Scene SphCriticalPressureModel::scene_for(const DesignPoint& p) const {
  Scene s = base_;
  s.geometry.t_m = p.t_m;
  s.geometry.w_m = p.w_m;
  s.membrane.gs_n_per_m = p.gs_n_per_m;
  s.membrane.kappa_j = p.kappa_j;
  return s;
}

Prediction SphCriticalPressureModel::predict(const DesignPoint& p) const {
  return {dp_c_of_scene_(scene_for(p)), 0.0, ""};
}

SceneCriticalPressure scene_critical_pressure(const EvaluatorFactory& factory) {
  // The bisection over the factory's runs with default bisection options; a search that
  // does not converge is a numerical failure, never a number.
  return [factory](const Scene& s) {
    const CriticalResult r = critical_pressure(s, CriticalOptions{}, factory);
    if (!r.converged)
      throw NumericalError("critical_not_converged", static_cast<long>(r.evaluations.size()),
                           "ΔP_c bisection ended with status '" + r.status + "', bracket [" + std::to_string(r.lo_pa) +
                               ", " + std::to_string(r.hi_pa) + "] Pa");
    return r.dp_c_pa;
  };
}

SceneCriticalPressure built_in_sph_critical_pressure() { return scene_critical_pressure(coupled_evaluator_factory({})); }

SceneCriticalPressure quasi_static_critical_pressure() {
  // The loading step in units of G_s/R0: 2 Pa at the paper's G_s = 5 µN/m, R0 = 3.9 µm, the step
  // of the shipped table (data/surrogate/README.md); scaled with G_s/R0 so that the loading path,
  // and with it ΔP_c R0/G_s, depends on (T/R0, w/R0, κ̂) only, as the scaling ΔP_c = (G_s/R0) F requires.
  return [](const Scene& s) {
    QuasiStaticEvaluatorOptions o;
    o.push.dp_step_pa = 2.0 / (5e-6 / 3.9e-6) * s.membrane.gs_n_per_m / s.membrane.shape.r0_m;
    return scene_critical_pressure(quasi_static_evaluator_factory(o))(s);
  };
}

}  // namespace pcrit::calib
