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
// Run: ./braver bench engines
#include <benchmark/benchmark.h>

#include <chrono>

#include "diagrams/walk_run.h"
#include "plants/plant_simulation.h"

namespace braver {
namespace {

constexpr double kTick = 0.002;
using Clock = std::chrono::steady_clock;

// Realtime factor of the plant alone standing on the gantry for `seconds` (after 0.5 s settling).
double PlantRealtimeFactor(PlantEngine engine, double seconds) {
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
  const Clock::time_point t0 = Clock::now();
  for (int k = 0; k < returns; ++k) tick();
  const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
  if (!(plant->state().in_contact[0] && plant->state().in_contact[1])) return 0.0;  // not the scenario
  return returns * kTick / wall;
}

double LoopRealtimeFactor(PlantEngine engine) {
  WalkOptions o;
  o.plant.engine = engine;
  o.duration_s = 5.0;
  const WalkResult r = RunWalk(o);
  return r.summary.fell ? 0.0 : r.summary.realtime_factor;
}

void BM_PlantAlone(benchmark::State& state, PlantEngine engine) {
  double rtf = 0.0;
  for (auto _ : state) rtf = PlantRealtimeFactor(engine, 1.0);
  state.counters["realtime_factor"] = rtf;
}

void BM_ClosedLoop(benchmark::State& state, PlantEngine engine) {
  double rtf = 0.0;
  for (auto _ : state) rtf = LoopRealtimeFactor(engine);
  state.counters["realtime_factor"] = rtf;
}

void BM_EngineRatios(benchmark::State& state) {
  for (auto _ : state) {
    const double ps = PlantRealtimeFactor(PlantEngine::kSimbody, 2.0);
    const double pm = PlantRealtimeFactor(PlantEngine::kMujoco, 2.0);
    const double ls = LoopRealtimeFactor(PlantEngine::kSimbody);
    const double lm = LoopRealtimeFactor(PlantEngine::kMujoco);
    state.counters["plant_simbody"] = ps;
    state.counters["plant_mujoco"] = pm;
    state.counters["plant_mujoco_over_simbody"] = pm / ps;
    state.counters["loop_simbody"] = ls;
    state.counters["loop_mujoco"] = lm;
    state.counters["loop_mujoco_over_simbody"] = lm / ls;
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
