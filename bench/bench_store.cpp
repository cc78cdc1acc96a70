// What rank 0 of an MPI sweep does per message: one committed evaluation row (SQLite, WAL), the
// read of a point's stored evaluations, and a job's JSON both ways.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <string>

#include "solver/critical/point_job.hpp"
#include "solver/critical/result_store.hpp"

namespace {
using namespace pcrit;

std::string fresh(const char* name) {
  const std::string p = std::string("/tmp/") + name;
  for (const char* s : {"", "-wal", "-shm"}) std::remove((p + s).c_str());
  return p;
}

void BM_StoreEvaluation(benchmark::State& state) {
  ResultStore store(fresh("bench_store_write.sqlite"));
  Evaluation ev;
  ev.outcome = Outcome::Blocked;
  double dp = 1.0;
  for (auto _ : state) {
    ev.dp_pa = dp += 1e-3;
    store.store_evaluation("key", ev);
  }
}
BENCHMARK(BM_StoreEvaluation)->Unit(benchmark::kMicrosecond);

void BM_StoreCritical(benchmark::State& state) {
  ResultStore store(fresh("bench_store_critical.sqlite"));
  CriticalResult r;
  r.converged = true;
  r.status = "converged";
  r.evaluations.resize(12);
  int k = 0;
  for (auto _ : state) store.store_critical("point" + std::to_string(k++), "{}", r, 1.0);
}
BENCHMARK(BM_StoreCritical)->Unit(benchmark::kMicrosecond);

void BM_ReadEvaluations(benchmark::State& state) {
  ResultStore store(fresh("bench_store_read.sqlite"));
  Evaluation ev;
  for (int i = 0; i < 2000; ++i) {
    ev.dp_pa = 1.0 + i;
    store.store_evaluation("key" + std::to_string(i % 100), ev);  // 100 points of 20 evaluations
  }
  for (auto _ : state) benchmark::DoNotOptimize(store.evaluations("key42"));
}
BENCHMARK(BM_ReadEvaluations)->Unit(benchmark::kMicrosecond);

void BM_JobMessageRoundTrip(benchmark::State& state) {
  PointJob job;
  job.evaluation_key = std::string(16, 'a');
  job.point_key = std::string(16, 'b');
  job.reusable.resize(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(point_job_from_json(nlohmann::json::parse(to_json(job).dump())));
}
BENCHMARK(BM_JobMessageRoundTrip)->Arg(0)->Arg(20)->Unit(benchmark::kMicrosecond);
}  // namespace

BENCHMARK_MAIN();
