// Sweep throughput and per-point overhead, with the real braver executable (build/apps/braver).
//   BM_SweepWalks/jobs:N   a 16-point sweep of 1 s walks with the local pool, --jobs N; counter
//                          points_per_s (the speed-up of --jobs 2 is the ratio of the two) and
//                          in_flight (mean number of points running at once)
//   BM_Point/alone         one trivial point (`run drop --duration 0.01`) run directly
//   BM_Point/<backend>     16 such points through `braver sweep --backend B` (one at a time for
//                          local and parallel, chunks of 4 on Slurm); counter overhead_ms =
//                          wall per point minus the point alone
// The Slurm case starts a one-node cluster (tests/apps/slurm_cluster.h) for its duration.
#include <benchmark/benchmark.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <memory>

#include "tests/apps/slurm_cluster.h"
#include "tests/apps/sweep_test_util.h"

namespace braver {
namespace {

namespace fs = std::filesystem;

std::string Braver() {
  return (fs::read_symlink("/proc/self/exe").parent_path().parent_path().parent_path() / "apps" / "braver").string();
}

std::string Dir(const std::string& name) {
  const std::string d = "/tmp/braver-bench-sweeps/" + name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

double Seconds(const std::vector<std::string>& argv, benchmark::State& state) {
  const auto t0 = std::chrono::steady_clock::now();
  const auto r = ChildProcess::Capture(argv);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (r.exit_status != 0) state.SkipWithError(("exit " + std::to_string(r.exit_status) + ": " + r.output).c_str());
  return s;
}

void BM_SweepWalks(benchmark::State& state) {
  const std::string d = Dir("walks");
  std::ofstream(d + "/walks.yaml") << "scenario: walk\nflags: {--duration: 1}\naxes:\n  - {flag: --speed, values: [0, 0.1]}\n"
                                      "  - {flag: --seed, seeds: 8}\n";
  double busy = 0.0, wall = 0.0;
  for (auto _ : state) {
    fs::remove_all(d + "/out");
    // --no-plots: the pool's throughput, without the plots' fixed cost per sweep (BM_SweepPlots).
    const double s = Seconds({Braver(), "sweep", d + "/walks.yaml", "--out", d + "/out", "--jobs", std::to_string(state.range(0)),
                              "--no-plots"}, state);
    state.SetIterationTime(s);
    wall += s;
    for (const auto& row : sweep_test::ReadResults(d + "/out")) busy += std::stod(row.at("point_wall_s"));
  }
  state.counters["points_per_s"] = benchmark::Counter(16.0 * state.iterations(), benchmark::Counter::kIsRate);
  // Points running at once, on average (sum of the points' wall times over the sweep's): what
  // the pool achieves whatever else the machine runs; the speed-up needs the cores free too.
  state.counters["in_flight"] = busy / wall;
}
BENCHMARK(BM_SweepWalks)->ArgName("jobs")->Arg(1)->Arg(2)->Iterations(3)->UseManualTime()->Unit(benchmark::kMillisecond);

// The plots' fixed cost per sweep: scripts/plot_sweep.py on the 16-point sweep's results.
void BM_SweepPlots(benchmark::State& state) {
  const std::string d = "/tmp/braver-bench-sweeps/walks/out";
  if (!fs::exists(d + "/results.csv")) return state.SkipWithError(("run BM_SweepWalks first (it writes " + d + ")").c_str());
  const std::string script = (fs::path(Braver()).parent_path().parent_path().parent_path() / "scripts" / "plot_sweep.py").string();
  for (auto _ : state) state.SetIterationTime(Seconds({"/usr/bin/python3", script, d}, state));
}
BENCHMARK(BM_SweepPlots)->Iterations(3)->UseManualTime()->Unit(benchmark::kMillisecond);

double alone_s = 0.0;  // set by BM_Point/alone, which runs first

void PointAlone(benchmark::State& state) {
  const std::string d = Dir("alone");
  double total = 0.0;
  for (auto _ : state) {
    const double s = Seconds({Braver(), "run", "drop", "--duration", "0.01", "--out", d}, state);
    state.SetIterationTime(s);
    total += s;
  }
  alone_s = total / static_cast<double>(state.iterations());
}
BENCHMARK(PointAlone)->Name("BM_Point/alone")->Iterations(10)->UseManualTime()->Unit(benchmark::kMillisecond);

void PointThrough(benchmark::State& state, const std::string& backend) {
  std::unique_ptr<sweep_test::SlurmCluster> cluster;
  if (backend == "slurm") {
    cluster = std::make_unique<sweep_test::SlurmCluster>();
    if (!cluster->error().empty()) {
      state.SkipWithError(cluster->error().c_str());
      for (auto _ : state) {
      }
      return;
    }
  }
  const std::string d = Dir(backend);
  std::ofstream(d + "/drops.yaml") << "scenario: drop\nflags: {--duration: 0.01}\naxes:\n  - {flag: --clearance, from: 0.01, to: 0.025, count: 16}\n";
  double per_point = 0.0;
  for (auto _ : state) {
    fs::remove_all(d + "/out");
    const double s = Seconds({Braver(), "sweep", d + "/drops.yaml", "--out", d + "/out", "--backend", backend, "--jobs", "1",
                              "--chunk", "4"}, state);
    state.SetIterationTime(s / 16.0);
    per_point += s / 16.0;
  }
  per_point /= static_cast<double>(state.iterations());
  state.counters["overhead_ms"] = 1e3 * (per_point - alone_s);
}
BENCHMARK_CAPTURE(PointThrough, local, std::string("local"))->Name("BM_Point/local")->Iterations(3)->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(PointThrough, parallel, std::string("parallel"))->Name("BM_Point/parallel")->Iterations(3)->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(PointThrough, slurm, std::string("slurm"))->Name("BM_Point/slurm")->Iterations(2)->UseManualTime()->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace braver

BENCHMARK_MAIN();
