#pragma once
// The one interface calibration and design see: ΔP_c(T, w, G_s, κ) (docs/model.md, "One interface for every model").
// Implementations: SurrogateModel (interpolated SPH table), SurrogateSet (several tables of
// different resolution), YoungLaplaceModel (Eq. 1),
// SphCriticalPressureModel (adapter around the SPH bisection of solver/critical/).
// Fits and design run the same code whichever model sits behind this interface.
#include <functional>
#include <optional>
#include <string>

namespace pcrit::calib {

// One question to a model, SI units.
struct DesignPoint {
  double t_m = 3.0e-6;         // channel thickness T
  double w_m = 2.4e-6;         // narrowest width w
  double gs_n_per_m = 5.0e-6;  // membrane shear modulus G_s
  double kappa_j = 2.0e-19;    // membrane bending modulus κ
};

// A model's answer. `outside_distance` > 0 when the point lies outside the model's domain
// (e.g. a surrogate table): then `note` says by how much, per coordinate, and what the model
// returned instead (never a silent extrapolation).
// `censored`: the model has no critical pressure here, only a lower bound (a surrogate table
// cell that holds a node where the cell did not pass without tearing, docs/model.md); dp_c_pa is
// then that bound and `note` names the node.
struct Prediction {
  double dp_c_pa = 0.0;
  double outside_distance = 0.0;  // dimensionless, relative to the domain's span; 0 inside
  std::string note;
  bool censored = false;
  // Whether `note` says something the caller must pass on (outside the domain, or censored).
  bool has_note() const { return outside_distance > 0.0 || censored; }
};

// Range of κ̂ = κ/(G_s R0²) over which a model is defined (fits keep κ̂ inside it).
struct KappaHatRange {
  double lo = 0.0, hi = 0.0;
};

class CriticalPressureModel {
 public:
  using WarningSink = std::function<void(const std::string&)>;
  virtual ~CriticalPressureModel() = default;

  virtual std::string name() const = 0;
  virtual Prediction predict(const DesignPoint& p) const = 0;
  // κ̂ range the model is valid on; nullopt = no limit of its own.
  virtual std::optional<KappaHatRange> kappa_hat_range() const { return std::nullopt; }
  // Whether ΔP_c depends on G_s and κ at all (Young–Laplace does not: it uses a tension).
  virtual bool depends_on_moduli() const { return true; }
  // Whether predictions at this (T, w) are censored for some κ̂ of the model's range (a fit,
  // which moves κ̂, cannot use a measurement there). Empty = never; else says why.
  virtual std::string censored_at(double /*t_m*/, double /*w_m*/) const { return {}; }
  // Which of its parts answers at this (T, w), for a model made of several (a SurrogateSet:
  // tables of different resolution); empty for a model of one part.
  virtual std::string source_at(double /*t_m*/, double /*w_m*/) const { return {}; }

  // predict() and, when the point lies outside the domain or is censored, hand the note to the
  // warning sink (default: standard error).
  double dp_c_pa(const DesignPoint& p) const;
  void set_warning_sink(WarningSink sink) { sink_ = std::move(sink); }

 private:
  WarningSink sink_;
};

}  // namespace pcrit::calib
