#pragma once
// Adapter from the SPH bisection (solver/critical/) to the calibration interface: a
// DesignPoint overrides T, w, G_s, κ of a base scene and the supplied function computes ΔP_c
// for that scene. Without a function (an empty SceneCriticalPressure) the CLI refuses
// `--model sph` with exit 2 (sph_model_available() is false) instead of inventing a number.
#include <functional>

#include "calibration/critical_pressure_model.hpp"
#include "solver/scene/scene.hpp"

namespace pcrit::calib {

using SceneCriticalPressure = std::function<double(const Scene&)>;

// (Also the adapter for any other scene-level model, e.g. the quasi-static push, under its name.)
class SphCriticalPressureModel final : public CriticalPressureModel {
 public:
  SphCriticalPressureModel(Scene base, SceneCriticalPressure dp_c_of_scene, std::string name = "sph");
  std::string name() const override { return name_; }
  Prediction predict(const DesignPoint& p) const override;
  // The scene one DesignPoint asks the SPH model about.
  Scene scene_for(const DesignPoint& p) const;

 private:
  Scene base_;
  SceneCriticalPressure dp_c_of_scene_;
  std::string name_;
};

// The ΔP_c-of-a-scene function of this build: critical_pressure() over coupled runs.
SceneCriticalPressure built_in_sph_critical_pressure();
// The same over the quasi-static membrane push (loading steps of 1.56 G_s/R0: 2 Pa at the paper's
// G_s, as the shipped table).
SceneCriticalPressure quasi_static_critical_pressure();
inline bool sph_model_available() { return static_cast<bool>(built_in_sph_critical_pressure()); }
inline constexpr const char* kSphNotBuiltMessage =
    "--model sph: the SPH critical-pressure model is not built into this version of pcrit (no "
    "critical-pressure function of a scene is linked); use --model surrogate or young-laplace";

}  // namespace pcrit::calib
