// Stiff cells and extreme channels through the static threshold (d = 0.3 R0, L-BFGS), as in
// docs/results.md "Extreme cases": each decides with its area and volume kept, or is refused; and the
// stiffest area penalty through a short coupled run.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/cli/cli_runner.hpp"

namespace pcrit::test {
namespace {

struct Threshold {
  int exit_code;
  double dp_c_pa, max_area_change, max_volume_change;
  std::string output;
};

// `pcrit quasi-static` ramped in 5 % of 3.56 G_s/R0 to the fold, at the coupled run's contact (0.1 µm film,
// 200 G_s/R0 load), where the extreme-case table sets the two models side by side.
Threshold static_threshold(const std::string& name, const std::string& options, double gs_n_per_m = 5e-6) {
  const std::string json = ::testing::TempDir() + "extreme_" + name + ".json";
  std::remove(json.c_str());
  const double step = 0.05 * 3.56 * gs_n_per_m / 3.9e-6;
  const CliResult r = run_pcrit("quasi-static --config " + source_path("data/scenes/wu2015.toml") +
                                " --equilibrium-solver lbfgs --d-over-r0 0.3 --wall-range-max-um 0.1 --wall-load-over-gs-per-r0 200"
                                " --dp-max-pa 5000 --dp-step-pa " +
                                std::to_string(step) + " " + options + " --json " + json);
  Threshold t{r.exit_code, NAN, 0, 0, r.output};
  std::ifstream in(json);
  if (!in) return t;
  const nlohmann::json j = nlohmann::json::parse(in);
  t.dp_c_pa = j.at("dp_c_pa");
  for (const auto& s : j.at("states")) {
    t.max_area_change = std::max(t.max_area_change, std::abs(s.at("area_change").get<double>()));
    t.max_volume_change = std::max(t.max_volume_change, std::abs(s.at("volume_change").get<double>()));
  }
  return t;
}

TEST(ExtremeCases, StiffMalariaCellsDecideWithTheirAreaAndVolumeKept) {
  // Ring to schizont and beyond: 16, 53 and 100 µN/m. ΔP_c rises with G_s; the local-area and volume
  // penalties keep the area within 1 % and the volume within 2 % all along the ramp.
  double previous = 0;
  for (double gs : {16e-6, 53e-6, 100e-6}) {
    const Threshold t = static_threshold("gs" + std::to_string(gs), "--gs-n-per-m " + std::to_string(gs), gs);
    ASSERT_EQ(t.exit_code, 0) << t.output;
    ASSERT_TRUE(std::isfinite(t.dp_c_pa)) << t.output;
    EXPECT_GT(t.dp_c_pa, previous) << gs;
    EXPECT_LT(t.max_area_change, 0.01) << gs;
    EXPECT_LT(t.max_volume_change, 0.02) << gs;
    previous = t.dp_c_pa;
  }
  EXPECT_GT(previous, 10 * 4.56);  // a 20 × stiffer membrane needs well over 10 × the healthy pressure
}

TEST(ExtremeCases, BendingFromZeroToFiveTimesHealthyDecides) {
  for (const char* kappa : {"0", "1e-18"}) {
    const Threshold t = static_threshold(std::string("kappa") + kappa, std::string("--kappa-j ") + kappa);
    ASSERT_EQ(t.exit_code, 0) << t.output;
    EXPECT_TRUE(std::isfinite(t.dp_c_pa)) << t.output;
    EXPECT_GT(t.dp_c_pa, 0.0);
    EXPECT_LT(t.max_area_change, 0.02) << kappa;
    EXPECT_LT(t.max_volume_change, 0.02) << kappa;
  }
}

// A 1 µm pore is narrower than the cell can pass while keeping its volume: with k_v a penalty the push
// would pass at ≈ 78 Pa having lost 7 % of it, a quiet wrong answer. It must be refused instead.
TEST(ExtremeCases, ACellThatPassesOnlyByGivingUpVolumeIsRefused) {
  const Threshold t = static_threshold("w1", "--w-um 1.0");
  EXPECT_EQ(t.exit_code, 3) << t.output;
  EXPECT_NE(t.output.find("volume_drift"), std::string::npos) << t.output;
  EXPECT_NE(t.output.find("--max-volume-change"), std::string::npos) << t.output;
  EXPECT_EQ(t.output.find("ΔP_c ="), std::string::npos) << t.output;
}

// The local-area penalty at 1000 × (10⁵ G_s, a real membrane's area modulus) puts the membrane's fastest
// mode at ω dt ≈ 5 of the fluid step its own limits give: the sub-steps stay stable, but under the held
// hydrodynamic force sub-steps and fluid step resonate, which blew the run up at step ≈ 90 (`mach`).
// With the fluid step held to ω dt ≤ 2 the cell moves quietly.
TEST(ExtremeCases, ACoupledRunWithTheRealAreaModulusStaysQuiet) {
  const std::string json = ::testing::TempDir() + "extreme_kd_coupled.json";
  std::remove(json.c_str());
  const CliResult r = run_pcrit("simulate --config " + source_path("data/scenes/wu2015.toml") +
                                " --d-over-r0 0.3 --dp-pa 25 --t-max-s 0.001 --undecided-retries 0"
                                " --kd-over-gs 1e5 --json " + json);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream in(json);
  ASSERT_TRUE(in) << r.output;
  const nlohmann::json s = nlohmann::json::parse(in);
  EXPECT_EQ(s.at("dt_limit"), "membrane_resonance");
  // and says what the bound costs: more steps than the fluid's own limits would take.
  EXPECT_GT(s.at("steps_over_fluid_limit").get<double>(), 1.5);
  EXPECT_NE(r.output.find("cost: the membrane's fastest mode held the step"), std::string::npos) << r.output;
  EXPECT_LE(s.at("membrane_substeps").get<int>(), 2);
  EXPECT_LT(s.at("max_area_error").get<double>(), 1e-4);
  // The cell-free tip velocity at 25 Pa is a few mm/s; a resonating membrane reaches 0.2 m/s.
  EXPECT_LT(s.at("max_velocity_m_per_s").get<double>(), 0.01);
}

}  // namespace
}  // namespace pcrit::test
