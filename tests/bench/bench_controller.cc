// The walking controller's cost (issue 4):
//   BM_ControllerTick: one 500 Hz controller tick (robot model, gait, foot placement, swing,
//     trunk planner QP, whole-body planner, KinWBC, torque QP, joint feedback) on states recorded
//     from a walking run; counters median_us and p99_us over all ticks timed (wall clock), and
//     median_cpu_us, p99_cpu_us (this thread's CPU time: what a loaded machine leaves of it).
//     Each timed sample is Simulator::AdvanceTo by one tick with set_reuse_outputs(true): one
//     evaluation of the controller. /reeval:1 leaves it off, as these figures were taken before
//     (the tick's outputs computed at the end of a call and again at the start of the next).
//   BM_ControllerTickRatio: the same ticks on two controllers stepped alternately, one on the
//     fixed-size task algebra and the reduced torque QP (today's path), one on the reference
//     path of before issue 18 (reference_path.h); counters per path and old_over_new_median|p99
//     (CPU time). BM_ControllerTick/reference:1 is the old path alone.
//     Run both on an idle machine: bench_controller --benchmark_filter='ControllerTick'
//   BM_TorqueQp/dense and /ipopt: the same recorded torque QPs (eq. 29) solved by each backend;
//     BM_TorqueQpRatio reports ipopt_over_dense measured in one run.
//   BM_ClosedLoop: realtime_factor of the whole walking loop (plant included), 5 s walks.
//   BM_ClosedLoop30s/reference:0|1: the acceptance walk (WalkOptions{}: 30 s at 0.05 m/s, the
//     proposed observer, the log) on today's controller path and on the old one; counters
//     realtime_factor (wall clock, as summary.json) and cpu_realtime_factor (simulated s per s
//     of this process's CPU time: what a loaded machine leaves of it).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <memory>
#include <string>

#include "diagrams/state_replay.h"
#include "diagrams/walk_loop.h"
#include "diagrams/walk_run.h"
#include "solvers/dense_qp_solver.h"
#include "solvers/ipopt_qp_solver.h"
#include "systems/controllers/reference_path.h"
#include "systems/controllers/torque_qp.h"
#include "systems/framework/diagram_builder.h"
#include "systems/framework/simulator.h"

namespace braver {

const std::vector<RobotState>& States() {
  static const std::vector<RobotState> s = RecordWalkStates(WalkOptions{}, 6.0);
  return s;
}

struct Replay {
  std::unique_ptr<Diagram> diagram;
  const TorqueQp* tqp = nullptr;
};

Replay BuildReplay() {
  const RobotModel model(UrdfModel::BraverUrdfPath());
  DiagramBuilder b("replay");
  auto& replay = b.Add<StateReplay>("replay", States(), 2e-3);
  auto& controller = b.Add(BuildWalkingController(model, ControllerConfig{}, "dense"));
  b.Connect(replay.state(), controller.GetInput<RobotState>("state"));
  Replay r;
  r.tqp = static_cast<const TorqueQp*>(static_cast<const Diagram&>(controller).FindChild("torque_qp"));
  r.diagram = b.Build();
  return r;
}

double Percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  return v[static_cast<size_t>(p * (v.size() - 1))];
}

double ThreadCpuUs() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return 1e6 * static_cast<double>(ts.tv_sec) + 1e-3 * static_cast<double>(ts.tv_nsec);
}

// Wall and CPU microseconds of one tick of `sim`, advanced to `t`.
void TimeTick(Simulator& sim, double t, std::vector<double>* wall, std::vector<double>* cpu) {
  const auto a = std::chrono::steady_clock::now();
  const double c = ThreadCpuUs();
  sim.AdvanceTo(t);
  cpu->push_back(ThreadCpuUs() - c);
  wall->push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - a).count());
}

void BM_ControllerTick(benchmark::State& state) {
  SetControllerReferencePath(state.range(0) != 0);
  Replay r = BuildReplay();
  Simulator sim(*r.diagram);
  sim.AdvanceTo(1.0);  // warm-up
  sim.set_reuse_outputs(state.range(1) == 0);
  std::vector<double> us, cpu;
  us.reserve(1 << 20);
  cpu.reserve(1 << 20);
  double t = sim.time();
  for (auto _ : state) {
    t += 2e-3;
    TimeTick(sim, t, &us, &cpu);
  }
  SetControllerReferencePath(false);
  state.SetLabel(std::string(state.range(0) ? "reference (before)" : "fixed-size (now)") +
                 (state.range(1) ? ", each tick evaluated twice (as measured before)" : ""));
  state.counters["median_us"] = Percentile(us, 0.5);
  state.counters["p99_us"] = Percentile(us, 0.99);
  state.counters["median_cpu_us"] = Percentile(cpu, 0.5);
  state.counters["p99_cpu_us"] = Percentile(cpu, 0.99);
}

