#include "solver/sweep/fork_executor.hpp"

#include <omp.h>
#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>

#include "solver/common/errors.hpp"
#include "solver/common/interrupt.hpp"
#include "solver/common/pipe_lines.hpp"

namespace pcrit {

namespace {
// The child: compute, send, and leave without running the parent's exit handlers (an MPI
// library's among them).
[[noreturn]] void run_child(int fd, const std::vector<GridPoint>& points, const EvaluatorFactory& factory,
                            const PointJob& job, int threads) {
  if (threads > 0) omp_set_num_threads(threads);
  int code = 0;
  try {
    const PointEnd end = compute_point(points, factory, job, [&](const Evaluation& ev, const CriticalResult& s) {
      write_line_or_exit(fd, evaluation_message(ev, s));
    });
    write_line_or_exit(fd, end_message(end));
  } catch (const Interrupted&) {
    code = 130;
  } catch (const std::exception& e) {
    write_line_or_exit(fd, error_message(e.what()));
    code = 1;
  }
  ::close(fd);
  _exit(code);
}
}  // namespace

ForkExecutor::ForkExecutor(const std::vector<GridPoint>& points, const EvaluatorFactory& factory, int slots,
                           int threads_per_point)
    : points_(points), factory_(factory), threads_(threads_per_point), children_(slots) {}

ForkExecutor::~ForkExecutor() { cancel(); }

void ForkExecutor::start(int slot, const PointJob& job, const PointEvents&) {
  Child& c = children_.at(slot);
  if (c.pid > 0) throw std::logic_error("ForkExecutor: slot is busy");
  int fds[2];
  if (::pipe(fds) != 0) throw NumericalError("fork", 0, std::string("pipe: ") + std::strerror(errno));
  std::fflush(nullptr);  // nothing buffered is written twice
  const pid_t pid = ::fork();
  if (pid < 0) throw NumericalError("fork", 0, std::string("fork: ") + std::strerror(errno));
  if (pid == 0) {
    ::close(fds[0]);
    for (const Child& other : children_)
      if (other.fd >= 0) ::close(other.fd);
    run_child(fds[1], points_, factory_, job, threads_);
  }
  ::close(fds[1]);
  c.pid = pid;
  c.fd = fds[0];
  c.buffer.clear();
}

bool ForkExecutor::wait_raw(double timeout_s, const std::function<void(int, const std::string&)>& on_line,
                            const std::function<void(int, const std::string&)>& on_exit) {
  std::vector<pollfd> fds;
  std::vector<int> slot_of;
  for (int s = 0; s < slots(); ++s)
    if (children_[s].fd >= 0) {
      fds.push_back({children_[s].fd, POLLIN, 0});
      slot_of.push_back(s);
    }
  if (fds.empty()) return false;
  const int n = ::poll(fds.data(), fds.size(), static_cast<int>(timeout_s * 1000));
  if (n <= 0) return false;  // timeout, or a signal (the caller checks for an interrupt)
  for (std::size_t k = 0; k < fds.size(); ++k) {
    if (!(fds[k].revents & (POLLIN | POLLHUP | POLLERR))) continue;
    const int s = slot_of[k];
    Child& c = children_[s];
    char buf[65536];
    const ssize_t got = ::read(c.fd, buf, sizeof buf);
    if (got < 0 && errno == EINTR) continue;
    if (got > 0) {
      c.buffer.append(buf, static_cast<std::size_t>(got));
      for (std::size_t nl; (nl = c.buffer.find('\n')) != std::string::npos;) {
        const std::string line = c.buffer.substr(0, nl);
        c.buffer.erase(0, nl + 1);
        on_line(s, line);
      }
      continue;
    }
    reap(s, on_exit);  // end of the pipe: the child is gone, or going
  }
  return true;
}

void ForkExecutor::reap(int slot, const std::function<void(int, const std::string&)>& on_exit) {
  Child& c = children_[slot];
  ::close(c.fd);
  c.fd = -1;
  int status = 0;
  while (::waitpid(c.pid, &status, 0) < 0 && errno == EINTR) {
  }
  c.pid = -1;
  if (on_exit) on_exit(slot, child_exit_reason(status));
}

void ForkExecutor::wait(const PointEvents& events, double timeout_s) {
  wait_raw(
      timeout_s, [&](int s, const std::string& line) { children_[s].decoder.line(s, line, events); },
      [&](int s, const std::string& death) { children_[s].decoder.exit(s, death, events); });
}

void ForkExecutor::cancel() {
  for (int s = 0; s < slots(); ++s) {
    Child& c = children_[s];
    if (c.pid <= 0) continue;
    ::kill(c.pid, SIGKILL);  // what it sent is reported; what it was computing is lost either way
    reap(s, {});
    c.decoder = {};
  }
}

}  // namespace pcrit
