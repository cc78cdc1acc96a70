// Young–Laplace baseline (paper Eq. (1)): its curvature convention and exact recovery of T_c.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "calibration/young_laplace.hpp"

using namespace pcrit::calib;

TEST(YoungLaplace, ConventionGivesTheTensionAtThePapersPoint) {
  // 1/R_a = 2/2.4 + 2/3 = 1.5 µm⁻¹, 1/R_b = 2/3.9 µm⁻¹; ΔP_c = 4.56 Pa ⇒ T_c ≈ 4.6 µN/m.
  const double k = young_laplace_curvature_per_m(3e-6, 2.4e-6, 3.9e-6);
  EXPECT_NEAR(k, (1.5 - 2.0 / 3.9) * 1e6, 1e-6);
  EXPECT_NEAR(4.56 / k, 4.619e-6, 0.001e-6);
  EXPECT_NEAR(young_laplace_dp_c_pa(4.619e-6, 3e-6, 2.4e-6, 3.9e-6), 4.56, 1e-3);
  // Falls with T and w; a flatter rear (larger R_b) raises ΔP_c.
  EXPECT_LT(young_laplace_curvature_per_m(3.6e-6, 2.4e-6, 3.9e-6), k);
  EXPECT_LT(young_laplace_curvature_per_m(3e-6, 3.0e-6, 3.9e-6), k);
  EXPECT_GT(young_laplace_curvature_per_m(3e-6, 2.4e-6, 5e-6), k);
}

TEST(YoungLaplace, RecoversTensionExactlyFromItsOwnData) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> ut(2.6e-6, 4e-6), uw(1.7e-6, 3.2e-6), us(0.1, 0.5);
  const double tc = 4.6e-6;
  std::vector<Measurement> data;
  for (int i = 0; i < 30; ++i) {
    Measurement m;
    m.t_m = ut(rng);
    m.w_m = uw(rng);
    m.dp_c_pa = young_laplace_dp_c_pa(tc, m.t_m, m.w_m, 3.9e-6);
    m.sigma_pa = us(rng);
    m.group = "g";
    data.push_back(m);
  }
  const YoungLaplaceFit f = fit_young_laplace(data, 3.9e-6);
  EXPECT_NEAR(f.tension_n_per_m / tc, 1.0, 1e-12);
  EXPECT_LT(f.wrss, 1e-20);
  EXPECT_LT(f.tension_ci95_n_per_m[0], tc);
  EXPECT_GT(f.tension_ci95_n_per_m[1], tc);
  // Standard error from the weights: 1/√Σ(k/σ)².
  double s = 0.0;
  for (const auto& m : data) s += std::pow(young_laplace_curvature_per_m(m.t_m, m.w_m, 3.9e-6) / m.sigma_pa, 2);
  EXPECT_NEAR(f.tension_se_n_per_m, 1.0 / std::sqrt(s), 1e-20);
}

TEST(YoungLaplace, IntervalCoversTheTruthAtTheNominalRate) {
  // 200 noisy data sets (σ = 0.2 Pa Gaussian): the 95 % interval must cover T_c in 95 ± 3.5 % of them.
  std::mt19937 rng(11);
  std::normal_distribution<double> noise(0.0, 0.2);
  std::uniform_real_distribution<double> ut(2.6e-6, 4e-6), uw(1.7e-6, 3.2e-6);
  const double tc = 4.6e-6;
  int covered = 0;
  for (int rep = 0; rep < 200; ++rep) {
    std::vector<Measurement> data;
    for (int i = 0; i < 20; ++i) {
      Measurement m;
      m.t_m = ut(rng);
      m.w_m = uw(rng);
      m.dp_c_pa = young_laplace_dp_c_pa(tc, m.t_m, m.w_m, 3.9e-6) + noise(rng);
      m.sigma_pa = 0.2;
      data.push_back(m);
    }
    const auto f = fit_young_laplace(data, 3.9e-6);
    covered += f.tension_ci95_n_per_m[0] <= tc && tc <= f.tension_ci95_n_per_m[1];
  }
  EXPECT_GE(covered, 183);
  EXPECT_LE(covered, 197);
}

TEST(YoungLaplace, MisfitWidensTheScaledInterval) {
  // Data with a w-dependence YL cannot follow: χ²/(n−1) ≫ 1 widens the scaled interval by √χ²_red.
  std::vector<Measurement> data;
  for (int i = 0; i < 10; ++i) {
    Measurement m;
    m.t_m = 3e-6;
    m.w_m = (1.8 + 0.15 * i) * 1e-6;
    m.dp_c_pa = 40.0 * std::exp(-(m.w_m * 1e6));
    m.sigma_pa = 0.05;
    data.push_back(m);
  }
  const auto f = fit_young_laplace(data, 3.9e-6);
  ASSERT_GT(f.reduced_chi2, 4.0);
  const double w0 = f.tension_ci95_n_per_m[1] - f.tension_ci95_n_per_m[0];
  const double w1 = f.tension_ci95_scaled_n_per_m[1] - f.tension_ci95_scaled_n_per_m[0];
  EXPECT_NEAR(w1 / w0, std::sqrt(f.reduced_chi2), 1e-9);
}