void BM_ControllerTickRatio(benchmark::State& state) {
  Replay now = BuildReplay(), before = BuildReplay();
  Simulator sim_now(*now.diagram);
  sim_now.AdvanceTo(1.0);
  sim_now.set_reuse_outputs(true);
  SetControllerReferencePath(true);  // the old torque QP's sizes, from the context's creation
  Simulator sim_before(*before.diagram);
  sim_before.AdvanceTo(1.0);
  sim_before.set_reuse_outputs(true);
  std::vector<double> wall[2], cpu[2];
  double t = sim_now.time();
  for (auto _ : state) {
    t += 2e-3;
    SetControllerReferencePath(false);
    TimeTick(sim_now, t, &wall[0], &cpu[0]);
    SetControllerReferencePath(true);
    TimeTick(sim_before, t, &wall[1], &cpu[1]);
  }
  SetControllerReferencePath(false);
  const char* name[2] = {"now", "before"};
  for (int k = 0; k < 2; ++k) {
    state.counters[std::string(name[k]) + "_median_us"] = Percentile(wall[k], 0.5);
    state.counters[std::string(name[k]) + "_p99_us"] = Percentile(wall[k], 0.99);
    state.counters[std::string(name[k]) + "_median_cpu_us"] = Percentile(cpu[k], 0.5);
    state.counters[std::string(name[k]) + "_p99_cpu_us"] = Percentile(cpu[k], 0.99);
  }
  state.counters["old_over_new_median"] = Percentile(cpu[1], 0.5) / Percentile(cpu[0], 0.5);
  state.counters["old_over_new_p99"] = Percentile(cpu[1], 0.99) / Percentile(cpu[0], 0.99);
}

// Torque QPs recorded from the controller running on the walking states.
const std::vector<QpProblem>& Problems() {
  static const std::vector<QpProblem> problems = [] {
    std::vector<QpProblem> p;
    Replay r = BuildReplay();
    Simulator sim(*r.diagram);
    for (int k = 1; k <= 600; ++k) {
      sim.AdvanceTo(k * 2e-3);
      const Context& c = sim.context().Of(*r.tqp);
      if (k > 150 && k % 3 == 0)
        if (const QpProblem* q = r.tqp->last_problem(c)) p.push_back(*q);
    }
    return p;
  }();
  return problems;
}

void BM_TorqueQp(benchmark::State& state, bool ipopt) {
  std::unique_ptr<QpSolver> solver;
  if (ipopt) {
    solver = std::make_unique<IpoptQpSolver>();
  } else {
    solver = std::make_unique<DenseQpSolver>();
  }
  const auto& problems = Problems();
  Eigen::VectorXd x;
  size_t k = 0, failures = 0;
  for (auto _ : state) {
    if (solver->Solve(problems[k++ % problems.size()], &x) != QpStatus::kSolved) ++failures;
  }
  state.counters["problems"] = static_cast<double>(problems.size());
  state.counters["failures"] = static_cast<double>(failures);
}

void BM_TorqueQpRatio(benchmark::State& state) {
  const auto& problems = Problems();
  DenseQpSolver dense;
  IpoptQpSolver ipopt;
  Eigen::VectorXd x;
  double t_dense = 0, t_ipopt = 0;
  for (auto _ : state) {
    for (const auto& p : problems) {
      auto a = std::chrono::steady_clock::now();
      dense.Solve(p, &x);
      auto b = std::chrono::steady_clock::now();
      ipopt.Solve(p, &x);
      auto c = std::chrono::steady_clock::now();
      t_dense += std::chrono::duration<double>(b - a).count();
      t_ipopt += std::chrono::duration<double>(c - b).count();
    }
  }
  state.counters["dense_us"] = 1e6 * t_dense / (state.iterations() * problems.size());
  state.counters["ipopt_us"] = 1e6 * t_ipopt / (state.iterations() * problems.size());
  state.counters["ipopt_over_dense"] = t_ipopt / t_dense;
}

void BM_ClosedLoop(benchmark::State& state) {
  WalkOptions o;
  o.duration_s = 5.0;
  double rtf = 0;
  for (auto _ : state) {
    const WalkResult r = RunWalk(o);
    rtf = r.summary.realtime_factor;
    benchmark::DoNotOptimize(r.summary.mean_speed_x);
  }
  state.counters["realtime_factor"] = rtf;
}

double ProcessCpuSeconds() {
  timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

void BM_ClosedLoop30s(benchmark::State& state) {
  SetControllerReferencePath(state.range(0) != 0);
  double rtf = 0, cpu_rtf = 0;
  for (auto _ : state) {
    const double c = ProcessCpuSeconds();
    const WalkResult r = RunWalk(WalkOptions{});
    cpu_rtf = r.summary.duration_s / (ProcessCpuSeconds() - c);
    rtf = r.summary.realtime_factor;
    if (r.summary.fell) state.SkipWithError("the acceptance walk fell");
  }
  SetControllerReferencePath(false);
  state.counters["realtime_factor"] = rtf;
  state.counters["cpu_realtime_factor"] = cpu_rtf;
}

}  // namespace braver

using braver::BM_ClosedLoop;
using braver::BM_ClosedLoop30s;
using braver::BM_ControllerTick;
using braver::BM_ControllerTickRatio;
using braver::BM_TorqueQp;
using braver::BM_TorqueQpRatio;
BENCHMARK(BM_ControllerTick)->ArgNames({"reference", "reeval"})->Args({0, 0})->Args({1, 0})->Args({0, 1})->Iterations(2500)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ControllerTickRatio)->Iterations(2500)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_TorqueQp, dense, false)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_TorqueQp, ipopt, true)->Unit(benchmark::kMicrosecond)->MinTime(1.0);
BENCHMARK(BM_TorqueQpRatio)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ClosedLoop)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ClosedLoop30s)->ArgName("reference")->Arg(0)->Arg(1)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
