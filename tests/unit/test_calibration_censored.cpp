// Censored nodes of a surrogate table ("no passage without tearing the membrane", docs/model.md):
// the file format, which predictions are censored, and what fits, design, iso-stiffness curves
// and the hold-out check do with them.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "calibration/design.hpp"
#include "calibration/fit_group.hpp"
#include "calibration/isostiffness.hpp"
#include "calibration/standin_model.hpp"
#include "calibration/surrogate_model.hpp"
#include "calibration/surrogate_table.hpp"
#include "calibration/surrogate_validation.hpp"
#include "solver/common/errors.hpp"
#include "tests/support/calibration_synthetic.hpp"

using namespace pcrit;
using namespace pcrit::calib;
using pcrit::calib::test::kR0;

namespace {
// The stand-in table (T 2.6…4.0 µm in 0.2, w 1.7…3.2 µm in 0.15) with its tight corner node
// (T 2.6, w 1.7 µm) censored on every κ̂ slice, as the SPH column's corner is.
SurrogateTable corner_censored() {
  SurrogateTable t = make_standin_table();
  t.censored.assign(t.f.size(), 0);
  for (std::size_t k = 0; k < t.kappa_hat.size(); ++k) t.censored[t.index(0, 0, k)] = 1;
  return t;
}

std::string write_text(const std::string& name, const std::string& text) {
  const std::string path = testing::TempDir() + "calib_censored_" + name;
  std::ofstream(path) << text;
  return path;
}
}  // namespace

TEST(CensoredTable, RoundTripsAndOnlyThenWritesTheColumn) {
  const SurrogateTable t = corner_censored();
  const std::string path = testing::TempDir() + "calib_censored_roundtrip.csv";
  write_surrogate_table(path, t);
  const SurrogateTable r = load_surrogate_table(path);
  ASSERT_EQ(r.censored.size(), t.f.size());
  for (std::size_t n = 0; n < t.f.size(); ++n) EXPECT_EQ(r.censored[n], t.censored[n]) << n;
  EXPECT_TRUE(r.is_censored(0, 0, 2));
  EXPECT_FALSE(r.is_censored(1, 0, 2));
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line) && line[0] == '#') {
  }
  EXPECT_EQ(line, "t_over_r0,w_over_r0,kappa_hat,f,censored");

  // A table without censored nodes keeps the four-column header the shipped tables have.
  write_surrogate_table(path, make_standin_table());
  std::ifstream plain(path);
  while (std::getline(plain, line) && line[0] == '#') {
  }
  EXPECT_EQ(line, "t_over_r0,w_over_r0,kappa_hat,f");
  EXPECT_TRUE(load_surrogate_table(path).censored.empty());
}

TEST(CensoredTable, ACensoredValueOtherThanZeroOrOneNamesLineAndColumn) {
  const std::string prov = "# source: t\n# resolution: t\n# code_version: t\n# command: t\n";
  std::string grid;
  for (double k : {0.001, 0.01})
    for (double t : {0.7, 0.8})
      for (double w : {0.5, 0.6})
        grid += std::to_string(t) + "," + std::to_string(w) + "," + std::to_string(k) + ",3.0," +
                (grid.empty() ? "1" : "0") + "\n";
  const std::string head = "t_over_r0,w_over_r0,kappa_hat,f,censored\n";
  EXPECT_TRUE(load_surrogate_table(write_text("ok.csv", prov + head + grid)).is_censored(0, 0, 0));
  std::string bad = grid;
  bad.replace(bad.find(",0\n"), 3, ",2\n");  // the second row, line 7
  try {
    load_surrogate_table(write_text("bad.csv", prov + head + bad));
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("line 7 column 'censored'"), std::string::npos) << e.what();
  }
}

TEST(CensoredTable, ANodeOfCensoredAndUncensoredSamplesIsRefused) {
  const SurrogateTable ref = make_standin_table();
  std::vector<CriticalPressureSample> samples;
  for (std::size_t k = 0; k < ref.kappa_hat.size(); ++k)
    for (std::size_t i = 0; i < ref.t_hat.size(); ++i)
      for (std::size_t j = 0; j < ref.w_hat.size(); ++j)
        samples.push_back({ref.t_hat[i] * kR0, ref.w_hat[j] * kR0, 5e-6, ref.kappa_hat[k] * 5e-6 * kR0 * kR0,
                           5e-6 / kR0 * ref.at(i, j, k), i == 0 && j == 0});
  const SurrogateTable t = make_surrogate_table(samples, kR0, {});
  EXPECT_TRUE(t.is_censored(0, 0, 3));
  EXPECT_FALSE(t.is_censored(0, 1, 3));
  samples.push_back(samples.front());
  samples.back().censored = false;
  EXPECT_THROW(make_surrogate_table(samples, kR0, {}), InputError);
}

