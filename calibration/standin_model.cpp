#include "calibration/standin_model.hpp"

#include <cmath>

namespace pcrit::calib {

namespace {
constexpr double kA = 1.33, kB = 1.0;
double shape(double t_hat, double w_hat, double kappa_hat) {
  const double x = t_hat * w_hat;
  return std::exp(kA / x) * (1.0 + kB * kappa_hat / (x * x));
}
}  // namespace

double standin_f(double t_hat, double w_hat, double kappa_hat) {
  static const double norm = 3.56 / shape(3.0 / 3.9, 2.4 / 3.9, 0.0026);
  return norm * shape(t_hat, w_hat, kappa_hat);
}

SurrogateTable make_standin_table() {
  SurrogateTable t;
  const double r0_um = 3.9;
  for (int i = 0; i < 8; ++i) t.t_hat.push_back((2.6 + 0.2 * i) / r0_um);    // 2.6 … 4.0 µm
  for (int j = 0; j < 11; ++j) t.w_hat.push_back((1.7 + 0.15 * j) / r0_um);  // 1.7 … 3.2 µm
  t.kappa_hat = {2e-4, 6e-4, 1.6e-3, 4e-3, 1e-2};
  for (double k : t.kappa_hat)
    for (double th : t.t_hat)
      for (double wh : t.w_hat) t.f.push_back(standin_f(th, wh, k));
  t.provenance = {
      {"source", "SYNTHETIC analytic stand-in (calibration/standin_model.cpp), NOT SPH data: for tests and the "
                 "worked example"},
      {"resolution", "none (closed form F = A exp(a/(t w)) (1 + b kappa/(t w)^2), a = 1.33, b = 1)"},
      {"code_version", "calibration stand-in v1"},
      {"command", "unit test StandinTable.ShippedFileMatchesGenerator regenerates it as <gtest TempDir>/calib_standin_synthetic.csv (make_standin_table())"},
      {"r0_um", "3.9"},
  };
  return t;
}

}  // namespace pcrit::calib
