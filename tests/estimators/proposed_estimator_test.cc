// The nested estimator diagrams (BuildDisturbanceEstimator, BuildBaselineEstimator): the
// proposed estimator with and without the moving average (eq. 18) on the plant in flight under
// a known wrench, the GM baseline on the same run, the blocks visible in the graph.
#include "systems/estimators/proposed_estimator.h"

#include <gtest/gtest.h>

#include <deque>
#include <tuple>

#include "systems/framework/diagram_builder.h"
#include "systems/framework/graphviz.h"
#include "systems/framework/simulator.h"
#include "systems/primitives/moving_average.h"
#include "systems/framework/input_error.h"
#include "tests/estimators/estimator_diagram_rig.h"

namespace braver {
namespace {

using namespace test;

V6 ConstantWrench(double) {
  V6 w;
  w << 3.0, -8.0, 5.0, 0.5, -0.3, 0.2;
  return w;
}

DisturbanceEstimatorConfig ExactImuConfig() {
  DisturbanceEstimatorConfig c;
  c.kf.gyro_noise = 1e-4;
  c.kf.attitude_noise = 1e-5;
  return c;
}

TEST(ProposedEstimatorTest, MovingAverageOfTheEstimateOnTheFlyingPlant) {
  Rig r = MakeRig(BuildDisturbanceEstimator(ExactImuConfig()), ConstantWrench);
  Simulator sim(*r.diagram);
  sim.Initialize();
  const auto f_ext = r.est->GetOutput<V3>("f_ext");
  const auto f_raw = r.est->GetOutput<V3>("f_ext_raw");
  const auto t_ext = r.est->GetOutput<V3>("tau_ext");
  const auto t_raw = r.est->GetOutput<V3>("tau_ext_raw");
  const auto wrench = r.est->GetOutput<V6>("wrench");
  std::deque<V6> window;  // eq. 18 applied to the truth
  std::vector<V3> raw_f, raw_t, maf_f, maf_t;
  for (long k = 1; k <= 500; ++k) {
    sim.AdvanceTo(k * kDt);
    const V6 truth = sim.context().Get(r.plant->external_wrench());
    window.push_back(truth);
    if (window.size() > 200) window.pop_front();
    V6 mean = V6::Zero();
    for (const V6& w : window) mean += w / static_cast<double>(window.size());
    if (k * kDt < 0.05) continue;
    raw_f.push_back(sim.context().Get(f_raw) - truth.head<3>());
    raw_t.push_back(sim.context().Get(t_raw) - truth.tail<3>());
    if (k >= 250) {  // the window holds samples of the estimate after its start-up only
      maf_f.push_back(sim.context().Get(f_ext) - mean.head<3>());
      maf_t.push_back(sim.context().Get(t_ext) - mean.tail<3>());
    }
    const V6 w = sim.context().Get(wrench);
    EXPECT_EQ(w.head<3>(), sim.context().Get(f_ext));
    EXPECT_EQ(w.tail<3>(), sim.context().Get(t_ext));
  }
  Report("diagram in flight: RMSE of f_ext before the moving average (N)", Rms(raw_f));
  Report("diagram in flight: RMSE of tau_ext before the moving average (N m)", Rms(raw_t));
  Report("diagram in flight: RMSE of f_ext against eq. 18 of the truth (N)", Rms(maf_f));
  Report("diagram in flight: RMSE of tau_ext against eq. 18 of the truth (N m)", Rms(maf_t));
  EXPECT_LT(Rms(raw_f), 0.1);
  EXPECT_LT(Rms(raw_t), 0.02);
  EXPECT_LT(Rms(maf_f), 0.05);
  EXPECT_LT(Rms(maf_t), 0.01);
  EXPECT_LT((sim.context().Get(f_ext) - V3(3.0, -8.0, 5.0)).norm(), 0.05);
}

TEST(ProposedEstimatorTest, MovingAverageSwitchedOffPassesTheEstimateThrough) {
  DisturbanceEstimatorConfig c = ExactImuConfig();
  c.moving_average = false;
  Rig r = MakeRig(BuildDisturbanceEstimator(c), ConstantWrench);
  Simulator sim(*r.diagram);
  for (long k = 1; k <= 50; ++k) {
    sim.AdvanceTo(k * kDt);
    EXPECT_EQ(sim.context().Get(r.est->GetOutput<V3>("f_ext")), sim.context().Get(r.est->GetOutput<V3>("f_ext_raw")));
    EXPECT_EQ(sim.context().Get(r.est->GetOutput<V3>("tau_ext")), sim.context().Get(r.est->GetOutput<V3>("tau_ext_raw")));
  }
}

TEST(ProposedEstimatorTest, BaselineDiagramConvergesOnTheSameRun) {
  BaselineEstimatorConfig c;
  c.observer.cutoff_hz = 10.0;
  Rig r = MakeRig(BuildBaselineEstimator(c), ConstantWrench, /*imu_input=*/false);
  Simulator sim(*r.diagram);
  sim.AdvanceTo(0.5);
  const V6 truth = sim.context().Get(r.plant->external_wrench());
  const V6 w = sim.context().Get(r.est->GetOutput<V6>("wrench"));
  Report("baseline (GM, 10 Hz) after 0.5 s: wrench error (N, N m)", (w - truth).norm());
  EXPECT_LT((w - truth).norm(), 0.05);  // the torque about the CoM turns with the torso: a small lag
  EXPECT_TRUE(sim.context().Get(r.est->GetOutput<EstimatorHealth>("observer_health")).valid);
}

TEST(ProposedEstimatorTest, TheBlocksOfThePaperAreVisibleInTheGraph) {
  auto d = BuildDisturbanceEstimator();
  const std::string dot = ToDot(*d);
  for (const char* name : {"interaction_forces", "angular_acceleration_kf", "com_force", "com_torque",
                           "moving_average_force", "moving_average_torque", "InteractionForceEstimator",
                           "AngularAccelerationKf", "ComForceEstimator", "ComTorqueEstimator", "MovingAverage"})
    EXPECT_NE(dot.find(name), std::string::npos) << name;
  EXPECT_EQ(d->num_inputs(), 4);
  for (const char* port : {"f_ext", "tau_ext", "wrench", "forces", "omega_dot", "forces_health", "kf_health"})
    EXPECT_GE(d->FindOutput(port), 0) << port;
  auto base = BuildBaselineEstimator();
  EXPECT_NE(ToDot(*base).find("MomentumObserver"), std::string::npos);
}

// The message of the InputError f() throws ("" if none).
template <class F>
std::string ErrorOf(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// Eq. 18's rule N dt = k T: the window follows the gait cycle it is given.
TEST(ProposedEstimatorTest, MovingAverageWindowFollowsTheGaitCycle) {
  DisturbanceEstimatorConfig c;
  for (const auto& [cycle, cycles, n] : {std::tuple{0.4, 1, 200}, {0.36, 1, 180}, {0.44, 1, 220}, {0.4, 2, 400}}) {
    c.gait_cycle_s = cycle;
    c.window_cycles = cycles;
    EXPECT_EQ(MovingAverageWindow(c), n) << cycle;
    const auto d = BuildDisturbanceEstimator(c);
    const auto* maf = dynamic_cast<const MovingAverage<3>*>(d->FindChild("moving_average_torque"));
    ASSERT_NE(maf, nullptr);
    EXPECT_EQ(maf->window(), n) << cycle;
  }
  c.window_cycles = 1;
  c.gait_cycle_s = 0.401;  // 200.5 samples
  const std::string e = ErrorOf([&] { MovingAverageWindow(c); });
  for (const char* part : {"gait.cycle_s", "0.401", "N dt = k T"}) EXPECT_NE(e.find(part), std::string::npos) << e;
  EXPECT_NE(ErrorOf([&] { BuildDisturbanceEstimator(c); }).find("gait.cycle_s"), std::string::npos);
  c.moving_average = false;  // no window, no constraint
  EXPECT_NO_THROW(BuildDisturbanceEstimator(c));
  c.gait_cycle_s = 0.4;
  c.window_cycles = 0;
  c.moving_average = true;
  EXPECT_NE(ErrorOf([&] { MovingAverageWindow(c); }).find("k = 0"), std::string::npos);
}

}  // namespace
}  // namespace braver
