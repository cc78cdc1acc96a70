// pcrit critical --replicas: ΔP_c over turns of the cell's mesh, its mean and standard error.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <vector>
#include <nlohmann/json.hpp>

#include "tests/cli/cli_runner.hpp"

namespace pcrit::test {
namespace {

// Three turns of the coarse mesh at the paper's point: the JSON's ΔP_c is their mean, and its error
// is their standard error (non-zero: the turned meshes do not all give one threshold).
TEST(QuasiStaticCli, ReplicasGiveTheMeanAndItsStandardError) {
  const std::string json = ::testing::TempDir() + "replicas.json";
  const CliResult r = run_pcrit("critical --config " + source_path("data/scenes/wu2015.toml") +
                                " --method quasi-static --equilibrium-solver lbfgs --d-over-r0 0.3 --dp-step-pa 2 "
                                "--tol 1e-3 --no-cache --replicas 3 --json " + json);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream in(json);
  const nlohmann::json j = nlohmann::json::parse(in);
  ASSERT_EQ(j.at("replicas").size(), 3u);
  double sum = 0.0, sum2 = 0.0;
  for (const auto& k : j.at("replicas")) {
    ASSERT_TRUE(k.at("converged").get<bool>());
    sum += k.at("dp_c_pa").get<double>();
    sum2 += std::pow(k.at("dp_c_pa").get<double>(), 2);
  }
  const double mean = sum / 3.0, sd = std::sqrt((sum2 - 3.0 * mean * mean) / 2.0);
  EXPECT_NEAR(j.at("dp_c_pa").get<double>(), mean, 1e-9 * mean);
  EXPECT_NEAR(j.at("dp_c_error_pa").get<double>(), sd / std::sqrt(3.0), 1e-6 * mean);
  EXPECT_GT(j.at("dp_c_error_pa").get<double>(), 0.0);
  EXPECT_EQ(j.at("replicas")[1].at("rotation_deg").get<double>(), 30.0);
}

// The static threshold has its own 5 nm film, the coupled run its 0.1 µm one; a film given on the command
// line is the one both use.
TEST(QuasiStaticCli, TheStaticFilmIsItsOwnUnlessOneIsGiven) {
  const auto wall = [](const std::string& extra) {
    const std::string json = ::testing::TempDir() + "film.json";
    std::remove(json.c_str());
    const CliResult r = run_pcrit("critical --config " + source_path("data/scenes/wu2015.toml") +
                                  " --method quasi-static --d-over-r0 0.3 --dp-step-pa 2 --tol 0.05 --no-cache"
                                  " --replicas 1" + extra + " --json " + json);
    EXPECT_EQ(r.exit_code, 0) << r.output;
    std::ifstream in(json);
    return nlohmann::json::parse(in).at("run_options").at("push").at("wall");
  };
  const nlohmann::json own = wall(""), given = wall(" --wall-range-max-um 0.1 --wall-range-over-d 0.5");
  EXPECT_DOUBLE_EQ(own.at("max_range_m").get<double>(), 0.005e-6);
  EXPECT_DOUBLE_EQ(own.at("range_over_d").get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(given.at("max_range_m").get<double>(), 0.1e-6);
  EXPECT_DOUBLE_EQ(given.at("range_over_d").get<double>(), 0.5);
}

// Two pressures at once, each in its own process: with cold ramps (independent evaluations) the bracket
// overlaps the serial bisection's; from the loading path it is refused, naming the option.
TEST(QuasiStaticCli, TwoPointsAtOnceBracketWhatOneAtATimeBrackets) {
  const auto bracket = [](const std::string& extra) {
    const std::string json = ::testing::TempDir() + "at_once.json";
    std::remove(json.c_str());
    const CliResult r = run_pcrit("critical --config " + source_path("data/scenes/wu2015.toml") +
                                  " --method quasi-static --d-over-r0 0.3 --dp-step-pa 2 --tol 0.01 --no-cache"
                                  " --replicas 1 --cold-ramp" + extra + " --json " + json);
    EXPECT_EQ(r.exit_code, 0) << r.output;
    std::ifstream in(json);
    return nlohmann::json::parse(in).at("bracket_pa").get<std::vector<double>>();
  };
  const std::vector<double> serial = bracket(""), at_once = bracket(" --points-at-once 2");
  EXPECT_LT(std::max(serial[0], at_once[0]), std::min(serial[1], at_once[1]));
  const CliResult refused = run_pcrit("critical --config " + source_path("data/scenes/wu2015.toml") +
                                      " --method quasi-static --d-over-r0 0.3 --no-cache --points-at-once 2");
  EXPECT_EQ(refused.exit_code, 2) << refused.output;
  EXPECT_NE(refused.output.find("--points-at-once"), std::string::npos) << refused.output;
}

}  // namespace
}  // namespace pcrit::test
