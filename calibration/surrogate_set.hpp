#pragma once
// Several surrogate tables behind one model, e.g. the d = 0.2 R0 narrow-pore table (w 1.7–2.0 µm)
// beside the d = 0.3 R0 table (w 2.4–3.2 µm), which cannot resolve w < 2 d (docs/model.md
// "Tables of different resolution"). Each query is answered by one table, never by a blend:
// the finest table whose (T/R0, w/R0) rectangle holds it; when none does, the table nearest in
// (T/R0, w/R0), clamped and with its warning. Blending across tables would hide the step
// between resolutions (≥ 19 % where it was measured), so the answer changes table at a seam,
// and source_at() names the table so a fit can say when its points straddle one.
#include <memory>
#include <string>
#include <vector>

#include "calibration/critical_pressure_model.hpp"
#include "calibration/surrogate_model.hpp"

namespace pcrit::calib {

// d/R0 from a table's `resolution` provenance line ("d/R0 = 0.300, …"); NaN if it states none
// (e.g. a closed-form stand-in).
double table_d_over_r0(const SurrogateTable& table);

class SurrogateSet final : public CriticalPressureModel {
 public:
  struct Member {
    std::string label;  // what notes and fits call it (the file's path)
    SurrogateTable table;
  };
  // Orders the tables finest first (stable; a table without a resolution goes last). Throws
  // InputError when they come from different models (provenance `source`) or share no κ̂.
  SurrogateSet(std::vector<Member> members, double r0_m);

  std::string name() const override { return "surrogate"; }
  Prediction predict(const DesignPoint& p) const override;
  // The κ̂ range every table covers (a fit keeps κ̂ inside it).
  std::optional<KappaHatRange> kappa_hat_range() const override;
  std::string censored_at(double t_m, double w_m) const override;
  std::string source_at(double t_m, double w_m) const override;

  // Index (in members(), finest first) of the table that answers at (T, w).
  std::size_t member_at(double t_m, double w_m) const;
  std::size_t size() const { return models_.size(); }
  const std::string& label(std::size_t i) const { return labels_[i]; }
  double d_over_r0(std::size_t i) const { return d_over_r0_[i]; }

 private:
  std::vector<std::string> labels_;
  std::vector<double> d_over_r0_;
  std::vector<std::unique_ptr<SurrogateModel>> models_;
  double r0_m_;
};

}  // namespace pcrit::calib
