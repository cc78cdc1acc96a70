// Google Benchmark of what the coupled run's per-step extras cost beside a fluid step.
// For the paper's cell in its funnel as set up (d/R0 = arg/1000): the exact crossing count by the winding number of every
// particle in the cell's box (crossing_counter, once per sample), the per-step count
// (crossing_tracker, every step), and the fluid–membrane barrier (every step).
// Run with OMP_NUM_THREADS=1 (build/, -march=native by default).
#include <benchmark/benchmark.h>

#include "solver/coupling/cell_in_funnel.hpp"
#include "solver/coupling/crossing_counter.hpp"
#include "solver/coupling/crossing_tracker.hpp"
#include "solver/coupling/membrane_barrier.hpp"

using namespace pcrit;

namespace {
std::unique_ptr<CellInFunnel> cell(const benchmark::State& state) {
  Scene scene;
  scene.dp_pa = 12.0;
  scene.d_over_r0 = state.range(0) / 1000.0;
  auto sys = build_cell_in_funnel(scene, CouplingOptions{});
  sys->fluid->update_neighbours(true);
  return sys;
}
void particles(benchmark::State& state, const CellInFunnel& sys) {
  state.counters["fluid_particles"] = static_cast<double>(sys.plasma + sys.cytoplasm);
  state.counters["membrane_vertices"] = static_cast<double>(sys.x_m.size());
}
}  // namespace

static void BM_FluidStep(benchmark::State& state) {
  auto sys = cell(state);
  const double dt = sys->fluid->time_step_limits().dt_s();
  for (auto _ : state) sys->fluid->step(dt);
  particles(state, *sys);
}

static void BM_CrossingsByWindingNumber(benchmark::State& state) {
  auto sys = cell(state);
  for (auto _ : state) benchmark::DoNotOptimize(find_crossings(sys->membrane.mesh(), sys->x_m, sys->fluid->particles(), sys->funnel));
  particles(state, *sys);
}

static void BM_CrossingTrackerUpdate(benchmark::State& state) {
  auto sys = cell(state);
  CrossingTracker tracker(sys->membrane.mesh(), sys->vertex_id, sys->fluid->particles().size());
  tracker.reset(sys->x_m, sys->fluid->particles(), sys->funnel.length_m());
  // A step's displacement bound of 1 nm (runs: dt ≈ 1 µs, peak speed ≲ 1 mm/s).
  for (auto _ : state) benchmark::DoNotOptimize(tracker.update(sys->x_m, *sys->fluid, 1e-9));
  particles(state, *sys);
  state.counters["judged_per_call"] =
      static_cast<double>(tracker.stats().judged) / static_cast<double>(tracker.stats().updates);
  state.counters["by_winding_per_call"] =
      static_cast<double>(tracker.stats().by_winding) / static_cast<double>(tracker.stats().updates);
}

static void BM_BarrierApply(benchmark::State& state) {
  auto sys = cell(state);
  MembraneBarrier barrier(sys->membrane.mesh(), sys->vertex_id, sys->fluid->particles().size());
  for (auto _ : state) benchmark::DoNotOptimize(barrier.apply(sys->barrier, sys->x_m, *sys->fluid));
  particles(state, *sys);
}

// d/R0 in thousandths: 150 = the paper's resolution, 300 = the coarse one of the tests.
BENCHMARK(BM_FluidStep)->Arg(150)->Arg(300)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_CrossingsByWindingNumber)->Arg(150)->Arg(300)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_CrossingTrackerUpdate)->Arg(150)->Arg(300)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_BarrierApply)->Arg(150)->Arg(300)->Unit(benchmark::kMillisecond)->UseRealTime();

BENCHMARK_MAIN();
