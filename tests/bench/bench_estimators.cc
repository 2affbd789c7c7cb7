// The estimators' cost per 500 Hz tick (issue 5; goal: all estimators together <= 10 us).
//
// The estimators' inputs (the state their robot model is evaluated at, the commanded torques,
// the gait, the IMU and encoder samples) are recorded at every 2 ms tick of a real walk
// (WalkOptions{}: 0.05 m/s, noiseless sensors), then replayed into the estimator blocks alone,
// one tick per benchmark iteration (one Simulator::AdvanceTo of 2 ms on a diagram whose base step
// is 2 ms), timed with steady_clock around that call only:
//   BM_AllEstimators    the proposed disturbance estimator (BuildDisturbanceEstimator, eqs.
//                       2-18, moving average on), the GM baseline at its default 10 Hz
//                       (BuildBaselineEstimator; what `--estimator gm` adds to the walk) and the
//                       base state estimator: the goal figure
//   BM_PaperObservers   the same with the paper's comparison set side by side (`--observers
//                       proposed,gm:100,gm:10,gm:5,gm:1,gm:0.1`) and the base state estimator
//   BM_Proposed, BM_Baseline, BM_BaseState   each alone
//   BM_LowLag           the low-lag estimator (BuildLowLagEstimator: the same front end, the
//                       gait noise cancellers in place of eq. 18) alone
//   BM_LowLagStage      its last stage alone: the two GaitNoiseCanceller blocks (force, torque)
//                       fed the raw estimates the walk's front end gave (issue 11: <= 5 us)
//   BM_ReplayOnly       the replay source alone (framework and copying of the inputs: a floor
//                       included in every figure above)
//   BM_AllEstimatorsWithModel   BM_AllEstimators plus the observers' own RobotModel update at the
//                       base state estimate (see below)
// Counters: median_us and p99_us over the ticks timed; the Time column is their mean (the CPU
// column also counts the untimed model updates between ticks).
//
// Not included (but in BM_AllEstimatorsWithModel): the robot model the observers read (M, h,
// Jacobians, CoM, centroidal terms: a RobotModel update). When the controller and the observers
// read the same state (`--state estimated`, or `--observer-state controller`) the controller
// computes it once per tick and shares it as a ModelView; in the walk's default wiring (controller
// on the truth, observers proprioceptive) the walk evaluates a second one for the observers at
// the base state estimate ("observer_model"). Here it is computed between the timed calls (see
// ModelRing), at the state the walk's observers read. The base state estimator's own leg
// kinematics (it cannot use a model of its own output) are included.
//
// Run: ./braver bench estimators --benchmark_repetitions=5 (or build/tests/bench/bench_estimators).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "diagrams/walk_loop.h"
#include "systems/controllers/robot_model_block.h"
#include "systems/estimators/base_state_estimator.h"
#include "systems/estimators/gait_noise_canceller.h"
#include "systems/estimators/low_lag_estimator.h"
#include "systems/estimators/proposed_estimator.h"
#include "systems/framework/diagram_builder.h"
#include "systems/framework/simulator.h"
#include "systems/sensors/imu_model.h"
#include "systems/sensors/joint_encoders.h"

