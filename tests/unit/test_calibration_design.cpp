// Design optimiser against analytic models whose optimum is known.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "calibration/design.hpp"
#include "calibration/standin_model.hpp"
#include "calibration/surrogate_model.hpp"
#include "solver/common/errors.hpp"

using namespace pcrit::calib;

namespace {
// ΔP_c = (G_s/R0) F(T, w), F with one interior maximum at (T0, w0). The separation S increases
// with F (the resolution term weighs less), so S peaks at (T0, w0) too.
class BumpModel final : public CriticalPressureModel {
 public:
  std::string name() const override { return "bump"; }
  Prediction predict(const DesignPoint& p) const override {
    const double dt = (p.t_m - 3.3e-6) / 0.5e-6, dw = (p.w_m - 2.1e-6) / 0.4e-6;
    return {p.gs_n_per_m / 3.9e-6 * (0.5 + 2.0 * std::exp(-(dt * dt + dw * dw))), 0.0, ""};
  }
};
// The bump above, but outside the model's domain (clamped, as a SurrogateSet answers in the gap
// between its tables) for 2.0 < w < 2.2 µm, which holds the bump's peak.
class BumpInAGapModel final : public CriticalPressureModel {
 public:
  std::string name() const override { return "bump-in-a-gap"; }
  Prediction predict(const DesignPoint& p) const override {
    Prediction r = bump_.predict(p);
    if (p.w_m > 2.0e-6 && p.w_m < 2.2e-6) {
      r.outside_distance = 0.1;
      r.note = "in the gap";
    }
    return r;
  }

 private:
  BumpModel bump_;
};
// ΔP_c = G_s c / (T w), c = 10 µm: S rises as T w shrinks, so the pressure limit binds.
class HyperbolicModel final : public CriticalPressureModel {
 public:
  std::string name() const override { return "hyperbolic"; }
  Prediction predict(const DesignPoint& p) const override { return {p.gs_n_per_m * 1e-5 / (p.t_m * p.w_m), 0.0, ""}; }
};
}  // namespace

TEST(Design, FindsTheInteriorOptimumOfAnAnalyticModel) {
  DesignOptions o;
  o.max_dp_pa = 1e3;  // not binding
  const auto r = optimise_design(BumpModel(), o);
  EXPECT_TRUE(r.found_feasible);
  EXPECT_NEAR(r.optimum.t_m, 3.3e-6, 0.01e-6);
  EXPECT_NEAR(r.optimum.w_m, 2.1e-6, 0.01e-6);
  // Analytic S at the peak: F = 2.5, μ = G F / R0, σ_p = CV μ_p (linear in G), σ_res = 0.3/√12.
  const double f = 2.5 / 3.9e-6, mh = o.healthy_gs_n_per_m * f, ms = o.stiff_gs_n_per_m * f;
  const double s = (ms - mh) / std::sqrt(std::pow(0.1 * mh, 2) + std::pow(0.1 * ms, 2) + 0.09 / 12.0);
  EXPECT_NEAR(r.optimum.separation, s, 1e-6 * s);
  EXPECT_EQ(r.map.size(), 41u * 41u);
}

TEST(Design, PressureLimitBindsWhereSeparationKeepsRising) {
  DesignOptions o;
  o.max_dp_pa = 30.0;
  const HyperbolicModel model;
  const auto r = optimise_design(model, o);
  ASSERT_TRUE(r.found_feasible);
  // Optimum on the constraint μ_s + 2σ_s = ΔP_max; there μ_s = ΔP_max / (1 + 2 CV).
  EXPECT_NEAR(r.optimum.constraint_pa, 0.0, 1e-3 * o.max_dp_pa);
  const double ms = o.max_dp_pa / 1.2, mh = ms * o.healthy_gs_n_per_m / o.stiff_gs_n_per_m;
  const double s = (ms - mh) / std::sqrt(std::pow(0.1 * mh, 2) + std::pow(0.1 * ms, 2) + 0.09 / 12.0);
  EXPECT_NEAR(r.optimum.separation, s, 1e-3 * s);
  // No feasible map point beats it.
  for (const auto& e : r.map)
    if (e.feasible()) {
      EXPECT_LE(e.separation, r.optimum.separation * (1 + 1e-9));
    }
}

TEST(Design, RejectsInconsistentOptions) {
  DesignOptions o;
  o.stiff_gs_n_per_m = o.healthy_gs_n_per_m;
  EXPECT_THROW(validate_design_options(o), pcrit::InputError);
  o = DesignOptions();
  o.t_hi_m = o.t_lo_m;
  EXPECT_THROW(validate_design_options(o), pcrit::InputError);
}

TEST(Design, SurrogateOptimumBeatsEveryMapPoint) {
  const SurrogateModel model(make_standin_table(), 3.9e-6);
  DesignOptions o;
  o.stiff_gs_n_per_m = 21e-6;
  o.max_dp_pa = 60.0;
  const auto r = optimise_design(model, o);
  ASSERT_TRUE(r.found_feasible);
  for (const auto& e : r.map)
    if (e.feasible()) {
      EXPECT_LE(e.separation, r.optimum.separation * (1 + 1e-6));
    }
}

TEST(Design, WarnsWhereTheBoxLeavesTheTable) {
  const SurrogateModel model(make_standin_table(), 3.9e-6);
  DesignOptions o;
  o.map_n = 3;
  EXPECT_TRUE(optimise_design(model, o).warnings.empty());  // default box = the table's T, w range
  o.t_hi_m = 5e-6;
  const auto r = optimise_design(model, o);
  ASSERT_FALSE(r.warnings.empty());
  EXPECT_NE(r.warnings[0].find("T/R0"), std::string::npos) << r.warnings[0];
}

TEST(Design, WarnsWhenTheOptimumIsWhereTheModelClamps) {
  DesignOptions o;
  o.map_n = 3;
  EXPECT_TRUE(optimise_design(BumpModel(), o).warnings.empty());
  const auto r = optimise_design(BumpInAGapModel(), o);  // every corner of the box is inside
  ASSERT_NEAR(r.optimum.w_m, 2.1e-6, 0.1e-6);
  ASSERT_EQ(r.warnings.size(), 1u);  // one for the optimum, naming both populations
  const std::string& w = r.warnings[0];
  EXPECT_NE(w.find("the optimum"), std::string::npos) << w;
  EXPECT_NE(w.find("in the gap"), std::string::npos) << w;
  EXPECT_EQ(w.find("in the gap"), w.rfind("in the gap")) << w;  // the shared note once
  char gs[64];
  std::snprintf(gs, sizeof gs, "G_s = %.3g, %.3g N/m", o.healthy_gs_n_per_m, o.stiff_gs_n_per_m);
  EXPECT_NE(w.find(gs), std::string::npos) << w;
}
