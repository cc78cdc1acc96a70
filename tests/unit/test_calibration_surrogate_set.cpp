// Several surrogate tables of different resolution as one model (SurrogateSet, docs/model.md
// "Tables of different resolution"): which table answers where, that no answer blends two
// tables, the errors for tables that do not belong together, and what a fit says about points
// that straddle a seam.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "calibration/fit_group.hpp"
#include "calibration/isostiffness.hpp"
#include "calibration/standin_model.hpp"
#include "calibration/surrogate_model.hpp"
#include "calibration/surrogate_set.hpp"
#include "solver/common/errors.hpp"
#include "tests/support/calibration_synthetic.hpp"

using namespace pcrit;
using namespace pcrit::calib;
using pcrit::calib::test::kR0;

namespace {
// The stand-in table's w nodes [j0, j1] (w 1.7…3.2 µm in 0.15), F × scale, at d/R0 = d.
SurrogateTable columns(std::size_t j0, std::size_t j1, double scale, const std::string& d) {
  return test::w_columns(make_standin_table(), j0, j1, scale, d);
}

// Narrow table w 1.7–2.3 µm at d 0.2 R0; wide table from w node j0 on at d 0.3 R0, 25 % higher
// (a coarse-resolution bias), given wide first to show the order is by resolution.
SurrogateSet narrow_and_wide(std::size_t wide_from) {
  std::vector<SurrogateSet::Member> m;
  m.push_back({"wide.csv", columns(wide_from, 10, 1.25, "0.300")});
  m.push_back({"narrow.csv", columns(0, 4, 1.0, "0.200")});
  return SurrogateSet(std::move(m), kR0);
}

double dp(const CriticalPressureModel& m, double t_um, double w_um) {
  return m.predict({t_um * 1e-6, w_um * 1e-6, 5e-6, 2e-19}).dp_c_pa;
}
}  // namespace

TEST(SurrogateSet, ReadsTheResolutionFromTheProvenance) {
  EXPECT_DOUBLE_EQ(table_d_over_r0(columns(0, 4, 1.0, "0.200")), 0.2);
  SurrogateTable closed_form = make_standin_table();
  closed_form.provenance["resolution"] = "none (closed form)";
  EXPECT_TRUE(std::isnan(table_d_over_r0(closed_form)));
}

TEST(SurrogateSet, EachQueryIsAnsweredByOneTableTheFinestThatHoldsIt) {
  const SurrogateSet set = narrow_and_wide(4);  // the tables meet at w 2.3 µm
  const SurrogateModel narrow(columns(0, 4, 1.0, "0.200"), kR0), wide(columns(4, 10, 1.25, "0.300"), kR0);
  ASSERT_EQ(set.size(), 2u);
  EXPECT_EQ(set.label(0), "narrow.csv");  // finest first, whatever the order given
  for (double t_um : {2.6, 3.1, 4.0}) {
    for (double w_um : {1.7, 1.95, 2.25}) EXPECT_DOUBLE_EQ(dp(set, t_um, w_um), dp(narrow, t_um, w_um)) << t_um << " " << w_um;
    for (double w_um : {2.35, 2.8, 3.2}) EXPECT_DOUBLE_EQ(dp(set, t_um, w_um), dp(wide, t_um, w_um)) << t_um << " " << w_um;
    // On the seam the finer table answers; just past it the coarse one, 25 % higher: a step,
    // not a blend.
    EXPECT_DOUBLE_EQ(dp(set, t_um, 2.3), dp(narrow, t_um, 2.3));
    EXPECT_NEAR(dp(set, t_um, 2.3 + 1e-6) / dp(set, t_um, 2.3), 1.25, 1e-4);
  }
  EXPECT_EQ(set.source_at(3e-6, 2.0e-6), "narrow.csv (d/R0 0.2)");
  EXPECT_EQ(set.source_at(3e-6, 2.8e-6), "wide.csv (d/R0 0.3)");
  const Prediction inside = set.predict({3e-6, 2.0e-6, 5e-6, 2e-19});
  EXPECT_FALSE(inside.has_note()) << inside.note;
}

TEST(SurrogateSet, AGapBetweenTablesIsAnsweredByTheNearestClampedAndSaysSo) {
  const SurrogateSet set = narrow_and_wide(6);  // narrow to w 2.3, wide from w 2.6 µm
  const SurrogateModel narrow(columns(0, 4, 1.0, "0.200"), kR0), wide(columns(6, 10, 1.25, "0.300"), kR0);
  const Prediction near_narrow = set.predict({3e-6, 2.35e-6, 5e-6, 2e-19});
  EXPECT_DOUBLE_EQ(near_narrow.dp_c_pa, dp(narrow, 3.0, 2.3));
  EXPECT_GT(near_narrow.outside_distance, 0.0);
  EXPECT_EQ(near_narrow.note.rfind("table narrow.csv: ", 0), 0u) << near_narrow.note;
  const Prediction near_wide = set.predict({3e-6, 2.55e-6, 5e-6, 2e-19});
  EXPECT_DOUBLE_EQ(near_wide.dp_c_pa, dp(wide, 3.0, 2.6));
  EXPECT_EQ(near_wide.note.rfind("table wide.csv: ", 0), 0u) << near_wide.note;
  // Past every table: the nearest one, as a single table clamps.
  EXPECT_DOUBLE_EQ(dp(set, 3.0, 1.2), dp(narrow, 3.0, 1.7));
  EXPECT_DOUBLE_EQ(dp(set, 4.5, 3.5), dp(wide, 4.0, 3.2));
}