namespace braver {
namespace {

constexpr double kDt = 2e-3;  // s, the estimators' period
using Vector6 = Eigen::Matrix<double, 6, 1>;

// What the estimators read at one tick of the walk.
struct Inputs {
  RobotState state;  // the state the walk's observers evaluate their robot model at
  Vector6 tau = Vector6::Zero();  // commanded joint torques, N m
  GaitState gait;
  ImuSample imu;
  JointSample joints;
  Eigen::Vector3d f_raw = Eigen::Vector3d::Zero(), tau_raw = Eigen::Vector3d::Zero();  // the front end's, N, N m
};

// The inputs at every tick of `seconds` of the default walk (sensors on, truth to the controller,
// observers on the base state estimate).
std::vector<Inputs> RecordInputs(double seconds) {
  WalkOptions o;
  o.duration_s = seconds;
  WalkLoop loop = BuildWalkLoop(o);
  const auto* imu = static_cast<const ImuModel*>(loop.diagram->FindChild("imu"));
  const auto* encoders = static_cast<const JointEncoders*>(loop.diagram->FindChild("encoders"));
  const auto* base = static_cast<const BaseStateEstimator*>(loop.diagram->FindChild("base_state_estimator"));
  const OutputPort<RobotState> observed =
      o.estimated_state || !o.observers_on_controller_state ? base->state() : loop.plant->state();
  const OutputPort<GaitState> gait = loop.controller->GetOutput<GaitState>("gait");
  const System* proposed = loop.diagram->FindChild("proposed");
  const auto f_raw = proposed->GetOutput<Eigen::Vector3d>("f_ext_raw");
  const auto tau_raw = proposed->GetOutput<Eigen::Vector3d>("tau_ext_raw");
  Simulator sim(*loop.diagram);
  sim.Initialize();
  std::vector<Inputs> rec;
  const long n = static_cast<long>(seconds / kDt);
  for (long k = 0; k < n; ++k) {
    const DiagramContext& c = sim.context();
    const RobotState& x = c.Get(loop.plant->state());
    if (!x.q.allFinite() || !x.v.allFinite() || x.q[2] < 0.15) break;  // fell: keep what was recorded
    rec.push_back({c.Get(observed), c.Get(loop.tau), c.Get(gait), c.Get(imu->sample()),
                   c.Get(encoders->sample()), c.Get(f_raw), c.Get(tau_raw)});
    sim.AdvanceTo((k + 1) * kDt);
  }
  return rec;
}

const std::vector<Inputs>& Recorded() {
  // 6 s of walking; the first second (standing, first steps) is dropped.
  static const std::vector<Inputs> r = [] {
    std::vector<Inputs> all = RecordInputs(6.0);
    const long skip = static_cast<long>(1.0 / kDt);
    if (static_cast<long>(all.size()) < skip + 250)
      throw std::runtime_error("bench_estimators: the walk fell after " + std::to_string(all.size() * kDt) + " s");
    if (all.size() * kDt < 6.0 - kDt / 2)
      std::fprintf(stderr, "bench_estimators: the walk fell after %.2f s; replaying that\n", all.size() * kDt);
    return std::vector<Inputs>(all.begin() + skip, all.end());
  }();
  return r;
}

// Two robot models updated by the benchmark loop outside the timed region. Simulator::AdvanceTo
// from t_k to t_{k+1} uses the outputs computed at t_k (they are cached by the blocks) and ends
// by computing the outputs at t_{k+1}: so before that call, the model of tick k + 1 is written
// into the other slot while slot k % 2 still holds tick k's.
struct ModelRing {
  explicit ModelRing(const RobotModel& prototype)
      : models{RobotModel(prototype.urdf()), RobotModel(prototype.urdf())},
        q(Eigen::VectorXd::Zero(13)),
        v(Eigen::VectorXd::Zero(12)) {}
  void Set(long tick, const RobotState& x) {
    q = x.q;
    v = x.v;
    models[tick % 2].Update(q, v);
  }
  RobotModel models[2];
  Eigen::VectorXd q, v;
};

// Plays back the recorded inputs, the k-th sample giving those of tick k mod n, and the model of
// tick k from the ring.
class InputsReplay final : public System {
 public:
  InputsReplay(std::string name, const std::vector<Inputs>& inputs, const ModelRing& ring)
      : System(std::move(name)), inputs_(inputs), ring_(ring) {
    DeclarePeriod(kDt);
    model_ = DeclareOutput<ModelView>("model", "", &InputsReplay::CalcModel, {});
    tau_ = DeclareOutput<Vector6>("tau", "N m", &InputsReplay::CalcTau, {});
    gait_ = DeclareOutput<GaitState>("gait", "", &InputsReplay::CalcGait, {});
    imu_ = DeclareOutput<ImuSample>("imu", "", &InputsReplay::CalcImu, {});
    joints_ = DeclareOutput<JointSample>("joints", "", &InputsReplay::CalcJoints, {});
    f_raw_ = DeclareOutput<Eigen::Vector3d>("f_raw", "N", &InputsReplay::CalcForce, {});
    tau_raw_ = DeclareOutput<Eigen::Vector3d>("tau_raw", "N m", &InputsReplay::CalcTorque, {});
    index_ = DeclareState<long>("index", 0L);
  }
  std::string kind() const override { return "InputsReplay"; }
  OutputPort<ModelView> model() const { return model_; }
  OutputPort<Vector6> tau() const { return tau_; }
  OutputPort<GaitState> gait() const { return gait_; }
  OutputPort<ImuSample> imu() const { return imu_; }
  OutputPort<JointSample> joints() const { return joints_; }
  OutputPort<Eigen::Vector3d> f_raw() const { return f_raw_; }
  OutputPort<Eigen::Vector3d> tau_raw() const { return tau_raw_; }
  void Update(Context& ctx) const override { ++ctx.mutable_state(index_); }

