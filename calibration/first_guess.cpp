#include "calibration/first_guess.hpp"

#include <memory>

#include "calibration/surrogate_model.hpp"

namespace pcrit::calib {

std::function<double(const Scene&)> first_guess_from_table(SurrogateTable table, double scale,
                                                           std::function<void(const std::string&)> warn) {
  auto shared = std::make_shared<const SurrogateTable>(std::move(table));
  return [shared, scale, warn](const Scene& s) {
    // The model is a few splines over the table: cheap enough to build per scene, and R0 is the scene's.
    SurrogateModel model(*shared, s.membrane.shape.r0_m);
    if (warn) model.set_warning_sink([&](const std::string& m) { warn("first guess: " + m); });
    return scale * model.dp_c_pa({s.geometry.t_m, s.geometry.w_m, s.membrane.gs_n_per_m, s.membrane.kappa_j});
  };
}

}  // namespace pcrit::calib
