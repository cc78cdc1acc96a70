// `mpirun -np 2 pcrit sweep` against the serial sweep of the same grid, value for value: as it
// is, with one rank's computation killed mid-point, and stopped by SIGTERM and run again. The
// model is the quasi-static static threshold at d = 0.3 R0 (deterministic on one thread, about
// a second a point).
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <dirent.h>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <thread>

#include <nlohmann/json.hpp>

#include "solver/critical/result_store.hpp"
#include "tests/cli/cli_runner.hpp"
#include "tests/support/quasi_static_sweep_case.hpp"
#include "tests/support/temp_db.hpp"

namespace pcrit::test {
namespace {

// mpirun as root (the CI machine) on 2 ranks whatever the core count; `tag` marks the job's
// processes (their environment), so that a test finds its own.
std::string mpirun(const std::string& tag) {
  return "env OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 PCRIT_TEST_TAG=" + tag + " timeout 600 " +
         PCRIT_MPIEXEC + " --oversubscribe -x PCRIT_TEST_TAG -np 2 ";
}

// Every finished point and every evaluation, by the inputs they stand for, without wall times.
std::map<std::string, std::string> contents(const std::string& db) {
  std::map<std::string, std::string> m;
  ResultStore store(db);
  for (const auto& row : store.critical_rows()) {
    const auto& r = row.result;
    std::ostringstream s;
    s.precision(17);
    s << r.dp_c_pa << " [" << r.lo_pa << ", " << r.hi_pa << "] " << r.status << " " << r.evaluations << " evaluations";
    m["point " + row.bisection_json + row.evaluation_json] = s.str();
  }
  return m;
}

const std::map<std::string, std::string>& serial() {
  static const std::map<std::string, std::string> ref = [] {
    // One file per process: ctest runs each test in its own process, side by side.
    const std::string db = temp_db("mpi_serial_" + std::to_string(getpid()) + ".sqlite");
    const CliResult r = run_pcrit_with("env OMP_NUM_THREADS=1 ", sweep_args(db));
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return contents(db);
  }();
  return ref;
}

void expect_serial(const std::string& db) {
  const auto got = contents(db);
  const auto& ref = serial();
  ASSERT_EQ(ref.size(), kPoints);
  ASSERT_EQ(got.size(), ref.size());
  for (const auto& [inputs, value] : ref) {
    const auto it = got.find(inputs);
    ASSERT_NE(it, got.end()) << inputs;
    EXPECT_EQ(it->second, value) << inputs;
  }
}

std::string environ_of(pid_t pid) {
  std::ifstream f("/proc/" + std::to_string(pid) + "/environ");
  std::string s((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  return s;
}

pid_t parent_of(pid_t pid) {
  std::ifstream f("/proc/" + std::to_string(pid) + "/stat");
  std::string stat((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  const auto close = stat.rfind(')');
  if (close == std::string::npos) return -1;
  std::istringstream rest(stat.substr(close + 2));
  char state;
  pid_t ppid = -1;
  rest >> state >> ppid;
  return ppid;
}

std::string name_of(pid_t pid) {
  std::ifstream f("/proc/" + std::to_string(pid) + "/comm");
  std::string name;
  std::getline(f, name);
  return name;
}

// The processes of the job tagged `tag` that `pick` takes (pid, its environment).
template <class Pick>
pid_t find_process(const std::string& tag, Pick pick) {
  const std::string mark = "PCRIT_TEST_TAG=" + tag + '\0';
  DIR* d = opendir("/proc");
  pid_t found = -1;
  while (dirent* e = readdir(d)) {
    const pid_t pid = static_cast<pid_t>(std::atoi(e->d_name));
    if (pid <= 0) continue;
    const std::string env = environ_of(pid);
    if (env.find(mark) != std::string::npos && pick(pid, env)) found = pid;
  }
  closedir(d);
  return found;
}

// The computing child of rank 1: a process of the job whose parent is rank 1's process.
pid_t computing_child_of_rank_1(const std::string& tag) {
  const std::string rank = std::string("OMPI_COMM_WORLD_RANK=1") + '\0';
  return find_process(tag, [&](pid_t pid, const std::string& env) {
    return env.find(rank) != std::string::npos && environ_of(parent_of(pid)).find(rank) != std::string::npos;
  });
}

pid_t mpirun_of(const std::string& tag) {
  const std::string launcher = std::string(PCRIT_MPIEXEC).substr(std::string(PCRIT_MPIEXEC).rfind('/') + 1);
  return find_process(tag, [&](pid_t pid, const std::string&) { return name_of(pid) == launcher; });
}

// A job in the background; joined however the test ends.
struct BackgroundJob {
  explicit BackgroundJob(const std::string& prefix, const std::string& args)
      : thread([this, prefix, args] { result = run_pcrit_with(prefix, args); }) {}
  ~BackgroundJob() { join(); }
  void join() {
    if (thread.joinable()) thread.join();
  }
  CliResult result{-1, {}};
  std::thread thread;
};

TEST(MpiSweep, TwoRanksStoreWhatTheSerialSweepStores) {
  const std::string db = temp_db("mpi_two_ranks.sqlite");
  const CliResult r = run_pcrit_with(mpirun("plain"), sweep_args(db));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("8 points on 2 ranks, 1 thread(s) each"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("[8/8]"), std::string::npos) << r.output;
  expect_serial(db);
}

TEST(MpiSweep, AComputationKilledOnOneRankIsFinishedByAnother) {
  const std::string db = temp_db("mpi_killed.sqlite");
  BackgroundJob job(mpirun("killed"), sweep_args(db));
  const CliResult& r = job.result;
  pid_t victim = -1;
  for (int k = 0; k < 600 && victim < 0; ++k) {  // up to a minute for rank 1 to start a point
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    victim = computing_child_of_rank_1("killed");
  }
  ASSERT_GT(victim, 0) << "rank 1 never started a point";
  kill(victim, SIGKILL);
  job.join();
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("the computation on rank 1 died (killed by signal 9"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("the point goes to another slot"), std::string::npos) << r.output;
  expect_serial(db);
}

TEST(MpiSweep, ASweepStoppedAndRunAgainComputesOnlyWhatIsMissing) {
  const std::string db = temp_db("mpi_stopped.sqlite");
  BackgroundJob job(mpirun("stopped"), sweep_args(db));
  const CliResult& first = job.result;
  // Stop the job (SIGTERM to its mpirun, as a batch system does at its time limit) once a few
  // points are stored.
  for (int k = 0; k < 600; ++k) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    if (ResultStore(db).critical_rows().size() >= 3) break;
  }
  const pid_t job_pid = mpirun_of("stopped");
  ASSERT_GT(job_pid, 0) << "the job ended before it could be stopped";
  kill(job_pid, SIGTERM);
  job.join();
  EXPECT_NE(first.exit_code, 0) << first.output;
  const std::size_t kept = ResultStore(db).critical_rows().size();
  ASSERT_GE(kept, 3u);
  ASSERT_LT(kept, kPoints) << "the job finished before it was stopped";
  const CliResult again = run_pcrit_with(mpirun("again"), sweep_args(db));
  ASSERT_EQ(again.exit_code, 0) << again.output;
  std::size_t stored = 0;
  for (std::size_t at = 0; (at = again.output.find("(stored)", at)) != std::string::npos; ++at) ++stored;
  EXPECT_EQ(stored, kept) << again.output;
  expect_serial(db);
}

// The coupled SPH–membrane model goes through the same dispatch: two short coupled runs (d = 0.3 R0,
// to t_max = 2 ms, so each ends undecided after one run) store, on 2 ranks, the runs one process stores.
TEST(MpiSweep, TheCoupledModelRunsOnRanksAsInOneProcess) {
  const std::string args = "sweep --config " + source_path("data/scenes/wu2015.toml") +
                           " --method sph --d-over-r0 0.3 --t-max-s 0.002 --undecided-retries 0 --progress-s 0 "
                           "--grid w_um=2.4,3.0 --db ";
  const std::string one = temp_db("mpi_sph_serial.sqlite"), two = temp_db("mpi_sph_ranks.sqlite");
  const CliResult a = run_pcrit_with("env OMP_NUM_THREADS=1 ", args + one);
  ASSERT_EQ(a.exit_code, 0) << a.output;
  const CliResult b = run_pcrit_with(mpirun("sph"), args + two);
  ASSERT_EQ(b.exit_code, 0) << b.output;
  EXPECT_NE(b.output.find("2 points on 2 ranks"), std::string::npos) << b.output;
  for (const auto& db : {one, two}) {
    const auto rows = ResultStore(db).critical_rows();
    ASSERT_EQ(rows.size(), 2u);
    for (const auto& r : rows) EXPECT_EQ(r.result.status, "undecided");
  }
  // The runs themselves: the same simulated time to the last bit, point by point.
  for (const auto& row : ResultStore(one).critical_rows()) {
    const std::string key = nlohmann::json::parse(row.bisection_json).at("evaluation_key");
    const auto x = ResultStore(one).evaluations(key), y = ResultStore(two).evaluations(key);
    ASSERT_EQ(x.size(), 1u);
    ASSERT_EQ(y.size(), 1u) << key;
    EXPECT_EQ(x[0].t_sim_s, y[0].t_sim_s);
    EXPECT_EQ(x[0].outcome, y[0].outcome);
    // The run's density scale and its Re and Ma reach rank 0's store as they left the rank.
    EXPECT_GT(x[0].density_scale, 0.0);
    EXPECT_EQ(x[0].density_scale, y[0].density_scale);
    EXPECT_EQ(x[0].reynolds, y[0].reynolds);
    EXPECT_GT(x[0].mach, 0.0);
  }
}

}  // namespace
}  // namespace pcrit::test
