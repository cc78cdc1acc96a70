#pragma once
// Young–Laplace baseline of Ma et al., paper Eq. (1), with the convention below:
// the cell is a liquid drop of constant cortical tension T_c. One function holds the
// convention; everything else (model, fit) calls it.
#include <string>
#include <vector>

#include "calibration/critical_pressure_model.hpp"
#include "calibration/measurements.hpp"

namespace pcrit::calib {

// Curvature difference (1/R_a − 1/R_b) [1/m] of Eq. (1), with 1/R = sum of principal curvatures:
//   front, plugging the pore of width w and thickness T: principal radii w/2 and T/2, so
//     1/R_a = 2/w + 2/T;
//   rear, unconfined, a spherical cap of radius R_b,rear (default R0): 1/R_b = 2/R_b,rear.
// Check: T = 3 µm, w = 2.4 µm, R0 = 3.9 µm gives 1.5 − 0.5128 = 0.9872 µm⁻¹, so the paper's
// ΔP_c = 4.56 Pa ⇔ T_c = 4.56 / 0.9872e6 = 4.62 µN/m (≈ 4.6 µN/m).
// A pore so wide that the front is flatter than the rear gives a non-positive value.
double young_laplace_curvature_per_m(double t_m, double w_m, double rear_radius_m);

// ΔP_c = T_c (1/R_a − 1/R_b), Eq. (1).
double young_laplace_dp_c_pa(double tension_n_per_m, double t_m, double w_m, double rear_radius_m);

// Model form: ignores G_s and κ (the baseline knows only a tension).
class YoungLaplaceModel final : public CriticalPressureModel {
 public:
  YoungLaplaceModel(double tension_n_per_m, double rear_radius_m)
      : tension_n_per_m_(tension_n_per_m), rear_radius_m_(rear_radius_m) {}
  std::string name() const override { return "young-laplace"; }
  Prediction predict(const DesignPoint& p) const override;
  bool depends_on_moduli() const override { return false; }
  double tension_n_per_m() const { return tension_n_per_m_; }

 private:
  double tension_n_per_m_;
  double rear_radius_m_;
};

// Weighted least-squares fit of T_c to one group: ΔP_i = T_c k_i is linear in T_c, so
// T_c = Σ k_i y_i/σ_i² / Σ k_i²/σ_i², standard error 1/√(Σ k_i²/σ_i²) (σ_i taken as the
// known measurement SDs), 95 % interval T_c ± 1.96 se.
struct YoungLaplaceFit {
  std::string group;
  int n_points = 0;
  double tension_n_per_m = 0.0;
  double tension_se_n_per_m = 0.0;
  double tension_ci95_n_per_m[2] = {0.0, 0.0};
  double wrss = 0.0;  // Σ ((T_c k_i − y_i)/σ_i)²
  // The same interval widened by √(χ²/(n−1)) where that exceeds 1: where the baseline misfits
  // the data (χ² ≫ n − 1) the σ-only interval understates the uncertainty of T_c.
  double tension_ci95_scaled_n_per_m[2] = {0.0, 0.0};
  double reduced_chi2 = 0.0;
  std::vector<double> residuals_pa;
};
YoungLaplaceFit fit_young_laplace(const std::vector<Measurement>& data, double rear_radius_m);

}  // namespace pcrit::calib
