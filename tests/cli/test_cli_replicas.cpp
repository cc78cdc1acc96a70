// pcrit critical --replicas: ΔP_c over turns of the cell's mesh, its mean and standard error.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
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

}  // namespace
}  // namespace pcrit::test
