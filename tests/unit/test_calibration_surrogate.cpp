// Surrogate table and model: file format and validation, GSL interpolation against the
// closed-form stand-in it samples, the scaling ΔP_c = (G_s/R0) F, out-of-table warnings.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <random>

#include "calibration/standin_model.hpp"
#include "calibration/surrogate_model.hpp"
#include "calibration/surrogate_table.hpp"
#include "solver/common/errors.hpp"

using namespace pcrit;
using namespace pcrit::calib;

namespace {
const double kR0 = 3.9e-6;

std::string write_text(const std::string& name, const std::string& text) {
  const std::string path = testing::TempDir() + "calib_surrogate_" + name;
  std::ofstream(path) << text;
  return path;
}

std::string provenance() {
  return "# source: test\n# resolution: none\n# code_version: test\n# command: none\n";
}

std::string expect_input_error(const std::string& path) {
  try {
    load_surrogate_table(path);
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError for " << path;
  return "";
}
}  // namespace

TEST(StandinTable, PassesThroughThePapersPoint) {
  // The paper's point: at T = 3, w = 2.4 µm, κ̂ = 0.0026, F = 3.56 (ΔP_c = 4.56 Pa at G_s/R0 = 1.28 Pa).
  EXPECT_NEAR(standin_f(3.0 / 3.9, 2.4 / 3.9, 0.0026), 3.56, 1e-12);
}

TEST(StandinTable, ShippedFileMatchesGenerator) {
  const SurrogateTable gen = make_standin_table();
  write_surrogate_table(testing::TempDir() + "calib_standin_synthetic.csv", gen);
  const SurrogateTable shipped = load_surrogate_table(std::string(PCRIT_SOURCE_DIR) + "/data/surrogate/standin_synthetic.csv");
  ASSERT_EQ(shipped.f.size(), gen.f.size());
  for (std::size_t i = 0; i < gen.f.size(); ++i) EXPECT_NEAR(shipped.f[i] / gen.f[i], 1.0, 1e-9);
  EXPECT_NE(shipped.provenance.at("source").find("SYNTHETIC"), std::string::npos);
}

TEST(SurrogateTable, RoundTripsThroughItsFile) {
  const SurrogateTable t = make_standin_table();
  const std::string path = testing::TempDir() + "calib_roundtrip.csv";
  write_surrogate_table(path, t);
  const SurrogateTable r = load_surrogate_table(path);
  EXPECT_EQ(r.t_hat.size(), t.t_hat.size());
  EXPECT_EQ(r.w_hat.size(), t.w_hat.size());
  EXPECT_EQ(r.kappa_hat.size(), t.kappa_hat.size());
  for (std::size_t i = 0; i < t.f.size(); ++i) EXPECT_NEAR(r.f[i] / t.f[i], 1.0, 1e-9);
  EXPECT_EQ(r.provenance, t.provenance);
  EXPECT_EQ(r.provenance.count("date"), 0u);  // no date is written: code_version identifies the build
}

// source, resolution, code_version and command are required, each one; any other key, a `date`
// line included, is accepted and kept as given.
TEST(SurrogateTable, RequiresTheProvenanceKeysAndKeepsOthers) {
  const std::vector<std::string> required = {"source", "resolution", "code_version", "command"};
  EXPECT_EQ(required_provenance_keys(), required);
  const std::string head = "t_over_r0,w_over_r0,kappa_hat,f\n";
  std::string grid;
  for (double k : {0.001, 0.01})
    for (double t : {0.7, 0.8})
      for (double w : {0.5, 0.6}) grid += std::to_string(t) + "," + std::to_string(w) + "," + std::to_string(k) + ",3.0\n";
  for (const auto& missing : required) {
    std::string prov;
    for (const auto& key : required)
      if (key != missing) prov += "# " + key + ": x\n";
    const std::string msg = expect_input_error(write_text("missing_" + missing + ".csv", prov + head + grid));
    EXPECT_NE(msg.find("'# " + missing + ":"), std::string::npos) << msg;
  }
  const SurrogateTable t = load_surrogate_table(write_text("dated.csv", provenance() + "# date: any value\n" + head + grid));
  EXPECT_EQ(t.provenance.at("date"), "any value");
}

TEST(SurrogateTable, RejectsBadFilesNamingLineAndColumn) {
  const std::string head = "t_over_r0,w_over_r0,kappa_hat,f\n";
  std::string grid;
  for (double k : {0.001, 0.01})
    for (double t : {0.7, 0.8})
      for (double w : {0.5, 0.6}) grid += std::to_string(t) + "," + std::to_string(w) + "," + std::to_string(k) + ",3.0\n";
  EXPECT_NO_THROW(load_surrogate_table(write_text("ok.csv", provenance() + head + grid)));

  std::string msg = expect_input_error(write_text("noprov.csv", head + grid));
  EXPECT_NE(msg.find("provenance"), std::string::npos) << msg;

  msg = expect_input_error(write_text("nan.csv", provenance() + head + grid + "0.9,0.5,0.001,abc\n"));
  EXPECT_NE(msg.find("line 14"), std::string::npos) << msg;
  EXPECT_NE(msg.find("column 'f'"), std::string::npos) << msg;

  msg = expect_input_error(write_text("neg.csv", provenance() + head + "0.7,0.5,0.001,-1\n" + grid.substr(grid.find('\n') + 1)));
  EXPECT_NE(msg.find("line 6 column 'f'"), std::string::npos) << msg;

  msg = expect_input_error(write_text("hole.csv", provenance() + head + grid.substr(grid.find('\n') + 1)));
  EXPECT_NE(msg.find("grid incomplete"), std::string::npos) << msg;

  msg = expect_input_error(write_text("dup.csv", provenance() + head + grid + grid.substr(0, grid.find('\n') + 1)));
  EXPECT_NE(msg.find("duplicate"), std::string::npos) << msg;

  msg = expect_input_error(write_text("header.csv", provenance() + "t,w,k,f\n" + grid));
  EXPECT_NE(msg.find("line 5"), std::string::npos) << msg;

  msg = expect_input_error(write_text("fields.csv", provenance() + head + "0.7,0.5,0.001\n"));
  EXPECT_NE(msg.find("line 6"), std::string::npos) << msg;
}

TEST(SurrogateModel, ReproducesTableNodes) {
  const SurrogateTable t = make_standin_table();
  const SurrogateModel m(t, kR0);
  for (std::size_t k = 0; k < t.kappa_hat.size(); ++k)
    for (std::size_t i = 0; i < t.t_hat.size(); ++i)
      for (std::size_t j = 0; j < t.w_hat.size(); ++j)
        EXPECT_NEAR(m.f(t.t_hat[i], t.w_hat[j], t.kappa_hat[k]) / t.at(i, j, k), 1.0, 1e-12);
}

TEST(SurrogateModel, InterpolatesTheStandinBetweenNodes) {
  // Off-node error of the GSL interpolation against the closed form the table samples.
  const SurrogateTable t = make_standin_table();
  const SurrogateModel m(t, kR0);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> ut(t.t_hat.front(), t.t_hat.back()), uw(t.w_hat.front(), t.w_hat.back()),
      uk(std::log(t.kappa_hat.front()), std::log(t.kappa_hat.back()));
  double max_rel = 0.0;
  for (int n = 0; n < 2000; ++n) {
    const double th = ut(rng), wh = uw(rng), kh = std::exp(uk(rng));
    max_rel = std::max(max_rel, std::abs(m.f(th, wh, kh) / standin_f(th, wh, kh) - 1.0));
  }
  // Requirement: interpolation error well below the 5 % measurement noise the fits assume
  // (measured: 0.79 % max over 2000 points).
  EXPECT_LT(max_rel, 1e-2) << "max relative interpolation error " << max_rel;
}

TEST(SurrogateModel, MonotoneStepsStayMonotoneWithoutOvershoot) {
  // F falls by 10 × over one cell in w and by 3 × over one cell in T, flat elsewhere: a cubic spline
  // through such nodes rings (values above the upstream plateau, below the downstream one). Scanned
  // finely between and across the nodes, also off the T nodes, the surface must fall monotonically
  // in w and in T and stay within the nodes' range.
  SurrogateTable t;
  t.t_hat = {0.6, 0.7, 0.8, 0.9, 1.0};
  t.w_hat = {0.4, 0.5, 0.6, 0.7, 0.8, 0.9};
  t.kappa_hat = {1e-3, 1e-2};
  for (double k : t.kappa_hat)
    for (double th : t.t_hat)
      for (double wh : t.w_hat)
        t.f.push_back((wh < 0.65 ? 10.0 : 1.0) * (th < 0.75 ? 3.0 : 1.0) * (k > 5e-3 ? 1.2 : 1.0));
  const SurrogateModel m(t, kR0);
  for (double kh : {1e-3, 3e-3, 1e-2}) {
    const double top = 36.0 * (kh > 5e-3 ? 1.2 : 1.0) + 1e-9, bottom = 1.0 - 1e-9;
    for (double th = 0.6; th <= 1.0; th += 0.0125) {
      double last = 1e300;
      for (double wh = 0.4; wh <= 0.9; wh += 0.0025) {
        const double f = m.f(th, wh, kh);
        EXPECT_LE(f, last * (1 + 1e-12)) << "rises along w at t " << th << ", w " << wh;
        EXPECT_LE(f, top);
        EXPECT_GE(f, bottom);
        last = f;
      }
    }
    for (double wh = 0.4; wh <= 0.9; wh += 0.0125) {
      double last = 1e300;
      for (double th = 0.6; th <= 1.0; th += 0.0025) {
        const double f = m.f(th, wh, kh);
        EXPECT_LE(f, last * (1 + 1e-12)) << "rises along T at t " << th << ", w " << wh;
        last = f;
      }
    }
  }
}

TEST(SurrogateModel, DoublingGsAndKappaDoublesDpc) {
  // The scaling law: ΔP_c = (G_s/R0) F(T/R0, w/R0, κ/(G_s R0²)).
  const SurrogateModel m(make_standin_table(), kR0);
  const DesignPoint p{3.2e-6, 2.2e-6, 5e-6, 2e-19};
  const DesignPoint q{3.2e-6, 2.2e-6, 10e-6, 4e-19};
  EXPECT_NEAR(m.predict(q).dp_c_pa / m.predict(p).dp_c_pa, 2.0, 1e-12);
  const Prediction paper = m.predict({3e-6, 2.4e-6, 5e-6, 2e-19});
  EXPECT_NEAR(paper.dp_c_pa, 4.56, 0.02);  // κ̂ = 0.00263 here, not exactly 0.0026
  EXPECT_EQ(paper.outside_distance, 0.0);
}

TEST(SurrogateModel, WarnsWithDistanceOutsideAndNeverExtrapolates) {
  SurrogateModel m(make_standin_table(), kR0);
  std::vector<std::string> warnings;
  m.set_warning_sink([&](const std::string& s) { warnings.push_back(s); });
  const DesignPoint edge{4.0e-6, 1.7e-6, 5e-6, 2e-19};
  const DesignPoint out{4.78e-6, 1.7e-6, 5e-6, 2e-19};  // T/R0 0.2 beyond the table's 1.0256
  const Prediction p = m.predict(out);
  EXPECT_GT(p.outside_distance, 0.0);
  EXPECT_NE(p.note.find("T/R0"), std::string::npos) << p.note;
  EXPECT_NE(p.note.find("not extrapolated"), std::string::npos) << p.note;
  EXPECT_NEAR(p.outside_distance, (4.78 - 4.0) / 3.9 / ((4.0 - 2.6) / 3.9), 1e-9);
  // Clamped to the nearest table point; `edge` is that node only to the table's printed 10 digits.
  EXPECT_NEAR(p.dp_c_pa, m.predict(edge).dp_c_pa, 1e-12 * p.dp_c_pa);
  m.dp_c_pa(out);
  m.dp_c_pa(edge);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("distance"), std::string::npos);
}

