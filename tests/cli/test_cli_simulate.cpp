// pcrit simulate / critical / sweep: bad input exits 2, a tripped guard exits 3 naming it,
// and nothing is printed as a result.
#include <gtest/gtest.h>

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
}

TEST(SimulateCli, BadRunOptionsExitTwo) {
  for (const std::string bad : {" --t-max-s -1", " --substep-safety 2", " --vtk-every -3", " --wall-range-over-d 0",
                                 " --membrane-wall-contact glue", " --barrier-range-over-d 0.9"}) {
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

}  // namespace
}  // namespace pcrit::test
