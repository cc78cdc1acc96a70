// The calibration subcommands end to end: exit codes, messages, JSON keys scripts rely on.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <sys/wait.h>

#include "calibration/surrogate_table.hpp"
#include "tests/support/calibration_synthetic.hpp"

namespace {
struct CliRun {
  int rc;
  std::string out;
};

CliRun run(const std::string& args) {
  const std::string cmd = std::string(PCRIT_EXE) + " " + args + " 2>&1";
  CliRun r{-1, ""};
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf;
  while (fgets(buf.data(), buf.size(), p)) r.out += buf.data();
  const int status = pclose(p);
  r.rc = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

std::string src(const std::string& rel) { return std::string(PCRIT_SOURCE_DIR) + "/" + rel; }
std::string tmp(const std::string& name) { return testing::TempDir() + "calib_cli_" + name; }
std::string table() { return " --table " + src("data/surrogate/standin_synthetic.csv"); }

nlohmann::json read_json(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

std::string write_text(const std::string& name, const std::string& text) {
  const std::string path = tmp(name);
  std::ofstream(path) << text;
  return path;
}
}  // namespace

TEST(CalibrationCli, PredictYoungLaplaceAtThePapersPoint) {
  const CliRun r = run("predict --model young-laplace --tension-n-per-m 4.619e-6 --t-um 3 --w-um 2.4 --json " + tmp("yl.json"));
  ASSERT_EQ(r.rc, 0) << r.out;
  EXPECT_NEAR(read_json(tmp("yl.json"))["dp_c_pa"].get<double>(), 4.56, 0.001);
}

TEST(CalibrationCli, PredictSurrogateWritesDpc) {
  const CliRun r = run("predict" + table() + " --t-um 3 --w-um 2.4 --gs-n-per-m 5e-6 --kappa-j 2e-19 --json " + tmp("s.json"));
  ASSERT_EQ(r.rc, 0) << r.out;
  const auto j = read_json(tmp("s.json"));
  EXPECT_NEAR(j["dp_c_pa"].get<double>(), 4.56, 0.02);
  EXPECT_EQ(j["model"], "surrogate");
}

TEST(CalibrationCli, PredictOutsideTheTableWarnsWithDistance) {
  const CliRun r = run("predict" + table() + " --t-um 5 --w-um 2.4 --json " + tmp("o.json"));
  ASSERT_EQ(r.rc, 0) << r.out;
  EXPECT_NE(r.out.find("warning"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("not extrapolated"), std::string::npos) << r.out;
  EXPECT_GT(read_json(tmp("o.json"))["outside_table_distance"].get<double>(), 0.0);
}

TEST(CalibrationCli, PredictInACensoredCellGivesNoValueOnlyTheBound) {
  // The stand-in table with its corner node (T 2.6, w 1.7 µm) censored on every κ̂ slice.
  pcrit::calib::SurrogateTable t = pcrit::calib::load_surrogate_table(src("data/surrogate/standin_synthetic.csv"));
  t.censored.assign(t.f.size(), 0);
  for (std::size_t k = 0; k < t.kappa_hat.size(); ++k) t.censored[t.index(0, 0, k)] = 1;
  pcrit::calib::write_surrogate_table(tmp("censored_table.csv"), t);
  const std::string args = "predict --table " + tmp("censored_table.csv") + " --gs-n-per-m 5e-6 --kappa-j 2e-19";
  CliRun r = run(args + " --t-um 2.7 --w-um 1.75 --json " + tmp("c.json"));
  ASSERT_EQ(r.rc, 0) << r.out;
  EXPECT_NE(r.out.find("dp_c_pa ≥ "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("warning"), std::string::npos) << r.out;
  auto j = read_json(tmp("c.json"));
  EXPECT_TRUE(j["dp_c_pa"].is_null());
  EXPECT_TRUE(j["censored"].get<bool>());
  EXPECT_GT(j["dp_c_lower_bound_pa"].get<double>(), 0.0);
  r = run(args + " --t-um 3 --w-um 2.4 --json " + tmp("u.json"));
  ASSERT_EQ(r.rc, 0) << r.out;
  j = read_json(tmp("u.json"));
  EXPECT_NEAR(j["dp_c_pa"].get<double>(), 4.56, 0.02);
  EXPECT_FALSE(j["censored"].get<bool>());
  EXPECT_TRUE(j["dp_c_lower_bound_pa"].is_null());
}

TEST(CalibrationCli, SeveralTablesAreOneModelThatNamesTheTableThatAnswered) {
  // The stand-in table split at w 2.3 µm: a "d = 0.2 R0" narrow part and a "d = 0.3 R0" wide part
  // 25 % higher, as the narrow-pore SPH table sits beside the coarse one.
  const auto all = pcrit::calib::load_surrogate_table(src("data/surrogate/standin_synthetic.csv"));
  pcrit::calib::write_surrogate_table(tmp("set_narrow.csv"), pcrit::calib::test::w_columns(all, 0, 4, 1.0, "0.200"));
  pcrit::calib::write_surrogate_table(tmp("set_wide.csv"), pcrit::calib::test::w_columns(all, 4, 10, 1.25, "0.300"));
  const std::string tables = " --table " + tmp("set_wide.csv") + " --table " + tmp("set_narrow.csv");
  const std::string cell = " --gs-n-per-m 5e-6 --kappa-j 2e-19 --t-um 3";
  CliRun r = run("predict" + tables + cell + " --w-um 2.0 --json " + tmp("set_n.json"));
  ASSERT_EQ(r.rc, 0) << r.out;
  auto j = read_json(tmp("set_n.json"));
  ASSERT_TRUE(j["table"].is_array());
  EXPECT_EQ(j["table"].size(), 2u);
  EXPECT_EQ(j["table_used"], tmp("set_narrow.csv") + " (d/R0 0.2)");
  const double narrow = j["dp_c_pa"].get<double>();
  r = run("predict --table " + tmp("set_narrow.csv") + cell + " --w-um 2.0 --json " + tmp("set_n1.json"));
  ASSERT_EQ(r.rc, 0) << r.out;
  EXPECT_DOUBLE_EQ(read_json(tmp("set_n1.json"))["dp_c_pa"].get<double>(), narrow);
  EXPECT_TRUE(read_json(tmp("set_n1.json"))["table"].is_string());  // one table: a string, as before
  r = run("predict" + tables + cell + " --w-um 2.8 --json " + tmp("set_w.json"));
  ASSERT_EQ(r.rc, 0) << r.out;
  EXPECT_EQ(read_json(tmp("set_w.json"))["table_used"], tmp("set_wide.csv") + " (d/R0 0.3)");
  r = run("design" + tables + " --healthy-gs 5.3e-6 --stiff-gs 16e-6 --spread-cv 0.1 --max-dp-pa 60 --json " +
          tmp("set_d.json"));
  ASSERT_EQ(r.rc, 0) << r.out;
  j = read_json(tmp("set_d.json"));
  const std::string at_optimum = j["w_um"].get<double>() <= 2.3 ? "set_narrow.csv" : "set_wide.csv";
  EXPECT_EQ(j["table_used"].get<std::string>().find(tmp(at_optimum)), 0u) << j["table_used"];
  r = run("predict --check-table" + tables);
  EXPECT_EQ(r.rc, 2) << r.out;
  EXPECT_NE(r.out.find("--check-table: needs one --table or none"), std::string::npos) << r.out;
}

TEST(CalibrationCli, TableCensorsOnlyTheMembranesOwnGuards) {
  const CliRun r = run("table --db " + src("data/sweeps/sph_d03.sqlite") + " --out " + tmp("t.csv") + " --censor mach");
  EXPECT_EQ(r.rc, 2) << r.out;
  EXPECT_NE(r.out.find("--censor"), std::string::npos) << r.out;
}

TEST(CalibrationCli, SphFitIsRefusedWithTheWayToDoIt) {
  const CliRun r = run("fit --data " + src("data/measured/synthetic_example.csv") + " --model sph");
  EXPECT_EQ(r.rc, 2) << r.out;
  EXPECT_NE(r.out.find("pcrit sweep"), std::string::npos) << r.out;
}

TEST(CalibrationCli, SphPredictValidatesTheSceneFirst) {
  const CliRun r = run("predict --model sph --t-um 2.0");
  EXPECT_EQ(r.rc, 2) << r.out;
  EXPECT_NE(r.out.find("--t-um"), std::string::npos) << r.out;
}

TEST(CalibrationCli, WithoutTableTheBuiltInDefaultAnswersAndIsNamedWithItsProvenance) {
  // The compiled-in table is the file data/surrogate/static_d02.csv: the same ΔP_c, to the digit.
  const std::string point = " --t-um 3 --w-um 2.4 --gs-n-per-m 5e-6 --kappa-j 2e-19 --json ";
  const CliRun built_in = run("predict" + point + tmp("default.json"));
  ASSERT_EQ(built_in.rc, 0) << built_in.out;
  const CliRun file = run("predict --table " + src("data/surrogate/static_d02.csv") + point + tmp("file.json"));
  ASSERT_EQ(file.rc, 0) << file.out;
  const auto d = read_json(tmp("default.json")), f = read_json(tmp("file.json"));
  EXPECT_EQ(d["dp_c_pa"].get<double>(), f["dp_c_pa"].get<double>());
  EXPECT_EQ(d["table"], "data/surrogate/static_d02.csv (built in)");
  EXPECT_NE(built_in.out.find("table: data/surrogate/static_d02.csv (built in)"), std::string::npos) << built_in.out;
  for (const char* key : {"source", "resolution", "code_version"})
    EXPECT_EQ(d["table_provenance"][key], f["table_provenance"][key]) << key;
  EXPECT_NE(d["table_provenance"]["resolution"].get<std::string>().find("d/R0 = 0.200"), std::string::npos);
  // fit, design and isostiffness name it too.
  const std::string data = src("data/measured/synthetic_example.csv");
  for (const std::string& cmd :
       {"fit --data " + data + " --method ceres", std::string("design --healthy-gs 5.3e-6 --stiff-gs 16e-6"),
        std::string("isostiffness --t-um 3 --gs-list 5e-6 10e-6 --n-w 4")}) {
    const CliRun r = run(cmd + " --json " + tmp("named.json"));
    ASSERT_EQ(r.rc, 0) << cmd << "\n" << r.out;
    EXPECT_EQ(read_json(tmp("named.json"))["table"], "data/surrogate/static_d02.csv (built in)") << cmd;
    EXPECT_NE(r.out.find("table: data/surrogate/static_d02.csv (built in)"), std::string::npos) << r.out;
  }
  // An optimum on a fabrication bound is named, and so is the model's edge when the bound is it.
  const CliRun edge = run("design --healthy-gs 5.3e-6 --stiff-gs 16e-6 --t-range 2.6 4.2 --w-range 1.5 3.4 --json " +
                          tmp("edge.json"));
  ASSERT_EQ(edge.rc, 0) << edge.out;
  const auto bounds = read_json(tmp("edge.json"))["on_bounds"];
  ASSERT_EQ(bounds.size(), 1u) << bounds;
  EXPECT_EQ(bounds[0], "--t-range high bound, which is the model's edge");
  const CliRun inside = run("design --healthy-gs 5.3e-6 --stiff-gs 16e-6 --t-range 2.6 3.4 --w-range 1.5 3.4 --json " +
                            tmp("inside.json"));
  ASSERT_EQ(inside.rc, 0) << inside.out;
  EXPECT_EQ(read_json(tmp("inside.json"))["on_bounds"][0], "--t-range high bound");
}

TEST(CalibrationCli, BadInputExits2NamingTheProblem) {
  CliRun r = run("predict --model young-laplace");
  EXPECT_EQ(r.rc, 2);
  EXPECT_NE(r.out.find("--tension-n-per-m"), std::string::npos) << r.out;
  r = run("predict --model magic" + table());
  EXPECT_EQ(r.rc, 2);
  EXPECT_NE(r.out.find("--model"), std::string::npos) << r.out;
  const std::string bad_table = write_text("bad_table.csv", "t_over_r0,w_over_r0,kappa_hat,f\n0.7,0.5,0.001,1\n");
  r = run("predict --table " + bad_table);
  EXPECT_EQ(r.rc, 2);
  EXPECT_NE(r.out.find("provenance"), std::string::npos) << r.out;
}

TEST(CalibrationCli, BadMeasurementCsvExits2NamingLineAndColumn) {
  const std::string head = "t_um,w_um,dp_c_pa,sigma_pa,group,source\n";
  const std::string path = write_text("bad.csv", "# comment\n" + head + "3.0,2.4,4.5,0.3,h,s\n3.0,2.4,4.5,-0.3,h,s\n");
  for (const std::string& sub : {"fit" + table(), std::string("young-laplace")}) {
    const CliRun r = run(sub + " --data " + path);
    EXPECT_EQ(r.rc, 2) << r.out;
    EXPECT_NE(r.out.find("line 4 column 'sigma_pa'"), std::string::npos) << r.out;
  }
  const CliRun r = run("fit" + table() + " --data " + write_text("bad2.csv", head + "3.0,x,4.5,0.3,h,s\n"));
  EXPECT_EQ(r.rc, 2);
  EXPECT_NE(r.out.find("line 2 column 'w_um'"), std::string::npos) << r.out;
}

TEST(CalibrationCli, FitWritesTheKeysScriptsRelyOn) {
  const CliRun r = run("fit" + table() + " --data " + src("data/measured/synthetic_example.csv") + " --method both --json " +
                    tmp("fit.json") + " --png " + tmp("fit.png"));
  ASSERT_EQ(r.rc, 0) << r.out;
  const auto j = read_json(tmp("fit.json"));
  ASSERT_EQ(j["groups"].size(), 3u);
  for (const auto& g : j["groups"]) {
    for (const char* key : {"group", "n_points", "gs_n_per_m", "gs_ci95_n_per_m", "kappa_j", "kappa_ci95_j",
                            "nlopt_gs_n_per_m", "nlopt_kappa_j", "yl_tension_n_per_m", "wrss_model", "wrss_young_laplace",
                            "aic_model", "aic_young_laplace", "wall_s"})
      EXPECT_TRUE(g.contains(key)) << key;
    EXPECT_EQ(g["gs_ci95_n_per_m"].size(), 2u);
    EXPECT_EQ(g["n_points"].get<int>(), 25);
  }
  // The example was drawn at G_s = 5.3, 16, 21 µN/m with 5 % noise.
  const double truth[3] = {5.3e-6, 16e-6, 21e-6};
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(j["groups"][k]["gs_n_per_m"].get<double>() / truth[k], 1.0, 0.05);
  EXPECT_TRUE(std::ifstream(tmp("fit.png")).good());
}

// A model error widens the G_s interval and is recorded; the estimate stays near the truth.
TEST(CalibrationCli, FitModelCvWidensTheIntervals) {
  const std::string fit = "fit" + table() + " --data " + src("data/measured/synthetic_example.csv") + " --method ceres";
  ASSERT_EQ(run(fit + " --json " + tmp("fit_cv0.json")).rc, 0);
  const CliRun r = run(fit + " --model-cv 0.15 --json " + tmp("fit_cv15.json"));
  ASSERT_EQ(r.rc, 0) << r.out;
  const auto a = read_json(tmp("fit_cv0.json")), b = read_json(tmp("fit_cv15.json"));
  EXPECT_DOUBLE_EQ(b["model_cv"].get<double>(), 0.15);
  for (int k = 0; k < 3; ++k) {
    const auto& ga = a["groups"][k];
    const auto& gb = b["groups"][k];
    const double wa = ga["gs_ci95_n_per_m"][1].get<double>() - ga["gs_ci95_n_per_m"][0].get<double>();
    const double wb = gb["gs_ci95_n_per_m"][1].get<double>() - gb["gs_ci95_n_per_m"][0].get<double>();
    EXPECT_GT(wb, 1.5 * wa) << ga["group"];
    EXPECT_LT(gb["wrss_model"].get<double>(), ga["wrss_model"].get<double>()) << ga["group"];
    EXPECT_NEAR(gb["gs_n_per_m"].get<double>() / ga["gs_n_per_m"].get<double>(), 1.0, 0.05) << ga["group"];
  }
  EXPECT_EQ(run(fit + " --model-cv 2").rc, 2);
}

TEST(CalibrationCli, YoungLaplaceFitsTensionPerGroup) {
  const CliRun r = run("young-laplace --data " + src("data/measured/synthetic_example.csv") + " --json " + tmp("ylfit.json"));
  ASSERT_EQ(r.rc, 0) << r.out;
  const auto j = read_json(tmp("ylfit.json"));
  ASSERT_EQ(j["groups"].size(), 3u);
  const auto ci = j["groups"][0]["yl_tension_ci95_n_per_m"];
  EXPECT_LT(ci[0].get<double>(), j["groups"][0]["yl_tension_n_per_m"].get<double>());
  EXPECT_GT(ci[1].get<double>(), j["groups"][0]["yl_tension_n_per_m"].get<double>());
  EXPECT_EQ(run("young-laplace").rc, 2);  // neither --tension-n-per-m nor --data
}

TEST(CalibrationCli, DesignWritesTheKeysScriptsRelyOn) {
  const CliRun r = run("design" + table() + " --healthy-gs 5.3e-6 --stiff-gs 16e-6 --spread-cv 0.1 --t-range 2.6 4.0 "
                    "--w-range 1.7 3.2 --max-dp-pa 30 --map-n 11 --json " + tmp("design.json") + " --png " + tmp("design.png"));
  ASSERT_EQ(r.rc, 0) << r.out;
  const auto j = read_json(tmp("design.json"));
  for (const char* key : {"t_um", "w_um", "dp_c_healthy_pa", "dp_c_stiff_pa", "separation", "wall_s"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_GE(j["t_um"].get<double>(), 2.6);
  EXPECT_LE(j["w_um"].get<double>(), 3.2);
  EXPECT_LE(j["dp_c_stiff_pa"].get<double>() + 2 * j["sd_stiff_pa"].get<double>(), 30.0 + 1e-6);
  EXPECT_EQ(run("design" + table() + " --healthy-gs 5e-6 --stiff-gs 4e-6").rc, 2);
  EXPECT_EQ(run("design" + table() + " --t-range 3.0").rc, 2);
}

TEST(CalibrationCli, IsostiffnessWritesCurves) {
  const CliRun r = run("isostiffness" + table() + " --t-um 3 --gs-list 5.3e-6 21e-6 --n-w 5 --csv " + tmp("iso.csv") +
                    " --json " + tmp("iso.json") + " --png " + tmp("iso.png"));
  ASSERT_EQ(r.rc, 0) << r.out;
  EXPECT_EQ(r.out.find("gnuplot failed"), std::string::npos) << r.out;
  EXPECT_GT(std::ifstream(tmp("iso.png"), std::ios::binary | std::ios::ate).tellg(), 0);  // a plot, not an empty file
  const auto j = read_json(tmp("iso.json"));
  ASSERT_EQ(j["curves"].size(), 2u);
  const auto soft = j["curves"][0]["dp_c_pa"], stiff = j["curves"][1]["dp_c_pa"];
  for (int k = 0; k < 5; ++k) EXPECT_GT(stiff[k].get<double>(), soft[k].get<double>());
  for (int k = 1; k < 5; ++k) EXPECT_LT(soft[k].get<double>(), soft[k - 1].get<double>());  // falls with w
  std::ifstream csv(tmp("iso.csv"));
  std::string line;
  int rows = 0;
  while (std::getline(csv, line)) rows += !line.empty() && line[0] != '#';
  EXPECT_EQ(rows, 6);  // header + 5
}

TEST(CalibrationCli, SceneFileSetsCalibrationOptions) {
  const std::string cfg = write_text("design.toml", "healthy-gs = 5.3e-6\nstiff-gs = 21e-6\nmax-dp-pa = 40.0\nmap-n = 5\n");
  const CliRun r = run("design" + table() + " --config " + cfg + " --json " + tmp("dcfg.json"));
  ASSERT_EQ(r.rc, 0) << r.out;
  EXPECT_DOUBLE_EQ(read_json(tmp("dcfg.json"))["stiff_gs_n_per_m"].get<double>(), 21e-6);
}

TEST(CalibrationCli, CheckTableReportsHoldoutErrors) {
  const CliRun r = run("predict --check-table" + table() + " --json " + tmp("check.json"));
  ASSERT_EQ(r.rc, 0) << r.out;
  const auto j = read_json(tmp("check.json"));
  ASSERT_EQ(j["holdout"].size(), 3u);
  for (const auto& a : j["holdout"]) {
    EXPECT_GT(a["n_held_out"].get<int>(), 0);
    EXPECT_LT(a["max_rel_error"].get<double>(), 0.02);
  }
  const CliRun d = run("predict --check-table");  // the built-in default
  EXPECT_EQ(d.rc, 0) << d.out;
  EXPECT_NE(d.out.find("table: data/surrogate/static_d02.csv (built in)"), std::string::npos) << d.out;
}

// Each shipped SPH table is exactly what its database says: `pcrit table` on a copy of its
// data/sweeps/ database (the copy keeps the repository's file untouched) writes the same nodes, the
// same censored ones included, and the table names the runs' code version.
struct ShippedSphTable {
  const char* name;           // the test's label
  const char* db;             // data/sweeps/…
  const char* csv;            // data/surrogate/…
  const char* table_options;  // what the table's own command adds (its `command:` line)
  std::size_t nodes, censored;
  const char* code_version;
};

void PrintTo(const ShippedSphTable& c, std::ostream* os) { *os << c.csv; }

class ShippedSphTableTest : public testing::TestWithParam<ShippedSphTable> {};

TEST_P(ShippedSphTableTest, IsTheOneItsDatabaseWrites) {
  const ShippedSphTable& c = GetParam();
  const std::string db = tmp(std::string(c.name) + "_copy.sqlite");
  {
    std::ifstream in(src(c.db), std::ios::binary);
    ASSERT_TRUE(in.good());
    std::ofstream(db, std::ios::binary) << in.rdbuf();
  }
  const std::string out = tmp(std::string(c.name) + "_rebuilt.csv");
  const CliRun r = run("table --db " + db + " --out " + out + " " + c.table_options);
  ASSERT_EQ(r.rc, 0) << r.out;
  const auto shipped = pcrit::calib::load_surrogate_table(src(c.csv));
  const auto rebuilt = pcrit::calib::load_surrogate_table(out);
  ASSERT_EQ(shipped.f.size(), c.nodes);
  ASSERT_EQ(rebuilt.f.size(), shipped.f.size());
  for (std::size_t n = 0; n < shipped.f.size(); ++n) EXPECT_NEAR(rebuilt.f[n], shipped.f[n], 1e-8 * shipped.f[n]) << n;
  EXPECT_EQ(rebuilt.t_hat, shipped.t_hat);
  EXPECT_EQ(rebuilt.w_hat, shipped.w_hat);
  EXPECT_EQ(rebuilt.kappa_hat, shipped.kappa_hat);
  EXPECT_EQ(rebuilt.censored, shipped.censored);
  EXPECT_EQ(static_cast<std::size_t>(std::count(shipped.censored.begin(), shipped.censored.end(), 1)), c.censored);
  EXPECT_EQ(shipped.provenance.at("code_version"), c.code_version);
  EXPECT_EQ(shipped.provenance.at("resolution"), rebuilt.provenance.at("resolution"));
}

INSTANTIATE_TEST_SUITE_P(
    CalibrationCli, ShippedSphTableTest,
    testing::Values(
        // d = 0.3 R0, T 2.6–4.0 × w 2.4–3.2 µm × 3 κ (docs/results.md)
        ShippedSphTable{"sph_d03", "data/sweeps/sph_d03.sqlite", "data/surrogate/sph_d03.csv", "", 27, 0,
                        "src:dd283867e501"},
        // d = 0.2 R0, the narrow-pore column w 1.7–2.0 µm; its T 2.6, w 1.7 µm corner tears the membrane
        // (docs/results.md)
        ShippedSphTable{"sph_d02_narrow", "data/sweeps/sph_d02_narrow.sqlite", "data/surrogate/sph_d02_narrow.csv",
                        "--censor membrane_stretch", 18, 3, "src:9484c4d91f78"}),
    [](const testing::TestParamInfo<ShippedSphTable>& i) { return std::string(i.param.name); });
