// Every kind of bad input exits 2 and names the key.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

#include "tests/cli/cli_runner.hpp"

namespace pcrit::test {
namespace {

struct BadInput {
  std::string name;
  std::string args;      // after "geometry"
  std::string file;      // scene-file text ("" = no file)
  std::string expected;  // text the message must contain (the key)
};

void PrintTo(const BadInput& c, std::ostream* os) { *os << c.name; }

class GeometryBadInput : public ::testing::TestWithParam<BadInput> {};

TEST_P(GeometryBadInput, ExitsTwoNamingTheKey) {
  const BadInput& c = GetParam();
  std::string args = "geometry " + c.args;
  if (!c.file.empty()) args += " --config " + write_temp_file(c.name + ".toml", c.file);
  const CliResult r = run_pcrit(args);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(c.expected), std::string::npos) << "message: " << r.output;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, GeometryBadInput,
    ::testing::Values(
        BadInput{"missing_file", "--config /nonexistent/scene.toml", "", "--config"},
        BadInput{"unknown_key_file", "", "t-um = 3.0\nw_um = 2.4\n", "w_um"},
        BadInput{"unknown_section", "", "[geometry]\nt-um = 3.0\n", "geometry.t-um"},
        BadInput{"unknown_option", "--bogus-um 3", "", "--bogus-um"},
        BadInput{"non_numeric_cli", "--w-um abc", "", "--w-um"},
        BadInput{"non_numeric_file", "", "gs-n-per-m = \"stiff\"\n", "gs-n-per-m"},
        BadInput{"zero_length", "--l2-um 0", "", "--l2-um"},
        BadInput{"negative_length_file", "", "l1-um = -7.6\n", "l1-um"},
        BadInput{"width_out_of_range", "--w-um 0.1", "", "--w-um"},
        BadInput{"angle_out_of_range", "--taper-angle-deg 75", "", "--taper-angle-deg"},
        BadInput{"angle_negative_shoulder", "--taper-angle-deg 25", "", "--chamber-extra-um"},
        BadInput{"too_thin_for_cell", "--t-um 2.5", "", "--t-um"},
        BadInput{"too_thin_for_cell_file", "", "t-um = 2.0\n", "--t-um"},
        BadInput{"bad_choice", "--bending-reference curved", "", "--bending-reference"},
        BadInput{"zero_pressure", "--dp-pa 0", "", "--dp-pa"},
        BadInput{"bad_wall_velocity", "--wall-velocity cubic", "", "--wall-velocity"},
        BadInput{"bad_viscous_step", "--viscous-step implicit", "", "--viscous-step"},
        BadInput{"bad_viscous_step_file", "", "viscous-step = \"semi\"\n", "viscous-step"}),
    [](const auto& info) { return info.param.name; });

TEST(GeometryCli, RangeIsInTheMessage) {
  const CliResult r = run_pcrit("geometry --w-um 0.1");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("0.5"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("30"), std::string::npos) << r.output;
}

TEST(GeometryCli, ATipRadiusThatDoesNotFitTheTaperIsRefusedWithItsRange) {
  // A 1 µm taper cannot hold a 1 µm arc; 0.5 µm fits (the largest is found from the taper's geometry).
  const CliResult r = run_pcrit("geometry --l2-um 1 --tip-radius-um 1");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--tip-radius-um = 1 does not fit"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("allowed range [0, "), std::string::npos) << r.output;
  EXPECT_EQ(run_pcrit("geometry --l2-um 1 --tip-radius-um 0.5").exit_code, 0);
}

TEST(GeometryCli, CommandLineWinsOverSceneFile) {
  const std::string json = ::testing::TempDir() + "geom_override.json";
  const CliResult r = run_pcrit("geometry --config " + source_path("data/scenes/wu2015.toml") +
                                " --w-um 1.8 --json " + json);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream in(json);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  // W = w + 9.6 µm = 11.4 µm with the command-line width.
  EXPECT_NE(text.find("\"chamber_width_m\": 1.14e-05"), std::string::npos) << text;
}

TEST(GeometryCli, HelpSaysWhatItDoesWithUnits) {
  const CliResult top = run_pcrit("--help");
  EXPECT_EQ(top.exit_code, 0);
  EXPECT_NE(top.output.find("geometry"), std::string::npos);
  const CliResult sub = run_pcrit("geometry --help");
  EXPECT_EQ(sub.exit_code, 0);
  EXPECT_NE(sub.output.find("[µm]"), std::string::npos);
  EXPECT_NE(sub.output.find("--gs-n-per-m"), std::string::npos);
}

TEST(GeometryCli, NoSubcommandIsBadInput) { EXPECT_EQ(run_pcrit("").exit_code, 2); }

}  // namespace

TEST(QuasiStaticCli, AWidthTheCellNeverTouchesIsBadInput) {
  const CliResult r = run_pcrit("quasi-static --d-over-r0 0.3 --w-um 9");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--w-um"), std::string::npos) << r.output;
  EXPECT_EQ(run_pcrit("quasi-static --dp-step-pa 0").exit_code, 2);  // below the range
}

TEST(QuasiStaticCli, AnUnknownEquilibriumSolverIsBadInputNamingTheChoices) {
  const CliResult r = run_pcrit("critical --method quasi-static --equilibrium-solver newton");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--equilibrium-solver"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("{fire,lbfgs}"), std::string::npos) << r.output;
}

TEST(QuasiStaticCli, ReplicasAreRefusedForTheCoupledRunNamingTheMethod) {
  const CliResult r = run_pcrit("critical --method sph --replicas 3");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--replicas"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("quasi-static"), std::string::npos) << r.output;
}

}  // namespace pcrit::test
