// Google Benchmark of SPH throughput: particle-steps and pair interactions per second.
// For the paper's funnel without a cell, at d = 0.15 R0 (≈ 9.4k particles) and at d = 0.057 R0 (≈ 100k).
// Run with OMP_NUM_THREADS=1 and =2 (build/, -march=native by default).
// Pair interactions are counted the usual way: every (i, j) within the kernel support 2h
// that a loop visits, each direction counted (fluid i ← all j; wall i ← fluid j).
#include <benchmark/benchmark.h>
#include <omp.h>

#include "solver/sph/flow_setup.hpp"

using namespace pcrit;
using namespace pcrit::sph;

static void BM_FunnelStep(benchmark::State& state) {
  Scene scene;
  scene.dp_pa = 5.0;
  scene.d_over_r0 = state.range(0) / 1000.0;
  FlowSetup setup = make_funnel_flow(scene);
  FluidSolver& s = *setup.solver;
  const double dt = s.time_step_limits().dt_s();
  for (int k = 0; k < 20; ++k) s.step(dt);  // warm-up, flow starting
  const std::size_t pairs = s.interactions_per_step();
  const std::size_t n = s.particles().size(), nf = s.particles().count(kMovingPhases);
  for (auto _ : state) s.step(dt);
  state.counters["particles"] = static_cast<double>(n);
  state.counters["fluid_particles"] = static_cast<double>(nf);
  state.counters["pairs_per_step"] = static_cast<double>(pairs);
  state.counters["threads"] = omp_get_max_threads();
  state.counters["particle_steps_per_s"] = benchmark::Counter(static_cast<double>(n), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["fluid_particle_steps_per_s"] =
      benchmark::Counter(static_cast<double>(nf), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["pair_interactions_per_s"] =
      benchmark::Counter(static_cast<double>(pairs), benchmark::Counter::kIsIterationInvariantRate);
}
// d/R0 in thousandths: 150 = the paper's resolution, 57 ≈ 100k particles.
BENCHMARK(BM_FunnelStep)->Arg(150)->Arg(57)->Unit(benchmark::kMillisecond)->UseRealTime();

BENCHMARK_MAIN();
