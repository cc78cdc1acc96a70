#pragma once
// The weighted objective every fit of (G_s, κ) shares (Ceres, NLopt, profiles):
// parameters u = ln G_s and v = ln κ̂ with κ̂ = κ/(G_s R0²) — logarithms because both are
// positive and span decades; κ̂ rather than κ because the model is defined on a box of κ̂
// (the table's range), so the bounds are a plain box. Residual r_i = (ΔP_model − ΔP_i)/σ_i,
// χ² = Σ r_i².
#include <vector>

#include "calibration/critical_pressure_model.hpp"
#include "calibration/measurements.hpp"

namespace pcrit::calib {

struct FitBounds {
  double ln_gs_lo, ln_gs_hi;
  double ln_kappa_hat_lo, ln_kappa_hat_hi;
};

class WeightedObjective {
 public:
  WeightedObjective(const CriticalPressureModel& model, std::vector<Measurement> data, double r0_m)
      : model_(model), data_(std::move(data)), r0_m_(r0_m) {}

  std::size_t size() const { return data_.size(); }
  const std::vector<Measurement>& data() const { return data_; }
  double r0_m() const { return r0_m_; }
  const CriticalPressureModel& model() const { return model_; }

  DesignPoint point(std::size_t i, double ln_gs, double ln_kappa_hat) const;
  double model_dp_pa(std::size_t i, double ln_gs, double ln_kappa_hat) const;
  double residual(std::size_t i, double ln_gs, double ln_kappa_hat) const;
  double chi2(double ln_gs, double ln_kappa_hat) const;
  double kappa_j(double ln_gs, double ln_kappa_hat) const;

  // Default box: κ̂ within the model's range (or [1e-4, 1e-1]); G_s within a factor 50 of
  // the closed-form start.
  FitBounds default_bounds(double ln_gs_start) const;
  // Start for ln G_s at fixed κ̂: the model is ∝ G_s at fixed κ̂ (ΔP_c = (G_s/R0) F(T/R0, w/R0, κ̂)), so the
  // weighted least-squares G_s is one division: G = Σ y f/σ² / Σ f²/σ², f = ΔP_model/G_s.
  double start_ln_gs(double ln_kappa_hat) const;

 private:
  const CriticalPressureModel& model_;
  std::vector<Measurement> data_;
  double r0_m_;
};

// Information criteria for Gaussian errors of known σ: −2 ln L = χ² + const, so
// AIC = χ² + 2k and BIC = χ² + k ln n (the same constant dropped for every model).
struct InformationCriteria {
  double wrss = 0.0, aic = 0.0, bic = 0.0;
  int n_params = 0;
};
InformationCriteria information_criteria(double wrss, int n_points, int n_params);

}  // namespace pcrit::calib
