// The MPI sweep's dispatch against a stand-in model of known cost: every evaluation sleeps
// --eval-ms, so N ranks on 2 cores measure the dispatcher (messages, rank 0's database writes,
// its polling) and not the cores. Prints one CSV row: ranks, points, evaluations, wall time, the
// ideal wall time (the computing time shared by the ranks), and their ratio.
//   mpirun --oversubscribe -np 8 ./build/bench/sweep_dispatch_mpi --points 64 --eval-ms 50 --db /tmp/d.sqlite
#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <thread>

#include "solver/sweep/mpi/mpi_sweep.hpp"
#include "solver/sweep/run_sweep.hpp"

using namespace pcrit;

int main(int argc, char** argv) {
  CLI::App app{"dispatch cost of the MPI sweep over a sleeping stand-in model"};
  int n_points = 64;
  double eval_ms = 50;
  std::string db;
  app.add_option("--points", n_points)->check(CLI::Range(1, 100000));
  app.add_option("--eval-ms", eval_ms)->check(CLI::Range(0.0, 1e5));
  app.add_option("--db", db)->required();
  CLI11_PARSE(app, argc, argv);

  // ΔP_c spread over the points (G_s from 2 to 20 µN/m), bisected to 1 %: about 10 evaluations each.
  std::string gs;
  for (int i = 0; i < n_points; ++i) {
    char v[32];
    std::snprintf(v, sizeof v, "%s%.9g", i ? "," : "", 2e-6 + 18e-6 * i / std::max(1, n_points - 1));
    gs += v;
  }
  const auto points = expand_grid(Scene{}, parse_grid("gs_n_per_m=" + gs));
  EvaluatorFactory f;
  f.make = [eval_ms](const Scene& s) {
    class Sleeping : public OutcomeEvaluator {
     public:
      Sleeping(double c, double ms) : c_(c), ms_(ms) {}
      Evaluation evaluate(double dp, double) override {
        std::this_thread::sleep_for(std::chrono::duration<double, std::milli>(ms_));
        Evaluation e;
        e.outcome = dp > c_ ? Outcome::Passed : Outcome::Blocked;
        e.wall_s = ms_ / 1000;
        return e;
      }

     private:
      double c_, ms_;
    };
    return std::make_unique<Sleeping>(3.56 * s.membrane.gs_n_per_m / s.membrane.shape.r0_m * 1.3, eval_ms);
  };
  f.run_options = {{"model", "sleeping-standin"}, {"eval_ms", eval_ms}};
  CriticalOptions o;
  o.db_path = db;
  o.bisection.rel_tol = 0.01;

  MpiWorld mpi;
  if (mpi.rank() != 0) {
    serve_points(points, f, 1);
    return 0;
  }
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<SweepPointResult> r;
  {
    MpiPointExecutor ranks(mpi, points, f, 1);
    r = run_sweep(points, o, f, ranks);
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  int evaluations = 0;
  for (const auto& p : r) evaluations += p.from_store ? 0 : p.evaluations;
  const double ideal = evaluations * eval_ms / 1000 / mpi.size();
  std::printf("%d,%d,%d,%.3f,%.3f,%.3f\n", mpi.size(), n_points, evaluations, wall, ideal, ideal / wall);
  return 0;
}
