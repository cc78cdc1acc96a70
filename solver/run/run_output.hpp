#pragma once
// Files of one run in a directory: trajectory.csv (one row per sample), crossings.csv (one row
// per fluid particle on the wrong side of the membrane at a sample) and, every N-th
// sample, VTK frames of the membrane (surface) and of the particles, listed in two .pvd
// collections that ParaView plays (membrane.pvd, particles.pvd).
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "solver/run/cell_run.hpp"

namespace pcrit {

class RunOutputWriter : public RunObserver {
 public:
  // vtk_every = 0: no frames.
  RunOutputWriter(std::string dir, int vtk_every);
  void on_start(const CellInFunnel& sys) override;
  void on_sample(const TrajectorySample& s, const CellInFunnel& sys, long step) override;
  void on_finish(const RunSummary& summary, const CellInFunnel& sys) override;

 private:
  void write_frame(const CellInFunnel& sys, double t_s);
  std::string dir_;
  int vtk_every_;
  long samples_ = 0;
  std::ofstream csv_, crossings_csv_;
  std::vector<std::pair<double, std::string>> membrane_frames_, particle_frames_;
};

}  // namespace pcrit
