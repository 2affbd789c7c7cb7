// Cost of the sensors and estimators per 500 Hz tick (issue 5): the same 5 s walk with and
// without the IMU, encoders, base state estimator and the proposed disturbance estimator;
// counter us_per_tick of each, and BM_EstimatorsPerTick's estimators_us = the difference
// measured in one run (median of repetitions is what to quote).
#include <benchmark/benchmark.h>

#include <chrono>

#include "diagrams/walk_run.h"

namespace {

double WallPerTick(bool sensors) {
  braver::WalkOptions o;
  o.duration_s = 5.0;
  o.sensors = sensors;
  const auto a = std::chrono::steady_clock::now();
  const braver::WalkResult r = braver::RunWalk(o);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - a).count();
  benchmark::DoNotOptimize(r.summary.mean_speed_x);
  return 1e6 * s / (o.duration_s / 2e-3);
}

void BM_EstimatorsPerTick(benchmark::State& state) {
  double with = 0, without = 0;
  for (auto _ : state) {
    without = WallPerTick(false);
    with = WallPerTick(true);
  }
  state.counters["loop_us_per_tick_without"] = without;
  state.counters["loop_us_per_tick_with"] = with;
  state.counters["estimators_us"] = with - without;
}

}  // namespace

BENCHMARK(BM_EstimatorsPerTick)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