TEST(CensoredModel, OnlyQueriesWhoseCellHoldsTheNodeAreCensored) {
  SurrogateModel m(corner_censored(), kR0);
  const SurrogateModel plain(make_standin_table(), kR0);
  std::vector<std::string> warnings;
  m.set_warning_sink([&](const std::string& s) { warnings.push_back(s); });
  // Inside the corner cell (T 2.6–2.8, w 1.7–1.85 µm) and on its edges: censored, the value is the
  // interpolant with the node at its bound (here the node's value itself, so the same number).
  for (const auto& p : {DesignPoint{2.7e-6, 1.78e-6, 5e-6, 2e-19}, DesignPoint{2.6e-6, 1.8e-6, 5e-6, 2e-19},
                        DesignPoint{2.75e-6, 1.7e-6, 5e-6, 2e-19}, DesignPoint{2.6e-6, 1.7e-6, 5e-6, 2e-19},
                        DesignPoint{2.0e-6, 1.5e-6, 5e-6, 2e-19}}) {
    const Prediction r = m.predict(p);
    EXPECT_TRUE(r.censored) << p.t_m << " " << p.w_m;
    EXPECT_NE(r.note.find("lower bound"), std::string::npos) << r.note;
    EXPECT_DOUBLE_EQ(r.dp_c_pa, plain.predict(p).dp_c_pa);
  }
  // On the far nodes of the cell or beyond it: not censored.
  for (const auto& p : {DesignPoint{2.8e-6, 1.78e-6, 5e-6, 2e-19}, DesignPoint{2.7e-6, 1.85e-6, 5e-6, 2e-19},
                        DesignPoint{3.3e-6, 2.4e-6, 5e-6, 2e-19}})
    EXPECT_FALSE(m.predict(p).censored) << p.t_m << " " << p.w_m;
  m.dp_c_pa({2.7e-6, 1.78e-6, 5e-6, 2e-19});
  m.dp_c_pa({3.3e-6, 2.4e-6, 5e-6, 2e-19});
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("censored"), std::string::npos) << warnings[0];
  EXPECT_FALSE(m.censored_at(2.7e-6, 1.78e-6).empty());
  EXPECT_TRUE(m.censored_at(2.9e-6, 1.78e-6).empty());
}

TEST(CensoredModel, OnlyTheCensoredSlicesCount) {
  // Censored at the highest κ̂ slice only: a query between the two lowest slices is not censored.
  SurrogateTable t = make_standin_table();
  t.censored.assign(t.f.size(), 0);
  t.censored[t.index(0, 0, t.kappa_hat.size() - 1)] = 1;
  const SurrogateModel m(t, kR0);
  auto at = [&](double kappa_hat) { return DesignPoint{2.7e-6, 1.78e-6, 5e-6, kappa_hat * 5e-6 * kR0 * kR0}; };
  EXPECT_FALSE(m.predict(at(4e-4)).censored);
  EXPECT_TRUE(m.predict(at(7e-3)).censored);
  EXPECT_FALSE(m.censored_at(2.7e-6, 1.78e-6).empty());  // some κ̂ of the range is censored
}

TEST(CensoredFit, MeasurementsInACensoredCellAreLeftOutAndNamed) {
  const SurrogateModel truth(make_standin_table(), kR0);
  const SurrogateModel model(corner_censored(), kR0);
  std::vector<Measurement> data = test::synthetic(truth, 5.3e-6, 2e-19, 30, 0.05, 11);
  for (const auto& m : data) ASSERT_TRUE(model.censored_at(m.t_m, m.w_m).empty()) << "seed puts a point in the corner";
  // Two measurements in the corner cell, where the censored model has only a bound.
  for (int n = 0; n < 2; ++n) {
    const double t_m = 2.65e-6 + 0.1e-6 * n, w_m = 1.75e-6;
    const double dp = truth.predict({t_m, w_m, 5.3e-6, 2e-19}).dp_c_pa;
    data.push_back(Measurement{t_m, w_m, dp, 0.05 * dp, "g", "", 100 + n});
  }
  const GroupFit f = fit_group(model, data, {});
  EXPECT_EQ(f.n_points, 30);
  ASSERT_EQ(f.excluded_lines, (std::vector<int>{100, 101}));
  int named = 0;
  for (const auto& w : f.warnings) named += w.find("data line 10") != std::string::npos && w.find("lower bound") != std::string::npos;
  EXPECT_EQ(named, 2);
  EXPECT_NEAR(f.gs_n_per_m / 5.3e-6, 1.0, 0.05);
  EXPECT_EQ(to_json(f)["excluded_lines"], nlohmann::json({100, 101}));
  // Nothing left to fit: a clear error, not a fit of nothing.
  std::vector<Measurement> corner(data.end() - 2, data.end());
  try {
    fit_group(model, corner, {});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("2 left out where it is censored"), std::string::npos) << e.what();
  }
}

