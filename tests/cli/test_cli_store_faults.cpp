// The sweep database under faults: two `pcrit sweep` processes writing one file at once, and a sweep
// killed with SIGKILL and run again. The quasi-static static threshold at d = 0.3 R0 is the model
// (deterministic, a fraction of a second a point), and a serial sweep into its own file the reference.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <map>
#include <string>
#include <thread>

#include "solver/critical/result_store.hpp"
#include "tests/cli/cli_runner.hpp"
#include "tests/support/quasi_static_sweep_case.hpp"
#include "tests/support/temp_db.hpp"

namespace pcrit::test {
namespace {

// ΔP_c of every finished point, by the point's inputs.
std::map<std::string, StoredCritical> finished(const std::string& db) {
  std::map<std::string, StoredCritical> m;
  ResultStore store(db);
  for (const auto& row : store.critical_rows()) m[row.bisection_json + row.evaluation_json] = row.result;
  return m;
}

void expect_same_points(const std::map<std::string, StoredCritical>& got,
                        const std::map<std::string, StoredCritical>& reference) {
  ASSERT_EQ(got.size(), reference.size());
  for (const auto& [inputs, r] : reference) {
    const auto it = got.find(inputs);
    ASSERT_NE(it, got.end()) << inputs;
    EXPECT_TRUE(it->second.converged) << inputs;
    EXPECT_DOUBLE_EQ(it->second.dp_c_pa, r.dp_c_pa) << inputs;
    EXPECT_DOUBLE_EQ(it->second.lo_pa, r.lo_pa) << inputs;
    EXPECT_DOUBLE_EQ(it->second.hi_pa, r.hi_pa) << inputs;
  }
}

// The serial sweep, once for both tests.
const std::map<std::string, StoredCritical>& reference_points() {
  static const std::map<std::string, StoredCritical> ref = [] {
    // One file per process: ctest runs each test in its own process, side by side.
    const std::string db = temp_db("store_faults_reference_" + std::to_string(getpid()) + ".sqlite");
    const CliResult r = run_pcrit(sweep_args(db));
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return finished(db);
  }();
  return ref;
}

pid_t start_pcrit(const std::string& args, const std::string& log) {
  const pid_t pid = fork();
  if (pid == 0) {
    const std::string cmd = "exec " + std::string(PCRIT_EXE) + " " + args + " > " + log + " 2>&1";
    execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  return pid;
}

int wait_exit(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(StoreFaults, TwoSweepsWritingOneDatabaseLoseNothing) {
  const auto& ref = reference_points();
  ASSERT_EQ(ref.size(), kPoints);
  const std::string db = temp_db("store_faults_shared.sqlite");
  const pid_t a = start_pcrit(sweep_args(db), ::testing::TempDir() + "store_faults_a.log");
  const pid_t b = start_pcrit(sweep_args(db), ::testing::TempDir() + "store_faults_b.log");
  EXPECT_EQ(wait_exit(a), 0);
  EXPECT_EQ(wait_exit(b), 0);
  expect_same_points(finished(db), ref);
}

TEST(StoreFaults, ASweepKilledAndRunAgainRecomputesOnlyWhatWasLost) {
  const auto& ref = reference_points();
  const std::string db = temp_db("store_faults_killed.sqlite");
  const pid_t pid = start_pcrit(sweep_args(db), ::testing::TempDir() + "store_faults_killed.log");
  // Kill it once some points have finished, mid-way through the next.
  std::size_t done = 0;
  const auto t0 = std::chrono::steady_clock::now();
  while (done < 3 && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(120)) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    try {
      done = finished(db).size();
    } catch (const std::exception&) {  // the file may not exist yet
    }
  }
  ASSERT_GE(done, 3u) << "the sweep finished no points in 120 s";
  kill(pid, SIGKILL);
  wait_exit(pid);
  // What survived is whole: every stored point is one of the reference's, with its numbers.
  const auto survived = finished(db);
  ASSERT_GE(survived.size(), 3u);
  ASSERT_LT(survived.size(), kPoints) << "the sweep ended before it was killed; nothing was tested";
  for (const auto& [inputs, r] : survived) {
    const auto it = ref.find(inputs);
    ASSERT_NE(it, ref.end()) << inputs;
    EXPECT_DOUBLE_EQ(r.dp_c_pa, it->second.dp_c_pa) << inputs;
  }
  // The rerun takes those from the store and computes the rest.
  const CliResult again = run_pcrit(sweep_args(db));
  ASSERT_EQ(again.exit_code, 0) << again.output;
  std::size_t stored = 0;
  for (std::size_t at = again.output.find("(stored)"); at != std::string::npos; at = again.output.find("(stored)", at + 1))
    ++stored;
  EXPECT_EQ(stored, survived.size()) << again.output;
  expect_same_points(finished(db), ref);
}

}  // namespace
}  // namespace pcrit::test