#include "calibration/surrogate_validation.hpp"

TEST(SurrogateHoldout, ExactForLogLinearTablesAndSmallForTheStandin) {
  // ln F linear in (t̂, ŵ, ln κ̂): cubic splines reproduce it, so held-back nodes come back exactly.
  SurrogateTable t = make_standin_table();
  t.f.clear();
  for (double k : t.kappa_hat)
    for (double th : t.t_hat)
      for (double wh : t.w_hat) t.f.push_back(std::exp(1.0 - 2.0 * th - 3.0 * wh + 0.1 * std::log(k)));
  const auto exact = holdout_errors(t, kR0);
  ASSERT_EQ(exact.size(), 3u);
  for (const auto& e : exact) {
    EXPECT_GT(e.n_held_out, 0);
    EXPECT_LT(e.max_rel, 1e-12) << e.axis;
  }
  // The stand-in at doubled spacing (measured: max 1.34 %, along w at the tight corner).
  for (const auto& e : holdout_errors(make_standin_table(), kR0)) EXPECT_LT(e.max_rel, 0.02) << e.axis;
}

TEST(SurrogateHoldout, ThreeNodeAxesDropTheirMiddleNode) {
  // The coupled SPH table's shape: 3 nodes on every axis. With both ends kept the interpolant is
  // linear in ln F along the thinned axis, so ln F = c ŵ² comes back c (Δŵ)² off at the middle
  // node (Δŵ the node spacing) and a log-linear table comes back exactly.
  SurrogateTable t;
  t.t_hat = {0.6667, 0.8462, 1.0256};
  t.w_hat = {0.6, 0.7, 0.8};
  t.kappa_hat = {6.6e-4, 2.6e-3, 1.05e-2};
  const double c = 4.0;
  for (double k : t.kappa_hat)
    for (double th : t.t_hat)
      for (double wh : t.w_hat) t.f.push_back(std::exp(2.0 - th + c * wh * wh + 0.1 * std::log(k)));
  const auto e = holdout_errors(t, kR0);
  ASSERT_EQ(e.size(), 3u);
  const double dw = t.w_hat[1] - t.w_hat[0];
  for (const auto& a : e) {
    EXPECT_EQ(a.n_held_out, 9) << a.axis;  // one middle node per line of 3
    if (a.axis == "w_over_r0") {
      EXPECT_NEAR(a.max_rel, std::exp(c * dw * dw) - 1.0, 1e-9);
      EXPECT_NEAR(a.rms_rel, a.max_rel, 1e-9);  // the same at every held-back node
      EXPECT_DOUBLE_EQ(a.worst_w_hat, t.w_hat[1]);
    } else {
      EXPECT_LT(a.max_rel, 1e-12) << a.axis;
    }
  }
}

