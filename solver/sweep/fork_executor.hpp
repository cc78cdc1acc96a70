#pragma once
// Slots that compute each point in a forked child process, which sends its messages
// (point_messages.hpp) through a pipe. A child that is killed, crashes or runs out of memory is
// noticed when its pipe closes without an end: the point died, the parent lives on.
//
// The parent must not have started OpenMP threads before it forks (libgomp's pool does not
// survive a fork); the sweep's dispatcher never runs a parallel region itself.
#include <sys/types.h>

#include <functional>
#include <string>
#include <vector>

#include "solver/sweep/point_executor.hpp"
#include "solver/sweep/point_messages.hpp"

namespace pcrit {

class ForkExecutor : public PointExecutor {
 public:
  // threads_per_point > 0: each child's OpenMP threads; 0: the OpenMP default.
  ForkExecutor(const std::vector<GridPoint>& points, const EvaluatorFactory& factory, int slots,
               int threads_per_point);
  ~ForkExecutor() override;  // kills and reaps what still runs
  ForkExecutor(const ForkExecutor&) = delete;
  ForkExecutor& operator=(const ForkExecutor&) = delete;

  int slots() const override { return static_cast<int>(children_.size()); }
  std::string slot_name(int slot) const override { return "child process " + std::to_string(slot); }
  void start(int slot, const PointJob& job, const PointEvents& events) override;
  void wait(const PointEvents& events, double timeout_s) override;
  void cancel() override;

  // The children's messages as they came, for a process that forwards them (an MPI worker):
  // each line, then a slot's exit ("" after a normal end, else why it ended). Returns whether
  // anything came.
  bool wait_raw(double timeout_s, const std::function<void(int slot, const std::string& line)>& on_line,
                const std::function<void(int slot, const std::string& death)>& on_exit);
  bool busy(int slot) const { return children_.at(slot).pid > 0; }

 private:
  struct Child {
    pid_t pid = -1;
    int fd = -1;
    std::string buffer;
    PointMessageDecoder decoder;
  };
  void reap(int slot, const std::function<void(int, const std::string&)>& on_exit);

  const std::vector<GridPoint>& points_;
  const EvaluatorFactory& factory_;
  int threads_;
  std::vector<Child> children_;
};

}  // namespace pcrit
