#include "calibration/first_guess.hpp"

#include <cmath>
#include <limits>

#include "calibration/surrogate_model.hpp"

namespace pcrit::calib {

TableFirstGuess::TableFirstGuess(SurrogateTable table, double scale, std::function<void(const std::string&)> warn)
    : table_(std::move(table)), scale_(scale), warn_(std::move(warn)) {}

double TableFirstGuess::table_pa(const Scene& s) const {
  // The model is a few splines over the table: cheap enough to build per scene, and R0 is the scene's.
  SurrogateModel model(table_, s.membrane.shape.r0_m);
  if (warn_) model.set_warning_sink([this](const std::string& m) { warn_("first guess: " + m); });
  return model.dp_c_pa({s.geometry.t_m, s.geometry.w_m, s.membrane.gs_n_per_m, s.membrane.kappa_j});
}

TableFirstGuess::Coordinates TableFirstGuess::coordinates(const Scene& s) {
  const double r0 = s.membrane.shape.r0_m;
  return {s.geometry.t_m / r0, s.geometry.w_m / r0,
          std::log10(kappa_hat(s.membrane.kappa_j, s.membrane.gs_n_per_m, r0))};
}

double TableFirstGuess::operator()(const Scene& s) const {
  const Coordinates c = coordinates(s);
  double scale = scale_, best = std::numeric_limits<double>::infinity();
  for (const Learned& l : learned_) {
    const double d = std::hypot(c.t_hat - l.at.t_hat, c.w_hat - l.at.w_hat, c.log_kappa_hat - l.at.log_kappa_hat);
    if (d < best) best = d, scale = l.ratio;  // the first learned wins a tie: the order is the sweep's
  }
  return scale * table_pa(s);
}

void TableFirstGuess::learn(const Scene& s, double dp_c_pa) { learned_.push_back({coordinates(s), dp_c_pa / table_pa(s)}); }

}  // namespace pcrit::calib
