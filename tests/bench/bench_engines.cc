// The two physics engines side by side (issue 16), each figure a realtime factor (simulated s
// per wall s) measured in the same run:
//   BM_PlantAlone/simbody|mujoco: the plant alone, BRAVER standing on the vertical gantry under a
//     joint PD recomputed every 2 ms (both feet in contact), AdvanceTo every 2 ms with 0.5 ms
//     steps: the scenario of bench_plant's BM_PlantStanding, on either engine.
//   BM_ClosedLoop/simbody|mujoco: the whole walking loop of `braver run walk` (sensors,
//     estimators, controller, plant), 5 s at 0.05 m/s.
//   BM_EngineRatios: both of the above on both engines, one after the other in one iteration;
//     counters plant_mujoco_over_simbody and loop_mujoco_over_simbody (ratios of realtime
//     factors; the machine's load changes the absolute figures more than the ratios).
// Each realtime factor is also given per CPU second of the thread (`*_cpu`: simulated s per s
// of the thread's CPU time), which a loaded machine leaves nearly unchanged: on an idle machine
// the wall and CPU figures agree, on a shared one only the CPU figures are comparable.
// Run: ./braver bench engines
#include <benchmark/benchmark.h>

#include <time.h>

#include <chrono>

#include "diagrams/walk_loop.h"
#include "diagrams/walk_run.h"
#include "systems/framework/simulator.h"
#include "plants/plant_simulation.h"

namespace braver {
namespace {

constexpr double kTick = 0.002;
using Clock = std::chrono::steady_clock;

// Seconds of CPU time of the calling thread.
double ThreadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// Simulated seconds per wall second and per CPU second of one run (0: not the scenario).
struct Factors {
  double wall = 0.0, cpu = 0.0;
};

template <class Run>
Factors Measure(double simulated_s, Run run) {
  const Clock::time_point t0 = Clock::now();
  const double c0 = ThreadCpuSeconds();
  if (!run()) return {};
  const double cpu = ThreadCpuSeconds() - c0;
  const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
  return {simulated_s / wall, simulated_s / cpu};
}

// The plant alone standing on the gantry for `seconds` (after 0.5 s settling).
Factors PlantRealtimeFactor(PlantEngine engine, double seconds) {
  PlantConfig config;
  config.engine = engine;
  config.gantry = Gantry::kVerticalOnly;
  config.initial_joint_positions = BraverNominalStance();
  const std::unique_ptr<PlantSimulation> plant = MakePlantSimulation(config);
  const Eigen::VectorXd target = BraverNominalStance();
  Eigen::VectorXd tau(6);
  auto tick = [&] {
    const PlantState& s = plant->state();
    tau = 100.0 * (target - s.joint_positions) - 0.5 * s.joint_velocities;
    plant->SetJointTorques(tau);
    plant->AdvanceTo(plant->time() + kTick);
  };
  while (plant->time() < 0.5) tick();
  const int returns = static_cast<int>(seconds / kTick);
  return Measure(returns * kTick, [&] {
    for (int k = 0; k < returns; ++k) tick();
    return plant->state().in_contact[0] && plant->state().in_contact[1];
  });
}

// The walking loop of `braver run walk` (built first, then stepped 5 s, as RunWalk does).
Factors LoopRealtimeFactor(PlantEngine engine) {
  WalkOptions o;
  o.plant.engine = engine;
  o.duration_s = 5.0;
  const WalkLoop loop = BuildWalkLoop(o);
  Simulator sim(*loop.diagram);
  AddFallDetector(sim, *loop.plant);
  return Measure(o.duration_s, [&] { return !sim.AdvanceTo(o.duration_s).stopped; });
}

void BM_PlantAlone(benchmark::State& state, PlantEngine engine) {
  Factors f;
  for (auto _ : state) f = PlantRealtimeFactor(engine, 1.0);
  state.counters["realtime_factor"] = f.wall;
  state.counters["realtime_factor_cpu"] = f.cpu;
}

void BM_ClosedLoop(benchmark::State& state, PlantEngine engine) {
  Factors f;
  for (auto _ : state) f = LoopRealtimeFactor(engine);
  state.counters["realtime_factor"] = f.wall;
  state.counters["realtime_factor_cpu"] = f.cpu;
}

void BM_EngineRatios(benchmark::State& state) {
  for (auto _ : state) {
    const Factors ps = PlantRealtimeFactor(PlantEngine::kSimbody, 2.0);
    const Factors pm = PlantRealtimeFactor(PlantEngine::kMujoco, 2.0);
    const Factors ls = LoopRealtimeFactor(PlantEngine::kSimbody);
    const Factors lm = LoopRealtimeFactor(PlantEngine::kMujoco);
    state.counters["plant_simbody"] = ps.wall;
    state.counters["plant_mujoco"] = pm.wall;
    state.counters["plant_mujoco_over_simbody"] = pm.wall / ps.wall;
    state.counters["plant_mujoco_over_simbody_cpu"] = pm.cpu / ps.cpu;
    state.counters["loop_simbody"] = ls.wall;
    state.counters["loop_mujoco"] = lm.wall;
    state.counters["loop_mujoco_over_simbody"] = lm.wall / ls.wall;
    state.counters["loop_mujoco_over_simbody_cpu"] = lm.cpu / ls.cpu;
  }
}

BENCHMARK_CAPTURE(BM_PlantAlone, simbody, PlantEngine::kSimbody)->Iterations(3)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PlantAlone, mujoco, PlantEngine::kMujoco)->Iterations(3)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ClosedLoop, simbody, PlantEngine::kSimbody)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ClosedLoop, mujoco, PlantEngine::kMujoco)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EngineRatios)->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace braver

BENCHMARK_MAIN();