TEST(SurrogateSet, TablesOfDifferentModelsOrWithoutACommonKappaRangeAreRefused) {
  std::vector<SurrogateSet::Member> m;
  m.push_back({"a.csv", columns(0, 4, 1.0, "0.200")});
  m.push_back({"b.csv", columns(4, 10, 1.0, "0.300")});
  m[1].table.provenance["source"] = "quasi-static membrane push (pcrit sweep --method quasi-static)";
  try {
    SurrogateSet(std::move(m), kR0);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--table: b.csv comes from 'quasi-static"), std::string::npos) << e.what();
  }
  std::vector<SurrogateSet::Member> k;
  k.push_back({"a.csv", columns(0, 4, 1.0, "0.200")});
  k.push_back({"b.csv", columns(4, 10, 1.0, "0.300")});
  for (double& v : k[1].table.kappa_hat) v *= 1e3;  // κ̂ ranges apart
  EXPECT_THROW(SurrogateSet(std::move(k), kR0), InputError);
}

TEST(SurrogateSet, ACensoredNodeIsNamedWithItsTable) {
  std::vector<SurrogateSet::Member> m;
  m.push_back({"narrow.csv", columns(0, 4, 1.0, "0.200")});
  m.push_back({"wide.csv", columns(4, 10, 1.25, "0.300")});
  SurrogateTable& narrow = m[0].table;
  narrow.censored.assign(narrow.f.size(), 0);
  for (std::size_t k = 0; k < narrow.kappa_hat.size(); ++k) narrow.censored[narrow.index(0, 0, k)] = 1;
  const SurrogateSet set(std::move(m), kR0);
  EXPECT_EQ(set.censored_at(2.65e-6, 1.75e-6).rfind("table narrow.csv: ", 0), 0u);
  EXPECT_TRUE(set.predict({2.65e-6, 1.75e-6, 5e-6, 2e-19}).censored);
  EXPECT_EQ(set.censored_at(2.65e-6, 2.8e-6), "");
}

TEST(SurrogateSet, AFitWhosePointsStraddleASeamSaysHowManyEachTableAnswered) {
  const SurrogateSet set = narrow_and_wide(4);
  std::vector<Measurement> data = test::synthetic(set, 5.3e-6, 2e-19, 24, 0.0, 11);
  const GroupFit both = fit_group(set, data, GroupFitOptions{FitMethod::Ceres});
  ASSERT_EQ(both.points_per_table.size(), 2u);
  int narrow_n = 0;
  for (const auto& m : data) narrow_n += m.w_m <= 2.3e-6;
  EXPECT_EQ(both.points_per_table.at("narrow.csv (d/R0 0.2)"), narrow_n);
  EXPECT_EQ(both.points_per_table.at("wide.csv (d/R0 0.3)"), 24 - narrow_n);
  bool warned = false;
  for (const auto& w : both.warnings) warned |= w.find("answered by different tables") != std::string::npos;
  EXPECT_TRUE(warned);
  // Noise-free data made from the set: the fit still recovers G_s through the step.
  EXPECT_NEAR(both.gs_n_per_m / 5.3e-6, 1.0, 1e-3);

  std::vector<Measurement> wide_only;
  for (const auto& m : data)
    if (m.w_m > 2.4e-6) wide_only.push_back(m);
  const GroupFit one = fit_group(set, wide_only, GroupFitOptions{FitMethod::Ceres});
  EXPECT_EQ(one.points_per_table.size(), 1u);
  for (const auto& w : one.warnings) EXPECT_EQ(w.find("answered by different tables"), std::string::npos) << w;
}

TEST(SurrogateSet, IsostiffnessCurvesNameTheTableAtEachWidth) {
  const SurrogateSet set = narrow_and_wide(4);
  // w 1.7, 2.0, 2.3 (the seam: the finer table), 2.6, 2.9, 3.2 µm.
  const IsostiffnessCurves c = isostiffness_curves(set, 3e-6, 2e-19, {5.3e-6}, 1.7e-6, 3.2e-6, 6);
  ASSERT_EQ(c.source.size(), 6u);
  for (std::size_t j = 0; j < 6; ++j)
    EXPECT_EQ(c.source[j], j < 3 ? "narrow.csv (d/R0 0.2)" : "wide.csv (d/R0 0.3)") << c.w_m[j];
  const std::string path = testing::TempDir() + "surrogate_set_iso.csv";
  write_isostiffness_csv(path, c, set.name());
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);  // comment
  std::getline(in, line);
  EXPECT_EQ(line, "w_um,dp_c_pa_gs_5.3_uN_per_m,table");
  std::getline(in, line);
  EXPECT_EQ(line.substr(line.rfind(',') + 1), "narrow.csv (d/R0 0.2)");
  // One table: no `table` column (the file reads as before).
  const SurrogateModel one(columns(0, 4, 1.0, "0.200"), kR0);
  write_isostiffness_csv(path, isostiffness_curves(one, 3e-6, 2e-19, {5.3e-6}, 1.7e-6, 2.3e-6, 3), one.name());
  std::ifstream in1(path);
  std::getline(in1, line);
  std::getline(in1, line);
  EXPECT_EQ(line, "w_um,dp_c_pa_gs_5.3_uN_per_m");
}
