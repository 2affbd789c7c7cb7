// The nested estimator diagrams (BuildDisturbanceEstimator, BuildBaselineEstimator): the
// proposed estimator with and without the moving average (eq. 18) on the plant in flight under
// a known wrench, the GM baseline on the same run, the blocks visible in the graph.
#include "systems/estimators/proposed_estimator.h"

#include <gtest/gtest.h>

#include <deque>

#include "plants/braver_plant.h"
#include "systems/framework/diagram_builder.h"
#include "systems/framework/graphviz.h"
#include "systems/framework/simulator.h"
#include "tests/estimators/estimator_test_util.h"

namespace braver {
namespace {

using namespace test;

struct Rig {
  std::unique_ptr<Diagram> diagram;
  std::unique_ptr<RobotModel> model;
  const BraverPlant* plant = nullptr;
  const Diagram* est = nullptr;
};

// Plant in flight, joints held, wrench w(t) at the torso CoM, exact IMU, an estimator diagram.
Rig MakeRig(std::unique_ptr<Diagram> estimator, std::function<V6(double)> wrench, bool imu_input = true) {
  Rig r;
  PlantConfig pc;
  pc.contact.enabled = false;
  pc.initial_torso_height = 5.0;
  pc.initial_joint_positions = NominalStance();
  DiagramBuilder b("flight");
  b.SetBaseStep(0.5e-3);
  auto& plant = b.Add<BraverPlant>("plant", pc, kDt);
  r.model = std::make_unique<RobotModel>(plant.model());
  auto& model = b.Add<ModelBlock>("model", *r.model);
  auto& pd = b.Add<JointPd>("pd", NominalStance(), 100.0, 0.5);
  auto& w = b.Add<FunctionSource<V6>>("wrench", std::move(wrench));
  auto& imu = b.Add<ExactImu>("imu");
  auto& gait = b.Add<FunctionSource<GaitState>>("gait", [](double) { return Flying(); });
  auto& est = b.Add(std::move(estimator));
  b.Connect(plant.state(), model.state());
  b.Connect(plant.state(), pd.state());
  b.Connect(pd.tau(), plant.tau());
  b.Connect(w.y(), plant.wrench());
  b.Connect(plant.torso(), imu.torso());
  b.Connect(model.model(), est.GetInput<ModelView>("model"));
  b.Connect(pd.tau(), est.GetInput<V6>("tau"));
  b.Connect(gait.y(), est.GetInput<GaitState>("gait"));
  if (imu_input) b.Connect(imu.imu(), est.GetInput<ImuReading>("imu"));
  r.plant = &plant;
  r.est = &est;
  r.diagram = b.Build();
  return r;
}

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

}  // namespace
}  // namespace braver
