#include "solver/sweep/mpi/mpi_sweep.hpp"

#include <mpi.h>

#include <chrono>
#include <cstdlib>
#include <thread>

#include "solver/common/interrupt.hpp"

namespace pcrit {

namespace {
// Rank 0 → worker: a job (JSON), stop for good, or drop the running point. Worker → rank 0: one
// message of its child (point_messages.hpp), or the child's exit ("" after a normal end).
enum Tag : int { kTask = 1, kStop = 2, kCancel = 3, kLine = 4, kExit = 5 };

void send(const std::string& text, int to, Tag tag) {
  MPI_Send(text.data(), static_cast<int>(text.size()), MPI_CHAR, to, tag, MPI_COMM_WORLD);
}

// The next message from `from` (MPI_ANY_SOURCE for any), if one has come.
bool receive(int from, int& source, int& tag, std::string& text) {
  int flag = 0;
  MPI_Status st;
  MPI_Iprobe(from, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &st);
  if (!flag) return false;
  int n = 0;
  MPI_Get_count(&st, MPI_CHAR, &n);
  text.assign(static_cast<std::size_t>(n), '\0');
  MPI_Recv(text.data(), n, MPI_CHAR, st.MPI_SOURCE, st.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  source = st.MPI_SOURCE;
  tag = st.MPI_TAG;
  return true;
}

void nap() { std::this_thread::sleep_for(std::chrono::milliseconds(5)); }
}  // namespace

bool started_by_mpirun() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"})
    if (std::getenv(v)) return true;
  return false;
}

MpiWorld::MpiWorld() {
  MPI_Init(nullptr, nullptr);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiWorld::~MpiWorld() { MPI_Finalize(); }

MpiPointExecutor::MpiPointExecutor(const MpiWorld& mpi, const std::vector<GridPoint>& points,
                                   const EvaluatorFactory& factory, int threads_per_point)
    : size_(mpi.size()), local_(points, factory, 1, threads_per_point), decoders_(mpi.size()) {}

MpiPointExecutor::~MpiPointExecutor() {
  for (int r = 1; r < size_; ++r) send("", r, kStop);
}

void MpiPointExecutor::start(int slot, const PointJob& job, const PointEvents& events) {
  if (slot == 0)
    local_.start(0, job, events);
  else
    send(to_json(job).dump(), slot, kTask);
}

void MpiPointExecutor::wait(const PointEvents& events, double timeout_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  do {
    bool any = local_.busy(0) && local_.wait_raw(
                                     0.005, [&](int, const std::string& line) { decoders_[0].line(0, line, events); },
                                     [&](int, const std::string& death) { decoders_[0].exit(0, death, events); });
    int source = 0, tag = 0;
    std::string text;
    while (receive(MPI_ANY_SOURCE, source, tag, text)) {
      any = true;
      if (tag == kLine) decoders_[source].line(source, text, events);
      if (tag == kExit) decoders_[source].exit(source, text, events);
    }
    if (any) return;
    if (!local_.busy(0)) nap();
  } while (std::chrono::steady_clock::now() < deadline);
}

void MpiPointExecutor::cancel() {
  local_.cancel();
  for (int r = 1; r < size_; ++r) send("", r, kCancel);
}

void serve_points(const std::vector<GridPoint>& points, const EvaluatorFactory& factory, int threads_per_point) {
  ForkExecutor local(points, factory, 1, threads_per_point);
  for (;;) {
    int source = 0, tag = 0;
    std::string text;
    while (receive(0, source, tag, text)) {
      if (tag == kStop) return;  // the executor's destructor reaps a child still running
      if (tag == kCancel) local.cancel();
      if (tag == kTask) local.start(0, point_job_from_json(nlohmann::json::parse(text)), {});
    }
    if (interrupt_requested()) return;
    if (local.busy(0))
      local.wait_raw(
          0.02, [](int, const std::string& line) { send(line, 0, kLine); },
          [](int, const std::string& death) { send(death, 0, kExit); });
    else
      nap();
  }
}

}  // namespace pcrit
