// Framework overhead: a chain of N trivial pass-through blocks (y = u, direct feedthrough, every
// base step) fed by a clock, stepped by the Simulator. Counter ns_per_block = wall time per
// block per tick. Drake's framework costs about 160 ns per trivial block per evaluation
// (drake #15421); the goal here is <= 20 ns.
#include <benchmark/benchmark.h>

#include <chrono>

#include "systems/framework/diagram_builder.h"
#include "systems/framework/simulator.h"

namespace braver {
namespace {

class PassThrough final : public System {
 public:
  explicit PassThrough(std::string name) : System(std::move(name)) {
    u_ = DeclareInput<double>("u");
    DeclareOutput<double>("y", "", &PassThrough::Calc, {u_.index});
  }
  void Calc(const Context& c, double* y) const { *y = c.input(u_); }
  InputPort<double> u_;
};

class Clock final : public System {
 public:
  explicit Clock(std::string name) : System(std::move(name)) {
    DeclareOutput<double>("y", "s", &Clock::Calc, {});
  }
  void Calc(const Context& c, double* y) const { *y = c.time(); }
};

void BM_PassThroughChain(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  DiagramBuilder b("chain");
  b.Add<Clock>("clock");
  std::string prev = "clock";
  for (int i = 0; i < n; ++i) {
    const std::string name = "p" + std::to_string(i);
    b.Add<PassThrough>(name);
    b.Connect(prev + ".y", name + ".u");
    prev = name;
  }
  auto d = b.Build();
  Simulator sim(*d);
  sim.Initialize();
  const long ticks_per_iter = 1000;
  double t = 0;
  const auto start = std::chrono::steady_clock::now();
  for (auto _ : state) {
    t += ticks_per_iter * d->base_step();
    benchmark::DoNotOptimize(sim.AdvanceTo(t).ticks);
  }
  const double blocks = static_cast<double>(n + 1);
  const double ns = std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - start).count();
  state.counters["ns_per_block"] = ns / (static_cast<double>(state.iterations()) * ticks_per_iter * blocks);
  state.counters["blocks"] = blocks;
}

}  // namespace
}  // namespace braver

BENCHMARK(braver::BM_PassThroughChain)->Arg(3)->Arg(100)->Arg(1000)->Unit(benchmark::kMicrosecond);
BENCHMARK_MAIN();
