// Ticking every estimator block (the proposed estimator diagram, the GM baseline, the low-lag
// estimator, the base state estimator) allocates nothing on the heap: malloc and its relatives
// (so operator new and Eigen too) are counted around AdvanceTo (tests/allocation_counter.h).
// Also prints the cost of one 500 Hz tick of the estimators.
#include <gtest/gtest.h>

#include "tests/allocation_counter.h"

#include <chrono>
#include <cstdlib>
#include <new>

#include "systems/estimators/base_state_estimator.h"
#include "systems/estimators/mahony_filter.h"
#include "systems/estimators/low_lag_estimator.h"
#include "systems/estimators/proposed_estimator.h"
#include "systems/framework/diagram_builder.h"
#include "systems/framework/simulator.h"
#include "tests/estimators/estimator_test_util.h"


namespace braver {
namespace {

using namespace test;

// A walking-like motion: joints oscillating, the torso rocking, legs alternating stance.
RobotState Motion(double t) {
  RobotState x;
  const double w = 2.0 * M_PI * 2.5;
  x.q.head<3>() = V3(0.05 * t, 0.01 * std::sin(w * t), 0.4 + 0.01 * std::sin(2 * w * t));
  const Eigen::Quaterniond q(Eigen::AngleAxisd(0.05 * std::sin(w * t), V3::UnitX()));
  x.q[3] = q.w();
  x.q[4] = q.x();
  x.q[5] = q.y();
  x.q[6] = q.z();
  V6 amp;
  amp << 0.05, 0.3, 0.4, -0.05, 0.3, 0.4;
  x.q.tail<6>() = NominalStance() + amp * std::sin(w * t);
  x.v.head<3>() = V3(0.05 * w * std::cos(w * t), 0, 0);
  x.v.segment<3>(3) = V3(0.05, 0.01 * w * std::cos(w * t), 0.02 * w * std::cos(2 * w * t));
  x.v.tail<6>() = amp * w * std::cos(w * t);
  return x;
}

GaitState Gait(double t) {
  GaitState g;
  g.walking = true;
  for (int i = 0; i < 2; ++i) {
    double p = t / 0.4 + 0.5 * i;
    p -= std::floor(p);
    g.phase[i] = p;
    g.stance[i] = p < 0.55;
    g.stance_progress[i] = g.stance[i] ? p / 0.55 : 1.0;
  }
  return g;
}

TEST(Estimators, TicksAllocateNothing) {
  test::ExpectCounterSeesEveryAllocator();  // the counter sees malloc & co., new and Eigen
  RobotModel model(UrdfModel::FromFile(UrdfModel::BraverUrdfPath()));
  DiagramBuilder b("all");
  auto& state = b.Add<FunctionSource<RobotState>>("state", Motion);
  auto& mb = b.Add<ModelBlock>("model", model);
  auto& tau = b.Add<FunctionSource<V6>>("tau", [](double t) { return V6::Constant(5.0 * std::sin(10.0 * t)); });
  auto& gait = b.Add<FunctionSource<GaitState>>("gait", Gait);
  auto& imu = b.Add<FunctionSource<ImuReading>>("imu", [](double t) {
    const RobotState x = Motion(t);
    ImuReading s;
    s.rotation = Eigen::Quaterniond(x.q[3], x.q[4], x.q[5], x.q[6]).toRotationMatrix();
    s.angular_rate = s.rotation.transpose() * x.v.head<3>();
    s.specific_force = s.rotation.transpose() * V3(0.1, 0.0, kG);
    return s;
  });
  auto& joints = b.Add<FunctionSource<JointReading>>("joints", [](double t) {
    const RobotState x = Motion(t);
    JointReading j;
    j.q = x.q.tail<6>();
    j.qd = x.v.tail<6>();
    return j;
  });
  auto& est = b.Add(BuildDisturbanceEstimator());
  auto& gm = b.Add(BuildBaselineEstimator());
  auto& low = b.Add(BuildLowLagEstimator());  // its gait noise cancellers learn from 0.4 s on
  auto& base = b.Add<BaseStateEstimator>("base", model);
  auto& mahony = b.Add<MahonyFilter>("mahony");  // its gait-cycle ring buffers are sized once, at construction
  b.Connect(state.y(), mb.state());
  for (System* d : {static_cast<System*>(&est), static_cast<System*>(&gm), static_cast<System*>(&low)}) {
    b.Connect(mb.model(), d->GetInput<ModelView>("model"));
    b.Connect(tau.y(), d->GetInput<V6>("tau"));
    b.Connect(gait.y(), d->GetInput<GaitState>("gait"));
  }
  b.Connect(imu.y(), est.GetInput<ImuReading>("imu"));
  b.Connect(imu.y(), low.GetInput<ImuReading>("imu"));
  b.Connect(imu.y(), base.imu());
  b.Connect(joints.y(), base.joints());
  b.Connect(gait.y(), base.gait());
  b.Connect(imu.y(), mahony.imu_in());
  b.Connect(base.state(), mahony.state_in());
  auto diagram = b.Build();
  Simulator sim(*diagram);
  sim.Initialize();
  sim.AdvanceTo(0.01);
  const long before = test::AllocationCount();
  const auto t0 = std::chrono::steady_clock::now();
  sim.AdvanceTo(2.01);  // 1000 samples of every block
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(test::AllocationCount() - before, 0);
  EXPECT_TRUE(sim.context().Get(est.GetOutput<V6>("wrench")).allFinite());
  EXPECT_TRUE(sim.context().Get(low.GetOutput<V6>("wrench")).allFinite());
  EXPECT_TRUE(sim.context().Get(base.state()).q.allFinite());
  EXPECT_TRUE(sim.context().Get(mahony.imu()).rotation.allFinite());
  std::printf("[ measured ] one 2 ms tick of sources, model, proposed estimator, baseline, low-lag estimator and "
              "base state estimator and attitude filter: %.1f us\n", wall / 1000.0 * 1e6);
}

}  // namespace
}  // namespace braver
