// Dense (Goldfarb-Idnani) vs Ipopt on the whole-body controller's two QPs, per solve:
//  - contact: the trunk planner's force distribution, 6 variables (2 feet x 3 forces),
//    10 rows (friction pyramids, normal force bounds);
//  - torque: 30 variables, 6 equalities (floating-base dynamics), 22 rows (torque limits,
//    friction, relaxed contact constraints).
// Each benchmark cycles through the same 64 seeded problems (tests/solvers/random_qp.h).
// The Ipopt benchmarks also time the dense solver on the same set in the same process and
// report the counter ipopt_over_dense = Ipopt time / dense time per solve.
// The *Sequence benchmarks solve 64 consecutive ticks of one torque QP whose targets drift
// (g random walk), with and without the dense solver's warm start.
//
// Run: build/tests/bench/bench_qp --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

#include <chrono>
#include <functional>
#include <random>
#include <vector>

#include <benchmark/benchmark.h>

#include "solvers/dense_qp_solver.h"
#include "solvers/ipopt_qp_solver.h"
#include "tests/solvers/random_qp.h"

namespace braver {
namespace {

constexpr int kSetSize = 64;

std::vector<QpProblem> MakeSet(unsigned seed, const std::function<QpProblem(std::mt19937&)>& make) {
  std::mt19937 rng(seed);
  std::vector<QpProblem> set;
  for (int i = 0; i < kSetSize; ++i) set.push_back(make(rng));
  return set;
}

const std::vector<QpProblem>& ContactSet() {
  static const std::vector<QpProblem> set = MakeSet(1, testing::ContactQp);
  return set;
}

const std::vector<QpProblem>& TorqueSet() {
  static const std::vector<QpProblem> set = MakeSet(2, testing::TorqueQp);
  return set;
}

// One torque QP over 64 ticks: the cost's targets drift by a small random walk.
const std::vector<QpProblem>& TorqueSequence() {
  static const std::vector<QpProblem> set = [] {
    std::mt19937 rng(3);
    QpProblem p = testing::TorqueQp(rng);
    std::vector<QpProblem> s;
    for (int i = 0; i < kSetSize; ++i) {
      p.g += testing::Gaussian(rng, p.num_variables(), 1) * 0.05;
      s.push_back(p);
    }
    return s;
  }();
  return set;
}

DenseQpSolver::Options DenseOptions(bool warm_start) {
  DenseQpSolver::Options o;
  o.warm_start = warm_start;
  return o;
}

// Seconds per solve of `solver` over `rounds` passes through `set`.
double SecondsPerSolve(QpSolver& solver, const std::vector<QpProblem>& set, int rounds) {
  Eigen::VectorXd x;
  const auto start = std::chrono::steady_clock::now();
  for (int r = 0; r < rounds; ++r) {
    for (const QpProblem& p : set) {
      solver.Solve(p, &x);
      benchmark::DoNotOptimize(x.data());
    }
  }
  const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start;
  return elapsed.count() / (rounds * set.size());
}

// The benchmark loop: one Solve per iteration, cycling through `set`.
void SolveLoop(benchmark::State& state, QpSolver& solver, const std::vector<QpProblem>& set) {
  Eigen::VectorXd x;
  std::size_t i = 0;
  long failures = 0, iterations = 0;
  for (auto _ : state) {
    failures += solver.Solve(set[i], &x) != QpStatus::kSolved;
    benchmark::DoNotOptimize(x.data());
    iterations += solver.stats().iterations;
    i = (i + 1) % set.size();
  }
  state.counters["failures"] = static_cast<double>(failures);
  state.counters["qp_iterations"] =
      benchmark::Counter(static_cast<double>(iterations), benchmark::Counter::kAvgIterations);
}

void BM_ContactDense(benchmark::State& state) {
  DenseQpSolver solver(DenseOptions(false));  // unrelated problems: nothing to warm start from
  SolveLoop(state, solver, ContactSet());
}

void BM_ContactIpopt(benchmark::State& state) {
  DenseQpSolver dense(DenseOptions(false));
  const double dense_seconds = SecondsPerSolve(dense, ContactSet(), 50);
  IpoptQpSolver solver;
  const auto start = std::chrono::steady_clock::now();
  SolveLoop(state, solver, ContactSet());
  const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start;
  state.counters["ipopt_over_dense"] = elapsed.count() / state.iterations() / dense_seconds;
}

void BM_TorqueDense(benchmark::State& state) {
  DenseQpSolver solver(DenseOptions(false));
  SolveLoop(state, solver, TorqueSet());
}

void BM_TorqueIpopt(benchmark::State& state) {
  DenseQpSolver dense(DenseOptions(false));
  const double dense_seconds = SecondsPerSolve(dense, TorqueSet(), 20);
  IpoptQpSolver solver;
  const auto start = std::chrono::steady_clock::now();
  SolveLoop(state, solver, TorqueSet());
  const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start;
  state.counters["ipopt_over_dense"] = elapsed.count() / state.iterations() / dense_seconds;
}

void BM_TorqueSequenceDenseCold(benchmark::State& state) {
  DenseQpSolver solver(DenseOptions(false));
  SolveLoop(state, solver, TorqueSequence());
}

void BM_TorqueSequenceDenseWarm(benchmark::State& state) {
  DenseQpSolver solver(DenseOptions(true));
  SolveLoop(state, solver, TorqueSequence());
}

BENCHMARK(BM_ContactDense)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ContactIpopt)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_TorqueDense)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_TorqueIpopt)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_TorqueSequenceDenseCold)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_TorqueSequenceDenseWarm)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace braver

BENCHMARK_MAIN();