TEST(SurrogateTable, BuiltFromPhysicalSamplesInDimensionlessForm) {
  // Samples of the stand-in at two G_s per κ̂ node (κ scaled with G_s): same F, spread 0.
  const SurrogateTable ref = make_standin_table();
  std::vector<CriticalPressureSample> samples;
  for (std::size_t k = 0; k < ref.kappa_hat.size(); ++k)
    for (std::size_t i = 0; i < ref.t_hat.size(); ++i)
      for (std::size_t j = 0; j < ref.w_hat.size(); ++j)
        for (double gs : {5e-6, 15e-6})
          samples.push_back({ref.t_hat[i] * kR0, ref.w_hat[j] * kR0, gs, ref.kappa_hat[k] * gs * kR0 * kR0,
                             gs / kR0 * ref.at(i, j, k)});
  double spread = 1.0;
  const SurrogateTable t = make_surrogate_table(samples, kR0, {{"source", "test"}}, &spread);
  EXPECT_LT(spread, 1e-12);
  ASSERT_EQ(t.f.size(), ref.f.size());
  for (std::size_t n = 0; n < t.f.size(); ++n) EXPECT_NEAR(t.f[n] / ref.f[n], 1.0, 1e-12);
  samples.pop_back();
  samples.pop_back();
  EXPECT_THROW(make_surrogate_table(samples, kR0, {}), InputError);
}

