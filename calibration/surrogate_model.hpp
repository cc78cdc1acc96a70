#pragma once
// Database surrogate: ΔP_c = (G_s/R0) F(T/R0, w/R0, κ̂), κ̂ = κ/(G_s R0²) (the scaling law), with F
// interpolated in a SurrogateTable by GSL: ln F by Steffen's monotone cubic along w, then along T,
// then along ln κ̂ (linear on an axis of 2 nodes). Monotone because ΔP_c falls with w and T over
// the box, and a bicubic's overshoot between such nodes is a bump no cell has. ln F because F
// rises steeply as w shrinks: its logarithm is far smoother and stays positive. Outside the table the coordinates are clamped
// to the nearest table point and the Prediction says so, with the distance (never a silent
// extrapolation). Censored nodes (surrogate_table.hpp) enter the interpolation at their lower
// bound, and a query whose table cell has a censored corner is a censored Prediction: its value
// is a lower bound, not a critical pressure (docs/model.md says why the cell and not more).
#include <memory>

#include "calibration/critical_pressure_model.hpp"
#include "calibration/surrogate_table.hpp"

namespace pcrit::calib {

class SurrogateModel final : public CriticalPressureModel {
 public:
  SurrogateModel(SurrogateTable table, double r0_m);
  ~SurrogateModel() override;
  SurrogateModel(const SurrogateModel&) = delete;
  SurrogateModel& operator=(const SurrogateModel&) = delete;

  std::string name() const override { return "surrogate"; }
  Prediction predict(const DesignPoint& p) const override;
  std::optional<KappaHatRange> kappa_hat_range() const override;
  std::string censored_at(double t_m, double w_m) const override;

  // Whether (T/R0, w/R0) lies inside the table, by the same rule predict() warns with.
  bool holds(double t_hat, double w_hat) const;
  // F at dimensionless coordinates (no clamping: callers stay inside the table).
  double f(double t_hat, double w_hat, double kappa_hat) const;
  const SurrogateTable& table() const { return table_; }
  double r0_m() const { return r0_m_; }

 private:
  struct Slices;
  // The first censored corner of the table cell holding (t̂, ŵ) on the κ̂ slices [k_lo, k_hi]
  // (a query on a node's coordinate uses that node alone along the axis); "" if none.
  std::string censored_corner(double t_hat, double w_hat, std::size_t k_lo, std::size_t k_hi) const;
  SurrogateTable table_;
  double r0_m_;
  std::vector<double> ln_kappa_;
  std::unique_ptr<Slices> slices_;
};

}  // namespace pcrit::calib
