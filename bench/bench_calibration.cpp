// Google Benchmark of calibration speed: a 50-point surrogate fit and the pieces it is made of.
// The target for the whole fit: under one second. Data: the stand-in surrogate at G_s = 5.3 µN/m, κ = 2e-19 J, 5 % noise.
#include <benchmark/benchmark.h>

#include <random>

#include "calibration/design.hpp"
#include "calibration/fit_ceres.hpp"
#include "calibration/fit_group.hpp"
#include "calibration/fit_nlopt.hpp"
#include "calibration/standin_model.hpp"
#include "calibration/surrogate_model.hpp"

using namespace pcrit::calib;

namespace {
const double kR0 = 3.9e-6;
const SurrogateModel& model() {
  static const SurrogateModel m(make_standin_table(), kR0);
  return m;
}
std::vector<Measurement> data50() {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> ut(2.6e-6, 4.0e-6), uw(1.7e-6, 3.2e-6);
  std::normal_distribution<double> z(0.0, 1.0);
  std::vector<Measurement> d;
  for (int i = 0; i < 50; ++i) {
    Measurement m;
    m.t_m = ut(rng);
    m.w_m = uw(rng);
    const double truth = model().predict({m.t_m, m.w_m, 5.3e-6, 2e-19}).dp_c_pa;
    m.sigma_pa = 0.05 * truth;
    m.dp_c_pa = truth * (1 + 0.05 * z(rng));
    m.group = "healthy";
    d.push_back(m);
  }
  return d;
}
}  // namespace

static void BM_SurrogateEvaluation(benchmark::State& state) {
  const DesignPoint p{3.1e-6, 2.3e-6, 5.3e-6, 2e-19};
  for (auto _ : state) benchmark::DoNotOptimize(model().predict(p).dp_c_pa);
}
BENCHMARK(BM_SurrogateEvaluation);

static void BM_CeresFit50(benchmark::State& state) {
  const WeightedObjective obj(model(), data50(), kR0);
  const double v0 = 0.5 * (std::log(2e-4) + std::log(1e-2)), u0 = obj.start_ln_gs(v0);
  const FitBounds b = obj.default_bounds(u0);
  for (auto _ : state) benchmark::DoNotOptimize(fit_ceres(obj, b, u0, v0).ln_gs);
}
BENCHMARK(BM_CeresFit50)->Unit(benchmark::kMillisecond);

static void BM_NloptFit50(benchmark::State& state) {
  const WeightedObjective obj(model(), data50(), kR0);
  const double v0 = 0.5 * (std::log(2e-4) + std::log(1e-2)), u0 = obj.start_ln_gs(v0);
  const FitBounds b = obj.default_bounds(u0);
  for (auto _ : state) benchmark::DoNotOptimize(fit_nlopt(obj, b).ln_gs);
}
BENCHMARK(BM_NloptFit50)->Unit(benchmark::kMillisecond);

// Everything `pcrit fit` does for one group: Ceres, NLopt, profiles, Young–Laplace, criteria.
static void BM_FullGroupFit50(benchmark::State& state) {
  const auto d = data50();
  for (auto _ : state) benchmark::DoNotOptimize(fit_group(model(), d, {}).gs_n_per_m);
}
BENCHMARK(BM_FullGroupFit50)->Unit(benchmark::kMillisecond);

static void BM_Design(benchmark::State& state) {
  DesignOptions o;
  o.max_dp_pa = 30.0;
  for (auto _ : state) benchmark::DoNotOptimize(optimise_design(model(), o).optimum.separation);
}
BENCHMARK(BM_Design)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
