// A surrogate table from a sweep database's finished points (`pcrit table`): one configuration,
// a full grid, retried points taken from their converged result and named.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "calibration/table_from_store.hpp"
#include "solver/common/errors.hpp"

namespace pcrit::calib {
namespace {

using nlohmann::json;

StoredCriticalRow row(double t_um, double w_um, double kappa_j, double dp_c_pa, bool converged,
                      double d_over_r0 = 0.3, double initial_dp_pa = 3.0, int undecided_retries = 1,
                      double t_max_growth = 2.0) {
  const json scene = {{"t-um", t_um},      {"w-um", w_um},           {"gs-n-per-m", 5e-6}, {"kappa-j", kappa_j},
                      {"r0-um", 3.9},      {"d-over-r0", d_over_r0}, {"density-scale", 7.5}};
  const json evaluation = {{"scene", scene}, {"run", {{"model", "sph-membrane"}}}, {"code_version", "src:abc"}};
  const json bisection = {{"evaluation_key", "e"}, {"rel_tol", 0.1}, {"initial_dp_pa", initial_dp_pa},
                          {"expand_factor", 1.2},    {"undecided_retries", undecided_retries},
                          {"t_max_growth", t_max_growth}};
  StoredCriticalRow r;
  r.bisection_json = bisection.dump();
  r.evaluation_json = evaluation.dump();
  r.result = {dp_c_pa, 0.95 * dp_c_pa, 1.05 * dp_c_pa, converged,
              converged ? "converged" : "numerical_failure (numerical failure: guard 'mach' tripped at step 7: …)", 4,
              100.0};
  return r;
}

// A 2 × 2 × 2 grid, ΔP_c = 10 T w κ/1e-19 (any positive numbers do).
std::vector<StoredCriticalRow> grid() {
  std::vector<StoredCriticalRow> rows;
  for (double k : {1e-19, 4e-19})
    for (double t : {2.6, 4.0})
      for (double w : {2.4, 3.2}) rows.push_back(row(t, w, k, 10.0 * t * w * k / 1e-19, true));
  return rows;
}

// The grid's rows with the cell's mesh turned by `turn` degrees and ΔP_c scaled by `factor`.
std::vector<StoredCriticalRow> turned_grid(double turn, double factor) {
  std::vector<StoredCriticalRow> rows = grid();
  for (auto& r : rows) {
    json e = json::parse(r.evaluation_json);
    e["scene"]["cell-turn-deg"] = turn;
    r.evaluation_json = e.dump();
    r.result.dp_c_pa *= factor;
  }
  return rows;
}

TEST(TableFromStore, PointsThatDifferOnlyInTheMeshTurnAreOneNodeTheirMean) {
  std::vector<StoredCriticalRow> rows;
  for (const auto& [turn, factor] : std::vector<std::pair<double, double>>{{0.0, 0.9}, {30.0, 1.0}, {60.0, 1.1}}) {
    const auto g = turned_grid(turn, factor);
    rows.insert(rows.end(), g.begin(), g.end());
  }
  const TableFromStore t = table_from_store(rows, "pcrit table");
  EXPECT_EQ(t.points, 8);
  const double r0 = 3.9e-6, gs = 5e-6;
  // Node T 2.6, w 2.4, κ 1e-19: the mean of 0.9, 1.0 and 1.1 × 62.4 Pa.
  EXPECT_NEAR(t.table.at(0, 0, 0), 62.4 * r0 / gs, 1e-9);
  const std::string turns = t.table.provenance.at("mesh_turns");
  EXPECT_NE(turns.find("3 turns"), std::string::npos) << turns;
  EXPECT_NE(turns.find("0, 30, 60°"), std::string::npos) << turns;
  // Standard error of the mean of 0.9, 1.0, 1.1 (relative): 0.1/√3 = 5.8 %.
  EXPECT_NE(turns.find("5.8 % at most"), std::string::npos) << turns;
  // A node missing a turn would average another mesh: refused, naming it.
  rows.pop_back();
  try {
    table_from_store(rows, "pcrit table");
    FAIL() << "a node without one of the turns was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("the same mesh turns"), std::string::npos) << e.what();
  }
}

TEST(TableFromStore, RetriedPointsAreTakenFromTheirConvergedResultAndNamed) {
  std::vector<StoredCriticalRow> rows = grid();
  // T 4.0, w 2.4, κ 1e-19: failed first, converged on a rerun from another first pressure.
  rows.insert(rows.begin(), row(4.0, 2.4, 1e-19, 0.0, false));
  rows[3] = row(4.0, 2.4, 1e-19, 7.0, true, 0.3, 2.5);  // the grid's own row for that point, rerun
  // T 2.6, w 2.4, κ 4e-19: two converged results; the later one is used.
  rows.push_back(row(2.6, 2.4, 4e-19, 99.0, true, 0.3, 5.0));
  const TableFromStore t = table_from_store(rows, "pcrit table --db x");
  EXPECT_EQ(t.points, 8);
  ASSERT_EQ(t.table.f.size(), 8u);
  const double gs_over_r0 = 5e-6 / 3.9e-6;
  EXPECT_NEAR(t.table.at(1, 0, 0), 7.0 / gs_over_r0, 1e-9);   // T 4.0, w 2.4, κ̂ low
  EXPECT_NEAR(t.table.at(0, 0, 1), 99.0 / gs_over_r0, 1e-9);  // T 2.6, w 2.4, κ̂ high
  EXPECT_NEAR(t.table.at(0, 1, 0), 10.0 * 2.6 * 3.2 / gs_over_r0, 1e-9);
  ASSERT_EQ(t.notes.size(), 2u);  // in the order of the points' coordinates
  EXPECT_EQ(t.notes[0], "T 2.6 µm, w 2.4 µm, G_s 5e-06 N/m, κ 4e-19 J: 2 converged results (249.6, 99 Pa), the latest used");
  EXPECT_EQ(t.notes[1], "T 4 µm, w 2.4 µm, G_s 5e-06 N/m, κ 1e-19 J: converged on a rerun after guard 'mach'");
  EXPECT_EQ(t.table.provenance.at("code_version"), "src:abc");
  EXPECT_EQ(t.table.provenance.at("resolution"), "d/R0 = 0.300, bisection tol 0.100");
  EXPECT_NE(t.table.provenance.at("source").find("SPH"), std::string::npos);
  EXPECT_NE(t.table.provenance.at("notes").find("T 4 µm, w 2.4 µm"), std::string::npos);
  EXPECT_EQ(t.table.provenance.count("date"), 0u);  // code_version identifies the build
}

// A point left undecided with one retry and rerun with two (t_max, 2 t_max, 4 t_max) belongs to
// the table: the others' runs all ended within the shorter watch. A different growth of t_max
// is another sequence of watches and stays refused.
TEST(TableFromStore, MoreUndecidedRetriesAtOnePointAreNamedNotRefused) {
  std::vector<StoredCriticalRow> rows = grid();
  StoredCriticalRow undecided = row(4.0, 3.2, 4e-19, 0.0, false);
  undecided.result.status = "undecided";
  rows.insert(rows.end() - 1, undecided);
  rows.back() = row(4.0, 3.2, 4e-19, 3.0, true, 0.3, 1.6, 2);
  const TableFromStore t = table_from_store(rows, "c");
  EXPECT_EQ(t.points, 8);
  ASSERT_EQ(t.notes.size(), 2u);
  EXPECT_EQ(t.notes[0], "T 4 µm, w 3.2 µm, G_s 5e-06 N/m, κ 4e-19 J: converged on a rerun after undecided");
  EXPECT_EQ(t.notes[1], "undecided retries 2 at T 4 µm, w 3.2 µm, G_s 5e-06 N/m, κ 4e-19 J (most points: 1)");
  EXPECT_NEAR(t.table.at(1, 1, 1), 3.0 / (5e-6 / 3.9e-6), 1e-9);

  rows.back() = row(4.0, 3.2, 4e-19, 3.0, true, 0.3, 1.6, 2, 3.0);
  try {
    table_from_store(rows, "c");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/bisection/t_max_growth is 2.0 at one point and 3.0"), std::string::npos)
        << e.what();
  }
}

// The row with the sub-stepped membrane's options as a coupled run stores them.
StoredCriticalRow with_substep_safety(StoredCriticalRow r, double safety) {
  json evaluation = json::parse(r.evaluation_json);
  evaluation["run"]["run"] = {{"substep_safety", safety}, {"substep_refresh_steps", 500}, {"t_max_s", 0.5}};
  r.evaluation_json = evaluation.dump();
  return r;
}

// A point whose runs tripped `mach` at the default sub-step and converged with a finer one belongs
// to the table and is named; a coarser sub-step than the table's is refused, and so is any other
// run option that differs.
TEST(TableFromStore, AFinerMembraneSubStepAtOnePointIsNamedACoarserOneRefused) {
  std::vector<StoredCriticalRow> rows = grid();
  for (auto& r : rows) r = with_substep_safety(r, 0.5);
  rows.insert(rows.begin(), with_substep_safety(row(4.0, 2.4, 1e-19, 0.0, false), 0.5));
  rows[3] = with_substep_safety(row(4.0, 2.4, 1e-19, 7.0, true, 0.3, 7.3), 0.25);
  const TableFromStore t = table_from_store(rows, "c");
  EXPECT_EQ(t.points, 8);
  EXPECT_NEAR(t.table.at(1, 0, 0), 7.0 / (5e-6 / 3.9e-6), 1e-9);
  ASSERT_EQ(t.notes.size(), 2u);
  EXPECT_EQ(t.notes[0], "T 4 µm, w 2.4 µm, G_s 5e-06 N/m, κ 1e-19 J: converged on a rerun after guard 'mach'");
  EXPECT_EQ(t.notes[1], "membrane sub-step safety 0.25 at T 4 µm, w 2.4 µm, G_s 5e-06 N/m, κ 1e-19 J (most points: 0.5)");

  rows[3] = with_substep_safety(row(4.0, 2.4, 1e-19, 7.0, true, 0.3, 7.3), 0.75);
  try {
    table_from_store(rows, "c");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("membrane sub-step safety 0.75 at T 4 µm, w 2.4 µm"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("not a coarser one"), std::string::npos) << e.what();
  }

  rows[3] = with_substep_safety(row(4.0, 2.4, 1e-19, 7.0, true, 0.3, 7.3), 0.25);
  json other = json::parse(rows[3].evaluation_json);
  other["run"]["run"]["substep_refresh_steps"] = 100;  // only the safety factor is exempt
  rows[3].evaluation_json = other.dump();
  EXPECT_THROW(table_from_store(rows, "c"), InputError);
}

TEST(TableFromStore, APointWithoutAConvergedResultIsANumericalFailure) {
  std::vector<StoredCriticalRow> rows = grid();
  rows[6] = row(4.0, 2.4, 4e-19, 0.0, false);
  try {
    table_from_store(rows, "c");
    FAIL() << "no error";
  } catch (const NumericalError& e) {
    EXPECT_NE(std::string(e.what()).find("1 point(s) have no converged result"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("T 4 µm, w 2.4 µm, G_s 5e-06 N/m, κ 4e-19 J"), std::string::npos) << e.what();
  }
}

// A stored failure as the narrow column's corner has it: blocked up to lo_pa, then the guard.
StoredCriticalRow torn(double t_um, double w_um, double kappa_j, double blocked_pa, const std::string& guard,
                       double initial_dp_pa = 3.0) {
  StoredCriticalRow r = row(t_um, w_um, kappa_j, 0.0, false, 0.3, initial_dp_pa);
  r.result.lo_pa = blocked_pa;
  r.result.hi_pa = 0.0;
  r.result.status = "numerical_failure (numerical failure: guard '" + guard + "' tripped at step 186754: …)";
  return r;
}

TEST(TableFromStore, ATornPointIsACensoredNodeOnlyWhereTheCallerNamesTheGuard) {
  std::vector<StoredCriticalRow> rows = grid();
  // T 2.6, w 2.4, κ 1e-19 (the grid's first row): two attempts, blocked up to 46.3 and 45.1 Pa.
  rows[0] = torn(2.6, 2.4, 1e-19, 46.3, "membrane_stretch");
  rows.push_back(torn(2.6, 2.4, 1e-19, 45.1, "membrane_stretch", 2.5));
  EXPECT_THROW(table_from_store(rows, "c"), NumericalError);                  // not named: a failure
  EXPECT_THROW(table_from_store(rows, "c", {"area_drift"}), NumericalError);  // another guard named
  const TableFromStore t = table_from_store(rows, "c", {"membrane_stretch"});
  EXPECT_EQ(t.points, 8);
  EXPECT_EQ(t.censored, 1);
  EXPECT_TRUE(t.table.is_censored(0, 0, 0));
  EXPECT_FALSE(t.table.is_censored(1, 0, 0));
  EXPECT_NEAR(t.table.at(0, 0, 0), 46.3 * 3.9e-6 / 5e-6, 1e-9);  // the highest blocked pressure of both attempts
  ASSERT_EQ(t.notes.size(), 1u);
  EXPECT_EQ(t.notes[0],
            "T 2.6 µm, w 2.4 µm, G_s 5e-06 N/m, κ 1e-19 J: censored, blocked up to 46.3 Pa, then guard "
            "'membrane_stretch' (2 attempt(s)); carried as a lower bound");
  // A torn point that never blocked has no bound: still a failure.
  rows = grid();
  rows[0] = torn(2.6, 2.4, 1e-19, 0.0, "membrane_stretch");
  EXPECT_THROW(table_from_store(rows, "c", {"membrane_stretch"}), NumericalError);
  // The latest attempt decides: a numerical guard after the torn one is a failure.
  rows = grid();
  rows[0] = torn(2.6, 2.4, 1e-19, 46.3, "membrane_stretch");
  rows.push_back(torn(2.6, 2.4, 1e-19, 40.0, "mach", 2.5));
  EXPECT_THROW(table_from_store(rows, "c", {"membrane_stretch"}), NumericalError);
}

TEST(TableFromStore, MixedConfigurationsAndMissingInputsAreRefused) {
  std::vector<StoredCriticalRow> rows = grid();
  rows.push_back(row(3.3, 2.4, 1e-19, 5.0, true, 0.2));  // another resolution
  try {
    table_from_store(rows, "c");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/scene/d-over-r0 is 0.3 at one point and 0.2"), std::string::npos) << e.what();
  }
  rows = grid();
  rows[2].evaluation_json.clear();  // a key never described
  EXPECT_THROW(table_from_store(rows, "c"), InputError);
  rows = grid();
  rows[1].evaluation_json = R"({"scene":{"t-um":2.6}})";  // a scene without the other coordinates
  EXPECT_THROW(table_from_store(rows, "c"), InputError);
  rows = grid();
  rows.pop_back();  // not a full grid
  EXPECT_THROW(table_from_store(rows, "c"), InputError);
  EXPECT_THROW(table_from_store({}, "c"), InputError);
}

}  // namespace
}  // namespace pcrit::calib