namespace {
// ΔP_c = G_s c / (T w): the separation rises as T w shrinks, so without the pressure limit the
// best design is the tightest corner. Censored where T < 3.0 µm and w < 2.2 µm.
class CensoredCornerModel final : public CriticalPressureModel {
 public:
  std::string name() const override { return "censored-corner"; }
  Prediction predict(const DesignPoint& p) const override {
    Prediction r{p.gs_n_per_m * 1e-5 / (p.t_m * p.w_m), 0.0, ""};
    r.censored = p.t_m < 3.0e-6 && p.w_m < 2.2e-6;
    return r;
  }
};
}  // namespace

TEST(CensoredDesign, TheOptimumAvoidsTheCensoredCorner) {
  DesignOptions o;
  o.max_dp_pa = 1e4;  // not binding: only the censoring keeps the optimum out of the corner
  const auto r = optimise_design(CensoredCornerModel(), o);
  ASSERT_TRUE(r.found_feasible);
  EXPECT_FALSE(r.optimum.censored);
  // Outside the corner, the smallest T w is at T = 3.0, w = 1.7 µm (5.1 µm² against 5.72 at T 2.6, w 2.2).
  EXPECT_NEAR(r.optimum.t_m, 3.0e-6, 0.02e-6);
  EXPECT_NEAR(r.optimum.w_m, 1.7e-6, 0.01e-6);
  int censored = 0;
  for (const auto& e : r.map) {
    censored += e.censored;
    if (e.censored) {
      EXPECT_FALSE(e.feasible());
    }
    if (e.feasible()) {
      EXPECT_LE(e.separation, r.optimum.separation * (1 + 1e-9));
    }
  }
  EXPECT_GT(censored, 0);
}

TEST(CensoredIsostiffness, CensoredValuesAreFlaggedAndWrittenAsSuch) {
  const SurrogateModel m(corner_censored(), kR0);
  const auto c = isostiffness_curves(m, 2.6e-6, 2e-19, {5e-6, 10e-6}, 1.7e-6, 3.2e-6, 11);  // w in 0.15 µm steps
  ASSERT_EQ(c.censored.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_TRUE(c.censored[k][0]);  // w 1.7: the node
    for (std::size_t j = 1; j < c.w_m.size(); ++j) EXPECT_FALSE(c.censored[k][j]) << j;
  }
  const std::string path = testing::TempDir() + "calib_censored_iso.csv";
  write_isostiffness_csv(path, c, m.name());
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);  // comment
  std::getline(in, line);
  EXPECT_EQ(line, "w_um,dp_c_pa_gs_5_uN_per_m,dp_c_pa_gs_10_uN_per_m,censored_gs_5_uN_per_m,censored_gs_10_uN_per_m");
  std::getline(in, line);
  EXPECT_EQ(line.substr(line.size() - 4), ",1,1");
}

TEST(CensoredHoldout, CensoredNodesAreNeverScored) {
  // Along w the corner's neighbour (index 1, dropped) is re-predicted from a cell holding the
  // censored node: skipped, like the censored node itself wherever it is dropped.
  const auto plain = holdout_errors(make_standin_table(), kR0);
  const auto censored = holdout_errors(corner_censored(), kR0);
  ASSERT_EQ(plain.size(), censored.size());
  for (std::size_t a = 0; a < plain.size(); ++a) {
    EXPECT_GT(censored[a].n_censored_skipped, 0) << censored[a].axis;
    EXPECT_EQ(censored[a].n_held_out + censored[a].n_censored_skipped, plain[a].n_held_out) << censored[a].axis;
  }
}
