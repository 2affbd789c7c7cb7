// BaseStateEstimator: torso position and velocity from the IMU and leg odometry against the
// plant's truth: standing and bobbing on the vertical gantry (exact and noisy IMU), standing on
// one leg while the other swings, the free-floating robot tipping over on its feet; orientation
// and rates passed through; NaN readings.
#include "systems/estimators/base_state_estimator.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "plants/braver_plant.h"
#include "systems/framework/diagram_builder.h"
#include "systems/framework/simulator.h"
#include "tests/estimators/estimator_test_util.h"

namespace braver {
namespace {

using namespace test;

struct Rig {
  std::unique_ptr<Diagram> diagram;
  std::unique_ptr<RobotModel> model;
  const BraverPlant* plant = nullptr;
  const BaseStateEstimator* est = nullptr;
};

Rig MakeRig(const PlantConfig& pc, std::function<V6(double)> target, std::function<GaitState(double)> gait,
            double gyro_noise = 0.0, double accel_noise = 0.0, const BaseStateEstimatorConfig& config = {}) {
  Rig r;
  DiagramBuilder b("base");
  b.SetBaseStep(0.5e-3);
  auto& plant = b.Add<BraverPlant>("plant", pc, kDt);
  r.model = std::make_unique<RobotModel>(plant.model());
  auto& pd = b.Add<JointPd>("pd", std::move(target), 100.0, 0.5);
  auto& imu = b.Add<ExactImu>("imu", gyro_noise, accel_noise, 5);
  auto& enc = b.Add<Encoders>("encoders");
  auto& g = b.Add<FunctionSource<GaitState>>("gait", std::move(gait));
  auto& est = b.Add<BaseStateEstimator>("base", *r.model, config);
  b.Connect(plant.state(), pd.state());
  b.Connect(pd.tau(), plant.tau());
  b.Connect(plant.torso(), imu.torso());
  b.Connect(plant.state(), enc.state());
  b.Connect(imu.imu(), est.imu());
  b.Connect(enc.joints(), est.joints());
  b.Connect(g.y(), est.gait());
  r.plant = &plant;
  r.est = &est;
  r.diagram = b.Build();
  return r;
}

struct Errors {
  std::vector<V3> position, velocity;
  double max_rotation_error = 0.0, max_rate_error = 0.0;
  double z_range = 0.0;
};

Errors RunRig(Rig& r, double t_end, double t_from = 0.0) {
  Simulator sim(*r.diagram);
  sim.Initialize();
  Errors e;
  double z_min = 1e9, z_max = -1e9;
  const long n = std::lround(t_end / kDt);
  for (long k = 1; k <= n; ++k) {
    sim.AdvanceTo(k * kDt);
    if (k * kDt < t_from) continue;
    const RobotState truth = sim.context().Get(r.plant->state());
    const RobotState est = sim.context().Get(r.est->state());
    EXPECT_TRUE(est.q.allFinite() && est.v.allFinite());
    e.position.push_back(est.q.head<3>() - truth.q.head<3>());
    e.velocity.push_back(est.v.segment<3>(3) - truth.v.segment<3>(3));
    const Eigen::Quaterniond qe(est.q[3], est.q[4], est.q[5], est.q[6]);
    const Eigen::Quaterniond qt(truth.q[3], truth.q[4], truth.q[5], truth.q[6]);
    e.max_rotation_error = std::max(e.max_rotation_error, qe.angularDistance(qt));
    e.max_rate_error = std::max(e.max_rate_error, (est.v.head<3>() - truth.v.head<3>()).norm());
    e.max_rate_error = std::max(e.max_rate_error, (est.v.tail<6>() - truth.v.tail<6>()).norm());
    z_min = std::min(z_min, truth.q[2]);
    z_max = std::max(z_max, truth.q[2]);
  }
  e.z_range = z_max - z_min;
  return e;
}

PlantConfig GantryConfig() {
  PlantConfig pc;
  pc.gantry = Gantry::kVerticalOnly;
  pc.initial_joint_positions = NominalStance();
  return pc;
}

V6 Bobbing(double t) {
  V6 amp;
  amp << 0.0, -0.15, 0.3, 0.0, -0.15, 0.3;
  return NominalStance() + amp * std::sin(2.0 * M_PI * 1.5 * t);
}

TEST(BaseStateEstimatorTest, TracksTheTorsoBobbingOnTheGantry) {
  Rig r = MakeRig(GantryConfig(), Bobbing, [](double) { return Standing(); });
  const Errors e = RunRig(r, 3.0);
  Report("bobbing, exact IMU: true height range (m)", e.z_range);
  Report("bobbing, exact IMU: RMSE of the torso position (m)", Rms(e.position));
  Report("bobbing, exact IMU: RMSE of the torso velocity (m/s)", Rms(e.velocity));
  EXPECT_GT(e.z_range, 0.03);
  EXPECT_LT(Rms(e.position), 0.003);
  EXPECT_LT(Rms(e.velocity), 0.02);
  EXPECT_LT(e.max_rotation_error, 1e-9);  // orientation and rates are the IMU's and encoders'
  EXPECT_LT(e.max_rate_error, 1e-9);
}

TEST(BaseStateEstimatorTest, TracksWithANoisyImu) {
  Rig r = MakeRig(GantryConfig(), Bobbing, [](double) { return Standing(); }, 0.01, 0.1);
  const Errors e = RunRig(r, 3.0);
  Report("bobbing, IMU noise 0.01 rad/s, 0.1 m/s^2: RMSE of the torso position (m)", Rms(e.position));
  Report("bobbing, IMU noise 0.01 rad/s, 0.1 m/s^2: RMSE of the torso velocity (m/s)", Rms(e.velocity));
  EXPECT_LT(Rms(e.position), 0.004);
  EXPECT_LT(Rms(e.velocity), 0.03);
}

// Standing on the left leg (the gantry holds the orientation) while the right foot lifts and
// comes down again; the gait says the right leg swings during the lift.
TEST(BaseStateEstimatorTest, IgnoresTheSwingingFoot) {
  auto target = [](double t) {
    V6 q = NominalStance();
    if (t > 0.5 && t < 1.3) {
      const double s = std::sin(M_PI * (t - 0.5) / 0.8);  // 0 -> 1 -> 0
      q[4] -= 0.4 * s;
      q[5] += 0.8 * s;
    }
    return q;
  };
  auto gait = [](double t) {
    GaitState g = Standing();
    g.walking = true;
    if (t > 0.5 && t < 1.3) {
      g.stance[1] = false;
      g.stance_progress[1] = 1.0;
      g.swing_progress[1] = (t - 0.5) / 0.8;
    }
    return g;
  };
  Rig r = MakeRig(GantryConfig(), target, gait);
  Simulator check(*r.diagram);
  check.AdvanceTo(0.9);
  const double lift = check.context().Get(r.plant->plant_state()).state->contact_points[1].z();
  Report("one leg: right foot height at mid-swing (m)", lift);
  EXPECT_GT(lift, 0.03);
  const Errors e = RunRig(r, 2.0);
  Report("one leg: RMSE of the torso position (m)", Rms(e.position));
  Report("one leg: RMSE of the torso velocity (m/s)", Rms(e.velocity));
  EXPECT_LT(Rms(e.position), 0.003);
  EXPECT_LT(Rms(e.velocity), 0.03);
}

// Free-floating: the robot under a joint PD cannot balance on its two point feet and tips over
// about them; until the torso is low the feet stay on the ground.
TEST(BaseStateEstimatorTest, TracksTheRobotTippingOverOnItsFeet) {
  PlantConfig pc;
  pc.initial_joint_positions = NominalStance();
  Rig r = MakeRig(pc, [](double) { return NominalStance(); }, [](double) { return Standing(); });
  Simulator sim(*r.diagram);
  double t_end = 0.0, tilt = 0.0, speed = 0.0;
  for (long k = 1; k <= 1000; ++k) {  // until the torso has tipped by 0.5 rad or 2 s
    sim.AdvanceTo(k * kDt);
    const RobotState x = sim.context().Get(r.plant->state());
    tilt = 2.0 * std::acos(std::min(1.0, std::abs(x.q[3])));
    speed = std::max(speed, x.v.segment<3>(3).norm());
    t_end = k * kDt;
    if (tilt > 0.5) break;
  }
  Report("tipping over: time to 0.5 rad of tilt (s)", t_end);
  Report("tipping over: largest torso speed (m/s)", speed);
  const Errors e = RunRig(r, t_end);
  Report("tipping over: RMSE of the torso position (m)", Rms(e.position));
  Report("tipping over: RMSE of the torso velocity (m/s)", Rms(e.velocity));
  EXPECT_GT(speed, 0.2);
  EXPECT_LT(Rms(e.position), 0.01);
  EXPECT_LT(Rms(e.velocity), 0.05);
}

TEST(BaseStateEstimatorTest, NonFiniteReadingsHoldTheOutputAndRaiseTheFlag) {
  RobotModel model(UrdfModel::FromFile(UrdfModel::BraverUrdfPath()));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  DiagramBuilder b("open");
  auto& imu = b.Add<FunctionSource<ImuReading>>("imu", [](double) {
    ImuReading r;  // at rest, level: the accelerometer reads +g
    r.specific_force << 0.0, 0.0, 9.81;
    return r;
  });
  auto& joints = b.Add<FunctionSource<JointReading>>("joints", [nan](double t) {
    JointReading j;
    j.q = NominalStance();
    if (t > 0.1 - 1e-9 && t < 0.105) j.qd[3] = nan;
    return j;
  });
  auto& gait = b.Add<FunctionSource<GaitState>>("gait", [](double) { return Standing(); });
  auto& est = b.Add<BaseStateEstimator>("base", model);
  b.Connect(imu.y(), est.imu());
  b.Connect(joints.y(), est.joints());
  b.Connect(gait.y(), est.gait());
  auto d = b.Build();
  Simulator sim(*d);
  sim.Initialize();
  const RobotState first = sim.context().Get(est.state());
  for (long k = 1; k <= 100; ++k) {
    sim.AdvanceTo(k * kDt);
    const RobotState x = sim.context().Get(est.state());
    ASSERT_TRUE(x.q.allFinite() && x.v.allFinite()) << "k = " << k;
    EXPECT_LT((x.q - first.q).norm(), 1e-6) << "k = " << k;  // standing still: stays put
    const double t = k * kDt;
    EXPECT_EQ(sim.context().Get(est.health()).valid, !(t > 0.1 - 1e-9 && t < 0.105));
  }
  EXPECT_EQ(sim.context().Get(est.health()).bad_samples, 3);
  // The initial height puts the lower foot sphere on the ground.
  RobotModel m(model.urdf());
  m.Update(first.q, first.v);
  EXPECT_NEAR(std::min(m.foot_position(0).z(), m.foot_position(1).z()), m.urdf().feet()[0].radius, 1e-9);
}

TEST(BaseStateEstimatorTest, BadParametersAreErrors) {
  RobotModel model(UrdfModel::FromFile(UrdfModel::BraverUrdfPath()));
  BaseStateEstimatorConfig c;
  c.trust_window = 0.7;
  EXPECT_THROW(BaseStateEstimator("x", model, c), InputError);
  c = {};
  c.accel_noise = -1.0;
  EXPECT_THROW(BaseStateEstimator("x", model, c), InputError);
}

}  // namespace
}  // namespace braver
