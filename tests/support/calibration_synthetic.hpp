#pragma once
// Synthetic measurements and a κ-sensitive analytic model for the calibration tests.
#include <cmath>
#include <random>
#include <vector>

#include "calibration/critical_pressure_model.hpp"
#include "calibration/measurements.hpp"
#include "calibration/surrogate_table.hpp"

namespace pcrit::calib::test {

inline constexpr double kR0 = 3.9e-6;

// n points uniform over T 2.6–4.0 µm, w 1.7–3.2 µm; σ = 5 % of the truth; relative noise noise_rel.
inline std::vector<Measurement> synthetic(const CriticalPressureModel& model, double gs, double kappa, int n,
                                          double noise_rel, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> ut(2.6e-6, 4.0e-6), uw(1.7e-6, 3.2e-6);
  std::normal_distribution<double> z(0.0, 1.0);
  std::vector<Measurement> data;
  for (int i = 0; i < n; ++i) {
    const double t_m = ut(rng), w_m = uw(rng);
    const double truth = model.predict({t_m, w_m, gs, kappa}).dp_c_pa;
    const double dp_c_pa = truth * (1.0 + noise_rel * z(rng));
    // Aggregate initialisation: assigning "g" to the member trips GCC 12's -Wrestrict false
    // positive (GCC bug 105329) in every test that includes this file.
    data.push_back(Measurement{t_m, w_m, dp_c_pa, 0.05 * truth, "g", "", i + 2});
  }
  return data;
}

// A model with a strong, geometry-dependent κ effect, so κ is identifiable.
class StrongKappaModel final : public CriticalPressureModel {
 public:
  std::string name() const override { return "strong-kappa"; }
  Prediction predict(const DesignPoint& p) const override {
    const double th = p.t_m / kR0, wh = p.w_m / kR0, kh = p.kappa_j / (p.gs_n_per_m * kR0 * kR0);
    return {p.gs_n_per_m / kR0 * std::exp(1.33 / (th * wh)) * (1.0 + 30.0 * kh / (th * wh * th * wh)), 0.0, ""};
  }
  std::optional<KappaHatRange> kappa_hat_range() const override { return KappaHatRange{1e-4, 1e-1}; }
};

// The w nodes [j0, j1] of a table, F × scale, stated at resolution d/R0 = d: the parts of a
// SurrogateSet (tables of different resolution side by side).
inline SurrogateTable w_columns(const SurrogateTable& all, std::size_t j0, std::size_t j1, double scale,
                                const std::string& d) {
  SurrogateTable t;
  t.provenance = {{"source", "test model"}, {"resolution", "d/R0 = " + d + ", bisection tol 0.100"},
                  {"code_version", "t"}, {"command", "t"}};
  t.t_hat = all.t_hat;
  t.kappa_hat = all.kappa_hat;
  t.w_hat.assign(all.w_hat.begin() + static_cast<long>(j0), all.w_hat.begin() + static_cast<long>(j1) + 1);
  for (std::size_t k = 0; k < t.kappa_hat.size(); ++k)
    for (std::size_t i = 0; i < t.t_hat.size(); ++i)
      for (std::size_t j = j0; j <= j1; ++j) t.f.push_back(scale * all.at(i, j, k));
  return t;
}

}  // namespace pcrit::calib::test