#include "calibration/first_guess.hpp"

TEST(FirstGuess, IsTheScaledTableValueAndWarnsOutside) {
  const SurrogateTable t = make_standin_table();
  const SurrogateModel m(t, kR0);
  std::vector<std::string> warnings;
  const TableFirstGuess guess(t, 0.6, [&](const std::string& s) { warnings.push_back(s); });
  Scene s;
  s.membrane.shape.r0_m = kR0;
  s.geometry.t_m = 3.2e-6;
  s.geometry.w_m = 2.2e-6;
  s.membrane.gs_n_per_m = 5e-6;
  s.membrane.kappa_j = 2e-19;
  EXPECT_NEAR(guess(s), 0.6 * m.predict({3.2e-6, 2.2e-6, 5e-6, 2e-19}).dp_c_pa, 1e-12);
  EXPECT_TRUE(warnings.empty());
  s.geometry.t_m = 4.78e-6;  // beyond the table: the nearest table point, with a warning
  EXPECT_NEAR(guess(s), 0.6 * m.predict({4.0e-6, 2.2e-6, 5e-6, 2e-19}).dp_c_pa, 1e-12);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("first guess"), std::string::npos) << warnings[0];
}

TEST(FirstGuess, LearnsTheRatioOfTheNearestFinishedPoint) {
  const SurrogateTable t = make_standin_table();
  const SurrogateModel m(t, kR0);
  TableFirstGuess guess(t, 0.6);
  auto scene = [](double t_um, double w_um, double kappa_j) {
    Scene s;
    s.membrane.shape.r0_m = kR0;
    s.geometry.t_m = t_um * 1e-6;
    s.geometry.w_m = w_um * 1e-6;
    s.membrane.gs_n_per_m = 5e-6;
    s.membrane.kappa_j = kappa_j;
    return s;
  };
  auto table_pa = [&](const Scene& s) {
    return m.predict({s.geometry.t_m, s.geometry.w_m, s.membrane.gs_n_per_m, s.membrane.kappa_j}).dp_c_pa;
  };
  const Scene thin = scene(2.6, 2.4, 2e-19), thick = scene(3.8, 2.4, 2e-19), soft = scene(2.6, 2.4, 0.5e-19);
  guess.learn(thin, 1.2 * table_pa(thin));    // a point that came out at 1.2 × the table
  guess.learn(thick, 0.5 * table_pa(thick));  // and one at 0.5 ×
  const Scene near_thin = scene(2.7, 2.6, 2e-19), near_thick = scene(3.6, 2.6, 2e-19);
  EXPECT_NEAR(guess(near_thin) / table_pa(near_thin), 1.2, 1e-12);
  EXPECT_NEAR(guess(near_thick) / table_pa(near_thick), 0.5, 1e-12);
  // κ̂ counts in decades: a point 4 × softer at thin's (T, w) is nearer thin than thick.
  EXPECT_NEAR(guess(soft) / table_pa(soft), 1.2, 1e-12);
}
