// Speed of the plant and of the controller's robot model.
//   BM_PlantStanding/<integrator>: BRAVER standing on the vertical gantry under a joint PD
//     (contact active on both feet), the PD recomputed and AdvanceTo called every 2 ms with
//     0.5 ms internal steps. Counter realtime_factor = simulated seconds per wall second;
//     us_per_return = wall microseconds per 2 ms call.
//   BM_PlantFalling: the free-floating robot, torques zero, from standing until it lies on the
//     ground (contact making and breaking); same counters.
//   BM_RobotModelUpdate: RobotModel::Update (M, h, feet, Jacobians, J-dot v, CoM, centroidal
//     inertia and momentum) at random states; counter update_us.
// Run: build/tests/bench/bench_plant --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <chrono>
#include <random>
#include <vector>

#include "systems/model/robot_model.h"
#include "plants/simbody_plant.h"

namespace braver {
namespace {

constexpr double kTick = 0.002;
using Clock = std::chrono::steady_clock;

// Plain counters from our own wall clock (Benchmark's rate counters print odd units).
void SetPlantCounters(benchmark::State& state, double returns, double wall_seconds) {
  state.counters["realtime_factor"] = returns * kTick / wall_seconds;
  state.counters["us_per_return"] = wall_seconds / returns * 1e6;
}

Eigen::VectorXd Stance() {
  Eigen::VectorXd q(6);
  q << 0.0, -0.7, 1.3, 0.0, -0.7, 1.3;
  return q;
}

void BM_PlantStanding(benchmark::State& state) {
  PlantConfig config;
  config.gantry = Gantry::kVerticalOnly;
  config.integrator.kind = static_cast<PlantIntegrator>(state.range(0));
  config.initial_joint_positions = Stance();
  SimbodyPlant plant(config);
  const Eigen::VectorXd target = Stance();
  Eigen::VectorXd tau(6);
  auto tick = [&] {
    const PlantState& s = plant.state();
    tau = 100.0 * (target - s.joint_positions) - 0.5 * s.joint_velocities;
    plant.SetJointTorques(tau);
    plant.AdvanceTo(plant.time() + kTick);
  };
  while (plant.time() < 0.5) tick();  // settle on the feet first
  const int kReturns = 250;           // 0.5 s simulated per iteration
  double wall = 0.0;
  for (auto _ : state) {
    const Clock::time_point t0 = Clock::now();
    for (int k = 0; k < kReturns; ++k) tick();
    wall += std::chrono::duration<double>(Clock::now() - t0).count();
  }
  SetPlantCounters(state, static_cast<double>(state.iterations()) * kReturns, wall);
  state.counters["in_contact"] = plant.state().in_contact[0] && plant.state().in_contact[1];
}
BENCHMARK(BM_PlantStanding)
    ->ArgName("integrator")
    ->Arg(static_cast<int>(PlantIntegrator::kSemiExplicitEuler))
    ->Arg(static_cast<int>(PlantIntegrator::kRungeKutta4))
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_PlantFalling(benchmark::State& state) {
  PlantConfig config;
  config.initial_joint_positions = Stance();
  SimbodyPlant plant(config);
  const PlantState start = plant.state();
  const int kReturns = 500;  // 1 s: stands briefly, tips over, lands
  double wall = 0.0;
  for (auto _ : state) {
    state.PauseTiming();
    plant.SetState(0.0, start.q, start.v);
    state.ResumeTiming();
    const Clock::time_point t0 = Clock::now();
    for (int k = 1; k <= kReturns; ++k) plant.AdvanceTo(k * kTick);
    wall += std::chrono::duration<double>(Clock::now() - t0).count();
  }
  SetPlantCounters(state, static_cast<double>(state.iterations()) * kReturns, wall);
}
BENCHMARK(BM_PlantFalling)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_RobotModelUpdate(benchmark::State& state) {
  RobotModel model(UrdfModel::BraverUrdfPath());
  std::mt19937 gen(1);
  std::normal_distribution<double> n(0.0, 1.0);
  std::vector<Eigen::VectorXd> qs(64), vs(64);
  for (int i = 0; i < 64; ++i) {
    qs[i] = Eigen::VectorXd::Zero(13);
    vs[i] = Eigen::VectorXd::Zero(12);
    for (int j = 0; j < 13; ++j) qs[i][j] = n(gen);
    qs[i].segment<4>(3).normalize();
    for (int j = 0; j < 12; ++j) vs[i][j] = n(gen);
  }
  int k = 0;
  const Clock::time_point t0 = Clock::now();
  for (auto _ : state) {
    model.Update(qs[k & 63], vs[k & 63]);
    benchmark::DoNotOptimize(model.mass_matrix().data());
    benchmark::DoNotOptimize(model.foot_jacobian_dot_v(1).data());
    ++k;
  }
  const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
  state.counters["update_us"] = wall / static_cast<double>(state.iterations()) * 1e6;
}
BENCHMARK(BM_RobotModelUpdate)->UseRealTime();

}  // namespace
}  // namespace braver

BENCHMARK_MAIN();
