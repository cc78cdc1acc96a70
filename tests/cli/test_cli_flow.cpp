// pcrit flow: the JSON keys scripts rely on, and exit 2 on bad input.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

namespace {
int run(const std::string& args, const std::string& prefix = "") {
  const int rc = std::system((prefix + PCRIT_EXE + " " + args + " > /dev/null 2>&1").c_str());
  return WEXITSTATUS(rc);
}
}  // namespace

TEST(CliFlow, WritesTheIssueKeys) {
  const std::string json = ::testing::TempDir() + "cli_flow_test.json";
  const std::string history = ::testing::TempDir() + "cli_flow_history.csv";
  ASSERT_EQ(run(std::string("flow --config ") + PCRIT_SOURCE_DIR +
                "/data/scenes/wu2015.toml --d-over-r0 0.3 --dp-pa 5 --fixed-windows 2 --json " + json + " --history " + history),
            0);
  std::ifstream in(json);
  const nlohmann::json j = nlohmann::json::parse(in);
  for (const char* k : {"flow_rate_m3_per_s", "max_velocity_m_per_s", "reynolds", "mach", "dt_s", "dt_limit", "steps",
                        "particles", "wall_s", "particle_steps_per_s", "section_flow_rates_m3_per_s",
                        "flow_rate_sem_m3_per_s", "flow_rate_fluctuation", "averaging_window_s", "peak_speed_m_per_s"})
    EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_GT(j["flow_rate_m3_per_s"].get<double>(), 0.0);
  EXPECT_EQ(j["section_flow_rates_m3_per_s"].size(), 8u);
  EXPECT_EQ(j["windows"].get<int>(), 2);
  EXPECT_GT(j["flow_rate_sem_m3_per_s"].get<double>(), 0.0);
  std::ifstream h(history);
  std::string header, row;
  std::getline(h, header);
  EXPECT_EQ(header, "t_s,flow_rate_m3_per_s,max_velocity_m_per_s");
  long rows = 0;
  while (std::getline(h, row)) ++rows;
  EXPECT_EQ(rows, j["steps"].get<long>() / 10);  // one sample every 10 steps
}

// Ctrl-C (SIGINT) mid-run: exit 130 and the --history rows made so far are in the file (it is
// streamed, so an exit 3 keeps them the same way).
TEST(CliFlow, InterruptKeepsTheHistory) {
  const std::string history = ::testing::TempDir() + "cli_flow_interrupted.csv";
  std::remove(history.c_str());
  const int rc = run(std::string("flow --config ") + PCRIT_SOURCE_DIR +
                     "/data/scenes/wu2015.toml --d-over-r0 0.3 --dp-pa 5 --fixed-windows 1000 --history " + history,
                     "timeout --preserve-status -s INT 5 ");
  EXPECT_EQ(rc, 130);
  std::ifstream h(history);
  std::string header, row;
  std::getline(h, header);
  EXPECT_EQ(header, "t_s,flow_rate_m3_per_s,max_velocity_m_per_s");
  long rows = 0;
  double t_prev = 0;
  while (std::getline(h, row)) {
    const double t = std::stod(row.substr(0, row.find(',')));
    EXPECT_GT(t, t_prev) << row;
    t_prev = t, ++rows;
  }
  EXPECT_GT(rows, 10);
}

TEST(CliFlow, BadInputExitsTwo) {
  EXPECT_EQ(run("flow --sections 0"), 2);
  EXPECT_EQ(run("flow --steady-tol 1"), 2);
  EXPECT_EQ(run("flow --fixed-windows -1"), 2);
  EXPECT_EQ(run("flow --window-travel-h -1"), 2);
  EXPECT_EQ(run("flow --dp-pa -1"), 2);
  EXPECT_EQ(run("flow --history /nonexistent-dir/history.csv"), 2);  // unwritable: named, before any work
}