 private:
  const Inputs& At(const Context& ctx) const {
    return inputs_[static_cast<size_t>(ctx.state(index_)) % inputs_.size()];
  }
  void CalcModel(const Context& ctx, ModelView* out) const { out->model = &ring_.models[ctx.state(index_) % 2]; }
  void CalcTau(const Context& ctx, Vector6* out) const { *out = At(ctx).tau; }
  void CalcGait(const Context& ctx, GaitState* out) const { *out = At(ctx).gait; }
  void CalcImu(const Context& ctx, ImuSample* out) const { *out = At(ctx).imu; }
  void CalcJoints(const Context& ctx, JointSample* out) const { *out = At(ctx).joints; }
  void CalcForce(const Context& ctx, Eigen::Vector3d* out) const { *out = At(ctx).f_raw; }
  void CalcTorque(const Context& ctx, Eigen::Vector3d* out) const { *out = At(ctx).tau_raw; }

  const std::vector<Inputs>& inputs_;
  const ModelRing& ring_;
  OutputPort<ModelView> model_;
  OutputPort<Vector6> tau_;
  OutputPort<GaitState> gait_;
  OutputPort<ImuSample> imu_;
  OutputPort<JointSample> joints_;
  OutputPort<Eigen::Vector3d> f_raw_, tau_raw_;
  StateIndex<long> index_;
};

// Which estimators a benchmark ticks: "proposed", "lowlag", "gm:<Hz>", "base"; "stage": the
// low-lag estimator's two GaitNoiseCanceller blocks alone on the recorded raw estimates; and
// "model": the observers' model evaluated in the tick at the base state estimate
// (RobotModelBlock, as the walk does) instead of the ring's.
std::unique_ptr<Diagram> BuildEstimators(const std::vector<std::string>& which, const RobotModel& prototype,
                                         const ModelRing& ring) {
  DiagramBuilder b("estimators");
  b.SetBaseStep(kDt);
  auto& in = b.Add<InputsReplay>("replay", Recorded(), ring);
  OutputPort<ModelView> model = in.model();
  for (const std::string& w : which) {
    if (w == "base") {
      auto& base = b.Add<BaseStateEstimator>("base_state_estimator", prototype);
      b.Connect(in.imu(), base.imu());
      b.Connect(in.joints(), base.joints());
      b.Connect(in.gait(), base.gait());
      if (std::find(which.begin(), which.end(), "model") != which.end()) {
        auto& rm = b.Add<RobotModelBlock>("observer_model", prototype, kDt);
        b.Connect(base.state(), rm.state());
        model = rm.model();
      }
    }
  }
  for (const std::string& w : which) {
    if (w == "stage") {
      const LowLagStageConfigs stage = LowLagStage(LowLagEstimatorConfig{});
      auto& force = b.Add<GaitNoiseCanceller>("canceller_force", stage.force);
      auto& torque = b.Add<GaitNoiseCanceller>("canceller_torque", stage.torque);
      b.Connect(in.f_raw(), force.u());
      b.Connect(in.tau_raw(), torque.u());
      b.Connect(in.gait(), force.gait());
      b.Connect(in.gait(), torque.gait());
    }
  }
  for (const std::string& w : which) {
    if (w == "base" || w == "model" || w == "stage") continue;
    std::unique_ptr<Diagram> est;
    if (w == "proposed") {
      est = BuildDisturbanceEstimator();  // moving average on
    } else if (w == "lowlag") {
      est = BuildLowLagEstimator();
    } else {
      BaselineEstimatorConfig c;
      c.observer.cutoff_hz = std::stod(w.substr(3));
      std::string name = "gm" + w.substr(3);
      std::replace(name.begin(), name.end(), '.', '_');
      est = BuildBaselineEstimator(c, name);
    }
    auto& e = b.Add(std::move(est));
    b.Connect(model, e.GetInput<ModelView>("model"));
    b.Connect(in.tau(), e.GetInput<Vector6>("tau"));
    b.Connect(in.gait(), e.GetInput<GaitState>("gait"));
    if (w == "proposed" || w == "lowlag") b.Connect(in.imu(), e.GetInput<ImuSample>("imu"));
  }
  return b.Build();
}

double Percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  return v[static_cast<size_t>(p * (v.size() - 1))];
}

void TimeTicks(benchmark::State& state, const std::vector<std::string>& which) {
  const std::vector<Inputs>& rec = Recorded();
  const RobotModel prototype(UrdfModel::BraverUrdfPath());
  ModelRing ring(prototype);
  const std::unique_ptr<Diagram> diagram = BuildEstimators(which, prototype, ring);
  Simulator sim(*diagram);
  long k = 0;
  ring.Set(0, rec[0].state);
  sim.Initialize();
  auto tick = [&] {
    ring.Set(k + 1, rec[static_cast<size_t>(k + 1) % rec.size()].state);
    const auto a = std::chrono::steady_clock::now();
    sim.AdvanceTo((k + 1) * kDt);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - a).count();
    ++k;
    return s;
  };
  for (int i = 0; i < 250; ++i) tick();  // warm-up: 0.5 s
  std::vector<double> us;
  us.reserve(1 << 20);
  for (auto _ : state) {
    const double s = tick();
    state.SetIterationTime(s);
    us.push_back(1e6 * s);
  }
  state.counters["median_us"] = Percentile(us, 0.5);
  state.counters["p99_us"] = Percentile(us, 0.99);
}

