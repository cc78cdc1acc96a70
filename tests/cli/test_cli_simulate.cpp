// pcrit simulate / critical / sweep: bad input exits 2, a tripped guard exits 3 naming it,
// and nothing is printed as a result.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cstdio>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "tests/cli/cli_runner.hpp"

namespace pcrit::test {
namespace {

const std::string kCoarse = " --config " + source_path("data/scenes/wu2015.toml") + " --d-over-r0 0.4";

TEST(SimulateCli, TrippedGuardExitsThreeNamingGuardAndStep) {
  // An edge-ratio bound of 1.0001 trips as soon as the membrane deforms at all.
  const CliResult r = run_pcrit("simulate" + kCoarse + " --dp-pa 6 --t-max-s 0.01 --max-edge-ratio 1.0001");
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("membrane_stretch"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("step"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("outcome"), std::string::npos) << r.output;
}

TEST(SimulateCli, MachGuardExitsThree) {
  const CliResult r = run_pcrit("simulate" + kCoarse + " --dp-pa 6 --t-max-s 0.01 --max-mach 1e-9");
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("'mach'"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("particle id "), std::string::npos) << r.output;  // the fastest one, named
  EXPECT_TRUE(r.output.find("from the wall") != std::string::npos || r.output.find("inside the wall") != std::string::npos)
      << r.output;
}

TEST(SimulateCli, AnUndecidedRunGoesOnToTwiceItsTMaxAtEachRetryAsOneLongerRunWould) {
  // 0.5 ms is far too short for a verdict: with two retries the run goes on to 1 and then 2 ms,
  // and ends where one run to 2 ms ends, step for step.
  const std::string dir = ::testing::TempDir();
  const auto summary = [&](const std::string& opts, const std::string& name) {
    const CliResult r = run_pcrit("simulate" + kCoarse + " --dp-pa 6" + opts + " --json " + dir + name);
    EXPECT_EQ(r.exit_code, 0) << r.output;
    std::ifstream in(dir + name);
    return nlohmann::json::parse(in);
  };
  const auto retried = summary(" --t-max-s 0.0005 --undecided-retries 2", "retried.json");
  const auto once = summary(" --t-max-s 0.002 --undecided-retries 0", "once.json");
  EXPECT_EQ(retried["outcome"], "undecided");
  EXPECT_DOUBLE_EQ(retried["t_max_reached_s"].get<double>(), 0.002);
  EXPECT_EQ(retried["steps"], once["steps"]);
  EXPECT_EQ(retried["t_sim_s"], once["t_sim_s"]);
  EXPECT_EQ(retried["max_velocity_m_per_s"], once["max_velocity_m_per_s"]);
  // The healthy membrane's fastest mode never holds the step, so no step is spent on it.
  EXPECT_DOUBLE_EQ(once["steps_over_fluid_limit"].get<double>(), 1.0);
}

// --start static: the run begins at the static equilibrium the cell holds at --dp-pa (in the taper,
// its centre past the taper's start at 12 µm), not flat in the chamber (centre at 6 µm), and says so.
TEST(SimulateCli, AStaticStartBeginsAtTheStaticEquilibriumInTheFunnel) {
  const std::string dir = ::testing::TempDir() + "static_start/";
  const CliResult r = run_pcrit("simulate" + kCoarse + " --dp-pa 6 --t-max-s 0.0005 --undecided-retries 0 --ramp-over-tau 0"
                                " --start static --out " + dir + " --json " + dir + "summary.json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("start: the static equilibrium at 6 Pa"), std::string::npos) << r.output;
  std::ifstream in(dir + "summary.json");
  const auto j = nlohmann::json::parse(in);
  EXPECT_EQ(j["start"]["shape"], "static");
  EXPECT_DOUBLE_EQ(j["start"]["dp_pa"].get<double>(), 6.0);
  std::ifstream traj(dir + "trajectory.csv");
  std::string header, first;
  std::getline(traj, header);
  std::getline(traj, first);
  const double x_c_um = std::stod(first.substr(first.find(',') + 1));
  EXPECT_GT(x_c_um, 12.0) << first;
  const CliResult bad = run_pcrit("simulate" + kCoarse + " --dp-pa 6 --t-max-s 0.0005 --start warm");
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_NE(bad.output.find("--start"), std::string::npos) << bad.output;
}

TEST(SimulateCli, AReynoldsBoundRunsAtTheDensityScaleThatHoldsItAtThatPressure) {
  // The estimated Re is ρ S u T/μ_out with u ∝ ΔP (Stokes), so the scale that holds it is ∝ 1/ΔP,
  // at most the scene's 20; without the bound the scene's scale is kept.
  const std::string dir = ::testing::TempDir();
  auto scale_at = [&](const std::string& opts) {
    const CliResult r = run_pcrit("simulate" + kCoarse + " --t-max-s 0.0001 --undecided-retries 0" + opts +
                                  " --json " + dir + "re_bound.json");
    EXPECT_EQ(r.exit_code, 0) << r.output;
    std::ifstream in(dir + "re_bound.json");
    return nlohmann::json::parse(in).at("density_scale").get<double>();
  };
  const double at_50 = scale_at(" --dp-pa 50 --reynolds-max 0.1");
  const double at_100 = scale_at(" --dp-pa 100 --reynolds-max 0.1");
  EXPECT_LT(at_50, 20.0);
  EXPECT_NEAR(at_50 / at_100, 2.0, 1e-9);
  EXPECT_EQ(scale_at(" --dp-pa 6"), 20.0);
  // A slow run keeps the scene's scale. (At 0.5 Pa this coarse start is violent with either background
  // pressure setting: Ma 0.35 within 47 steps, or `mach` at step 10.)
  EXPECT_EQ(scale_at(" --dp-pa 1 --reynolds-max 0.1"), 20.0);
}

// --block-rule observation: blocked when not through one window after the front entered the taper, here
// 1 τ_cell (4.68 ms) after the cell, started at x = 8 µm, first reaches the taper; a start the walls do not
// leave room for exits 2 naming the field and its range.
TEST(SimulateCli, AnObservedCellIsBlockedOneWindowAfterItsFrontEnteredTheTaper) {
  const std::string dir = ::testing::TempDir();
  const CliResult r = run_pcrit("simulate" + kCoarse + " --dp-pa 6 --cell-start-x-um 8 --block-rule observation"
                                " --block-window-over-tau 1 --t-max-s 0.02 --undecided-retries 0 --json " + dir + "observed.json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("blocked: not through"), std::string::npos) << r.output;
  std::ifstream in(dir + "observed.json");
  const auto j = nlohmann::json::parse(in);
  EXPECT_EQ(j["outcome"], "blocked");
  EXPECT_EQ(j["block_rule"], "observation");
  EXPECT_EQ(j["run_options"]["coupling"]["cell_start_x_m"], 8e-6);
  const double entry = j["funnel_entry_t_s"].get<double>(), window = j["block_window_s"].get<double>();
  EXPECT_GT(entry, 0.0);  // the front starts at 11.85 µm, short of the taper at 12 µm
  EXPECT_GE(j["t_sim_s"].get<double>(), entry + window);
  EXPECT_LE(j["t_sim_s"].get<double>(), entry + window + 0.25 * j["tau_s"].get<double>() * (1 + 1e-9));  // one sample
  const CliResult bad = run_pcrit("simulate" + kCoarse + " --dp-pa 6 --cell-start-x-um 20");
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_NE(bad.output.find("cell_start_x_um = 20 is out of range: 3.85 to 8.5"), std::string::npos) << bad.output;
}

TEST(SimulateCli, BadRunOptionsExitTwo) {
  for (const std::string bad : {" --t-max-s -1", " --substep-safety 2", " --vtk-every -3", " --wall-range-over-d 0",
                                 " --membrane-wall-contact glue", " --barrier-range-over-d 0.9",
                                 " --block-probe-um 2", " --block-probe-um -0.1", " --pressure-mach 0.5",
                                 " --pressure-mach 0", " --undecided-retries 6", " --reynolds-max -1"}) {
    const CliResult r = run_pcrit("simulate" + kCoarse + bad);
    EXPECT_EQ(r.exit_code, 2) << bad << ": " << r.output;
    EXPECT_NE(r.output.find(bad.substr(1, bad.find(' ', 1) - 1)), std::string::npos) << r.output;
  }
}

TEST(CriticalCli, BadBisectionOptionsExitTwo) {
  CliResult r = run_pcrit("critical" + kCoarse + " --tol 0");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--tol"), std::string::npos) << r.output;
  r = run_pcrit("critical" + kCoarse + " --dp-min-pa 10 --dp-max-pa 5");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--dp-min-pa"), std::string::npos) << r.output;
}

TEST(SweepCli, APointThatBlowsUpExitsThreeAfterTheOthers) {
  // Every run trips the edge-ratio guard: each point is reported as a numerical failure in the
  // CSV, the sweep still visits all, and it exits 3 naming them instead of writing a table.
  const std::string dir = ::testing::TempDir();
  std::remove((dir + "fail.db").c_str());
  const CliResult r = run_pcrit("sweep" + kCoarse + " --t-max-s 0.01 --max-edge-ratio 1.0001 --grid \"t_um=3.0,3.6 w_um=2.4,3.0 kappa_j=2e-19,4e-19\" --db " +
                                dir + "fail.db --csv " + dir + "fail.csv --surrogate-table " + dir + "fail_table.csv");
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("8 point(s) failed"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("[8/8]"), std::string::npos) << r.output;
  std::ifstream csv(dir + "fail.csv");
  std::string text((std::istreambuf_iterator<char>(csv)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("numerical_failure (numerical failure: guard 'membrane_stretch'"), std::string::npos) << text;
  EXPECT_FALSE(std::ifstream(dir + "fail_table.csv").good());
  // Nor does `pcrit table` from the same database: it names the points with no converged result.
  const CliResult t = run_pcrit("table --db " + dir + "fail.db --out " + dir + "fail_table.csv");
  EXPECT_EQ(t.exit_code, 3) << t.output;
  EXPECT_NE(t.output.find("8 point(s) have no converged result"), std::string::npos) << t.output;
  EXPECT_NE(t.output.find("guard 'membrane_stretch'"), std::string::npos) << t.output;
  EXPECT_FALSE(std::ifstream(dir + "fail_table.csv").good());
}

TEST(SweepCli, GridAndDatabaseAreChecked) {
  CliResult r = run_pcrit("sweep" + kCoarse + " --grid \"w_um=1.8:3.0\" --db " + ::testing::TempDir() + "s.db");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--grid"), std::string::npos) << r.output;
  r = run_pcrit("sweep" + kCoarse + " --grid \"w_um=1.8,2.4\"");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--db"), std::string::npos) << r.output;
  r = run_pcrit("sweep" + kCoarse + " --grid \"t_um=2.0\" --db " + ::testing::TempDir() + "s.db");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("t-um"), std::string::npos) << r.output;
}


// With the mesh turn as a grid axis, the sweep's table and `pcrit table` on its database both make
// a node the mean of its turns and name the turns in the provenance.
TEST(SweepCli, AMeshTurnAxisIsAveragedIntoEachNode) {
  const std::string dir = ::testing::TempDir();
  std::remove((dir + "turns.db").c_str());
  const std::string sweep = "sweep --config " + source_path("data/scenes/wu2015.toml") +
                            " --d-over-r0 0.3 --method quasi-static --dp-step-pa 2 --tol 0.05 --db " + dir +
                            "turns.db --grid \"cell_turn_deg=0,45 t_um=3.0,3.6 w_um=2.7,3.0 kappa_j=2e-19,4e-19\" --csv " +
                            dir + "turns.csv --surrogate-table " + dir + "turns_table.csv";
  CliResult r = run_pcrit(sweep);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = run_pcrit("table --db " + dir + "turns.db --out " + dir + "turns_from_db.csv");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("8 points, 2 × 2 × 2 nodes"), std::string::npos) << r.output;
  // The node T 3.0, w 2.7 µm, κ 2e-19 J: the mean of its two turns' ΔP_c (CSV rows 1 and 9).
  std::ifstream csv(dir + "turns.csv");
  std::string line;
  std::vector<double> dp;
  std::getline(csv, line);
  while (std::getline(csv, line)) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string x; std::getline(ss, x, ',');) f.push_back(x);
    if (std::stod(f[1]) == 3.0 && std::stod(f[2]) == 2.7 && std::stod(f[3]) == 2e-19) dp.push_back(std::stod(f[4]));
  }
  ASSERT_EQ(dp.size(), 2u);
  for (const char* table : {"turns_table.csv", "turns_from_db.csv"}) {
    std::ifstream in(dir + table);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_NE(text.find("# mesh_turns: each node the mean over 2 turns of the cell's mesh (0, 45°)"), std::string::npos)
        << table << "\n" << text;
    r = run_pcrit(std::string("predict --table ") + dir + table + " --t-um 3.0 --w-um 2.7 --kappa-j 2e-19 --json " + dir +
                  "turns_pred.json");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    std::ifstream pred(dir + "turns_pred.json");
    const std::string p((std::istreambuf_iterator<char>(pred)), std::istreambuf_iterator<char>());
    EXPECT_NEAR(std::stod(p.substr(p.find("\"dp_c_pa\":") + 10)) / (0.5 * (dp[0] + dp[1])), 1.0, 1e-5) << table;
  }
}

// A quasi-static sweep over a 2 × 2 × 2 grid becomes a surrogate table that reproduces the
// sweep at its nodes, with the provenance the table format requires; a rerun is served from
// the database (resume), and a sweep that cannot cover a grid writes no table.
TEST(SweepCli, QuasiStaticSweepWritesASurrogateTable) {
  const std::string dir = ::testing::TempDir();
  std::remove((dir + "qs.db").c_str());  // the first run must compute (TempDir outlives the test)
  const std::string base = "sweep --config " + source_path("data/scenes/wu2015.toml") +
                           " --d-over-r0 0.3 --method quasi-static --dp-step-pa 2 --tol 0.05 --db " + dir +
                           "qs.db --grid \"t_um=3.0,3.6 w_um=2.7,3.0 kappa_j=2e-19,4e-19\" --csv " + dir + "qs.csv";
  CliResult r = run_pcrit(base + " --surrogate-table " + dir + "qs_table.csv");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // Progress: each run of the bisection, and each point by its coordinates as given.
  EXPECT_NE(r.output.find("  ΔP = "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("[8/8] t-um=3.6 w-um=3 kappa-j=4e-19 "), std::string::npos) << r.output;
  std::ifstream table(dir + "qs_table.csv");
  std::string text((std::istreambuf_iterator<char>(table)), std::istreambuf_iterator<char>());
  for (const char* key : {"# source: quasi-static", "# resolution: d/R0 = 0.3", "# code_version:", "# command: pcrit sweep"})
    EXPECT_NE(text.find(key), std::string::npos) << key << "\n" << text;
  EXPECT_EQ(text.find("# date:"), std::string::npos) << text;
  // ΔP_c at a node from the table equals the sweep's.
  std::ifstream csv(dir + "qs.csv");
  std::string header, row;
  std::getline(csv, header);
  std::getline(csv, row);  // t = 3.0, w = 2.7, κ = 2e-19
  const double dp_sweep = std::stod(row.substr(row.find(',', row.find(',', row.find(',') + 1) + 1) + 1));
  r = run_pcrit("predict --model surrogate --table " + dir + "qs_table.csv --t-um 3.0 --w-um 2.7 --kappa-j 2e-19 --json " +
                dir + "qs_pred.json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream pred(dir + "qs_pred.json");
  std::string ptext((std::istreambuf_iterator<char>(pred)), std::istreambuf_iterator<char>());
  const auto at = ptext.find("\"dp_c_pa\":");
  ASSERT_NE(at, std::string::npos) << ptext;
  EXPECT_NEAR(std::stod(ptext.substr(at + 10)) / dp_sweep, 1.0, 1e-5) << ptext;  // the CSV has 6 digits
  // `pcrit table` writes the same nodes from the database alone, with the runs' provenance.
  r = run_pcrit("table --db " + dir + "qs.db --out " + dir + "qs_from_db.csv --json " + dir + "qs_from_db.json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("8 points, 2 × 2 × 2 nodes"), std::string::npos) << r.output;
  const auto data_rows = [](const std::string& path) {
    std::ifstream in(path);
    std::string line, rows;
    while (std::getline(in, line))
      if (!line.empty() && line[0] != '#') rows += line + "\n";
    return rows;
  };
  EXPECT_EQ(data_rows(dir + "qs_from_db.csv"), data_rows(dir + "qs_table.csv"));
  std::ifstream from_db(dir + "qs_from_db.csv");
  const std::string db_text((std::istreambuf_iterator<char>(from_db)), std::istreambuf_iterator<char>());
  for (const char* key : {"# source: quasi-static", "# resolution: d/R0 = 0.300, bisection tol 0.050", "# code_version: src:",
                          "# command: pcrit table"})
    EXPECT_NE(db_text.find(key), std::string::npos) << key << "\n" << db_text;
  EXPECT_EQ(db_text.find("# date:"), std::string::npos) << db_text;
  EXPECT_EQ(run_pcrit("table --db " + dir + "nonexistent.db --out " + dir + "x.csv").exit_code, 2);
  // Rerun: every point from the store.
  r = run_pcrit(base);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output.find("converged\n"), std::string::npos) << "a point was recomputed: " << r.output;
  // The table as each point's first guess: the first pressure tried is 0.9 × its ΔP_c there.
  r = run_pcrit("critical --config " + source_path("data/scenes/wu2015.toml") +
                " --d-over-r0 0.3 --method quasi-static --replicas 1 --dp-step-pa 2 --tol 0.05 --t-um 3.0 --w-um 2.7 --kappa-j "
                "2e-19 --dp-guess-table " + dir + "qs_table.csv --dp-guess-scale 0.9 --expand-factor 1.2 --json " + dir +
                "qs_guess.json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream guess(dir + "qs_guess.json");
  std::string gtext((std::istreambuf_iterator<char>(guess)), std::istreambuf_iterator<char>());
  const auto first = gtext.find("\"dp_pa\":");
  ASSERT_NE(first, std::string::npos) << gtext;
  EXPECT_NEAR(std::stod(gtext.substr(first + 8)) / (0.9 * dp_sweep), 1.0, 1e-5) << gtext;
  // A guess needs a table, and a fixed guess and a table exclude each other.
  for (const std::string& bad : std::vector<std::string>{" --dp-guess-scale 0.5", " --dp-guess-pa 5 --dp-guess-table " + dir + "qs_table.csv",
                                " --dp-guess-table /nonexistent.csv", " --expand-factor 1"}) {
    r = run_pcrit("critical" + kCoarse + bad);
    EXPECT_EQ(r.exit_code, 2) << bad << ": " << r.output;
    EXPECT_NE(r.output.find(bad.substr(1, bad.find(' ', 1) - 1)), std::string::npos) << bad << ": " << r.output;
  }
  // One axis only: not a full (T, w, κ̂) grid.
  r = run_pcrit("sweep --config " + source_path("data/scenes/wu2015.toml") +
                " --d-over-r0 0.3 --method quasi-static --dp-step-pa 2 --tol 0.05 --db " + dir +
                "qs.db --grid \"w_um=2.7,3.0\" --surrogate-table " + dir + "qs_bad.csv");
  EXPECT_EQ(r.exit_code, 2) << r.output;  // refused before any run
  EXPECT_NE(r.output.find("--surrogate-table"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("ΔP_c ="), std::string::npos) << "a point ran: " << r.output;
  // Learning the guess's scale from finished points needs a table to scale.
  r = run_pcrit("sweep --config " + source_path("data/scenes/wu2015.toml") +
                " --d-over-r0 0.3 --method quasi-static --db " + dir + "qs.db --grid \"w_um=2.7,3.0\" --dp-guess-learn");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--dp-guess-table"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace pcrit::test
