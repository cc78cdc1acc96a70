// pcrit stretch: JSON shape, and bad input exits 2 naming the option.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

namespace {
int run(const std::string& args, std::string* output = nullptr) {
  // One file per test: ctest runs tests side by side, and a shared file mixes their outputs.
  const std::string out = ::testing::TempDir() + "/stretch_cli_" +
                          ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".txt";
  const int status = std::system((std::string(PCRIT_EXE) + " " + args + " > " + out + " 2>&1").c_str());
  if (output) {
    std::ifstream in(out);
    output->assign(std::istreambuf_iterator<char>(in), {});
  }
  return WEXITSTATUS(status);
}
}  // namespace

TEST(CliStretch, WritesPointsWithUnitsInKeys) {
  const std::string json = ::testing::TempDir() + "/stretch.json";
  ASSERT_EQ(run("stretch --config " + std::string(PCRIT_SOURCE_DIR) +
                "/data/scenes/stretch.toml --max-force-pn 40 --load-steps 2 --json " + json),
            0);
  std::ifstream in(json);
  const nlohmann::json j = nlohmann::json::parse(in);
  ASSERT_EQ(j["points"].size(), 3u);
  for (const char* key : {"force_pn", "axial_um", "transverse_um", "area_change", "volume_change"})
    EXPECT_TRUE(j["points"][1].contains(key)) << key;
  EXPECT_DOUBLE_EQ(j["points"][2]["force_pn"].get<double>(), 40.0);
  EXPECT_GT(j["points"][2]["axial_um"].get<double>(), j["points"][0]["axial_um"].get<double>());
  EXPECT_LT(j["points"][2]["transverse_um"].get<double>(), j["points"][0]["transverse_um"].get<double>());
}

TEST(CliStretch, BadForceExitsTwoNamingTheOption) {
  std::string out;
  EXPECT_EQ(run("stretch --max-force-pn -5", &out), 2);
  EXPECT_NE(out.find("--max-force-pn"), std::string::npos) << out;
}

TEST(CliStretch, BadContactDiameterInSceneFileExitsTwo) {
  const std::string toml = ::testing::TempDir() + "/bad_stretch.toml";
  std::ofstream(toml) << "contact-diameter-um = 50.0\n";
  std::string out;
  EXPECT_EQ(run("stretch --config " + toml, &out), 2);
  EXPECT_NE(out.find("contact-diameter-um"), std::string::npos) << out;
}

TEST(CliStretch, ExplicitForcesMustIncrease) {
  std::string out;
  EXPECT_EQ(run("stretch --forces-pn 20,10", &out), 2);
  EXPECT_NE(out.find("--forces-pn"), std::string::npos) << out;
  const std::string json = ::testing::TempDir() + "/stretch_forces.json";
  ASSERT_EQ(run("stretch --forces-pn 0,12.5 --json " + json), 0);
  std::ifstream in(json);
  const nlohmann::json j = nlohmann::json::parse(in);
  ASSERT_EQ(j["points"].size(), 2u);
  EXPECT_DOUBLE_EQ(j["points"][1]["force_pn"].get<double>(), 12.5);
}
