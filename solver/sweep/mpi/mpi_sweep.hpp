#pragma once
// `mpirun -np N pcrit sweep …`: rank 0 runs the sweep (solver/sweep/run_sweep.hpp) and alone
// writes the database; its slots are a forked child of its own and every other rank. Each
// worker rank computes the points rank 0 sends in a forked child (fork_executor.hpp) and
// forwards the child's messages unchanged, so a computation that dies is reported as a death
// and its point goes to another rank. A rank process that dies ends the whole job (Open MPI
// without fault tolerance); the same command then resumes from the database.
#include <vector>

#include "solver/sweep/fork_executor.hpp"

namespace pcrit {

// Whether this process was started by mpirun (read from the environment, before MPI_Init).
bool started_by_mpirun();

class MpiWorld {
 public:
  MpiWorld();   // MPI_Init
  ~MpiWorld();  // MPI_Finalize
  MpiWorld(const MpiWorld&) = delete;
  MpiWorld& operator=(const MpiWorld&) = delete;
  int rank() const { return rank_; }
  int size() const { return size_; }

 private:
  int rank_ = 0, size_ = 1;
};

// Rank 0's executor: slot 0 is its own forked child, slot k ≥ 1 is rank k.
class MpiPointExecutor : public PointExecutor {
 public:
  MpiPointExecutor(const MpiWorld& mpi, const std::vector<GridPoint>& points, const EvaluatorFactory& factory,
                   int threads_per_point);
  ~MpiPointExecutor() override;  // tells every worker rank to stop
  int slots() const override { return size_; }
  std::string slot_name(int slot) const override { return "rank " + std::to_string(slot); }
  void start(int slot, const PointJob& job, const PointEvents& events) override;
  void wait(const PointEvents& events, double timeout_s) override;
  void cancel() override;

 private:
  int size_;
  ForkExecutor local_;
  std::vector<PointMessageDecoder> decoders_;
};

// A worker rank: computes what rank 0 sends until it says stop.
void serve_points(const std::vector<GridPoint>& points, const EvaluatorFactory& factory, int threads_per_point);

}  // namespace pcrit
