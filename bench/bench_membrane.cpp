// Google Benchmark of one evaluation of the membrane forces (Eqs. (2)–(6)), total and per term.
// On the default mesh, d = 0.15 R0, at a deformed state.
#include <benchmark/benchmark.h>

#include <random>

#include "solver/membrane/membrane_model.hpp"

using namespace pcrit;

namespace {
struct Fixture {
  MembraneParams params;
  MembraneMesh mesh = build_evans_fung_mesh(params.shape, 0.15 * params.shape.r0_m);
  MembraneModel model{mesh, params};
  Vec3List x = mesh.rest_vertices_m;
  Vec3List f = Vec3List(mesh.rest_vertices_m.size(), Vec3::Zero());
  Fixture() {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (auto& p : x) p = Vec3(1.1 * p.x(), 0.95 * p.y(), p.z()) + 2e-8 * Vec3(u(rng), u(rng), u(rng));
  }
};
Fixture& fixture() {
  static Fixture fx;
  return fx;
}

template <class Term>
void run_term(benchmark::State& state, const Term& term) {
  auto& fx = fixture();
  for (auto _ : state) {
    double e = term(fx.x, fx.f);
    benchmark::DoNotOptimize(e);
    benchmark::ClobberMemory();
  }
  state.counters["vertices"] = static_cast<double>(fx.x.size());
}
}  // namespace

static void BM_MembraneForcesAllTerms(benchmark::State& state) {
  auto& fx = fixture();
  for (auto _ : state) {
    double e = fx.model.forces(fx.x, fx.f);
    benchmark::DoNotOptimize(e);
    benchmark::ClobberMemory();
  }
  state.counters["vertices"] = static_cast<double>(fx.x.size());
  state.counters["vertex_evals_per_s"] =
      benchmark::Counter(static_cast<double>(fx.x.size()), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_MembraneForcesAllTerms);

static void BM_Springs(benchmark::State& s) { run_term(s, fixture().model.springs()); }
static void BM_Bending(benchmark::State& s) { run_term(s, *fixture().model.bending()); }
static void BM_LocalArea(benchmark::State& s) { run_term(s, *fixture().model.area()); }
static void BM_Volume(benchmark::State& s) { run_term(s, *fixture().model.volume()); }
BENCHMARK(BM_Springs);
BENCHMARK(BM_Bending);
BENCHMARK(BM_LocalArea);
BENCHMARK(BM_Volume);

BENCHMARK_MAIN();