void BM_AllEstimators(benchmark::State& s) { TimeTicks(s, {"proposed", "gm:10", "base"}); }
void BM_PaperObservers(benchmark::State& s) {
  TimeTicks(s, {"proposed", "gm:100", "gm:10", "gm:5", "gm:1", "gm:0.1", "base"});
}
void BM_Proposed(benchmark::State& s) { TimeTicks(s, {"proposed"}); }
void BM_Baseline(benchmark::State& s) { TimeTicks(s, {"gm:10"}); }
void BM_BaseState(benchmark::State& s) { TimeTicks(s, {"base"}); }
void BM_LowLag(benchmark::State& s) { TimeTicks(s, {"lowlag"}); }
void BM_LowLagStage(benchmark::State& s) { TimeTicks(s, {"stage"}); }
void BM_ReplayOnly(benchmark::State& s) { TimeTicks(s, {}); }
void BM_AllEstimatorsWithModel(benchmark::State& s) { TimeTicks(s, {"base", "model", "proposed", "gm:10"}); }

}  // namespace
}  // namespace braver

// 2500 ticks timed per run, after 250 of warm-up (the 5 s recording wraps around once).
BENCHMARK(braver::BM_AllEstimators)->Iterations(2500)->UseManualTime()->Unit(benchmark::kMicrosecond);
BENCHMARK(braver::BM_PaperObservers)->Iterations(2500)->UseManualTime()->Unit(benchmark::kMicrosecond);
BENCHMARK(braver::BM_Proposed)->Iterations(2500)->UseManualTime()->Unit(benchmark::kMicrosecond);
BENCHMARK(braver::BM_Baseline)->Iterations(2500)->UseManualTime()->Unit(benchmark::kMicrosecond);
BENCHMARK(braver::BM_BaseState)->Iterations(2500)->UseManualTime()->Unit(benchmark::kMicrosecond);
BENCHMARK(braver::BM_LowLag)->Iterations(2500)->UseManualTime()->Unit(benchmark::kMicrosecond);
BENCHMARK(braver::BM_LowLagStage)->Iterations(2500)->UseManualTime()->Unit(benchmark::kMicrosecond);
BENCHMARK(braver::BM_ReplayOnly)->Iterations(2500)->UseManualTime()->Unit(benchmark::kMicrosecond);
BENCHMARK(braver::BM_AllEstimatorsWithModel)->Iterations(2500)->UseManualTime()->Unit(benchmark::kMicrosecond);
BENCHMARK_MAIN();
