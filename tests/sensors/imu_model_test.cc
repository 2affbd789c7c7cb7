// ImuModel: closed-form readings, noise statistics and seeds, parameter errors, the registry,
// and the real plant dropped on the ground (free fall, then standing).
#include "systems/sensors/imu_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include <Eigen/Geometry>

#include "plants/braver_plant.h"
#include "plants/simbody_plant.h"
#include "systems/framework/block_registry.h"
#include "systems/framework/diagram_builder.h"
#include "systems/framework/simulator.h"
#include "systems/sensors/register_sensor_blocks.h"
#include "tests/block_test_util.h"

namespace braver {
namespace {

using test::ExpectInputError;
using test::Report;
using Harness = test::Harness<TorsoMotion, ImuSample>;

ImuSample ReadOnce(const ImuConfig& c, const TorsoMotion& m) {
  ImuModel imu("imu", c);
  Harness h(imu);
  return h.Step(m);
}

TEST(ImuModel, AtRestAndLevelReadsPlusGAndNoRate) {
  const ImuSample s = ReadOnce({}, TorsoMotion{});
  EXPECT_LT((s.specific_force - Eigen::Vector3d(0, 0, 9.81)).norm(), 1e-12);
  EXPECT_LT(s.angular_rate.norm(), 1e-12);
  EXPECT_TRUE(s.rotation.isIdentity(0.0));
}

// Rolled by +90 degrees about world x: the torso's y axis points up (world +z) and its z axis
// along world -y. With a = (1, 2, 3) m/s^2 and omega = (0.1, 0.2, 0.3) rad/s (world):
//   f = (x_t . (a - g), y_t . (a - g), z_t . (a - g)) = (1, 3 + 9.81, -2)
//   w = (x_t . omega, y_t . omega, z_t . omega) = (0.1, 0.3, -0.2)
TEST(ImuModel, RolledRotatingAcceleratingTorsoHasClosedFormReadings) {
  TorsoMotion m;
  m.rotation = Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  m.position = Eigen::Vector3d(5, -3, 0.4);  // the position does not matter
  m.angular_velocity = Eigen::Vector3d(0.1, 0.2, 0.3);
  m.linear_acceleration = Eigen::Vector3d(1, 2, 3);
  m.angular_acceleration = Eigen::Vector3d(7, 8, 9);  // nor does the angular acceleration (IMU at the origin)
  const ImuSample s = ReadOnce({}, m);
  EXPECT_LT((s.specific_force - Eigen::Vector3d(1, 3 + 9.81, -2)).norm(), 1e-12) << s.specific_force.transpose();
  EXPECT_LT((s.angular_rate - Eigen::Vector3d(0.1, 0.3, -0.2)).norm(), 1e-12) << s.angular_rate.transpose();
  EXPECT_TRUE(s.rotation.isApprox(m.rotation, 0.0));
}

// R = Rz(90 deg) Ry(90 deg); its columns (the torso axes in world), worked out by hand:
//   x_t = Rz (0, 0, -1) = (0, 0, -1),  y_t = Rz (0, 1, 0) = (-1, 0, 0),  z_t = Rz (1, 0, 0) = (0, 1, 0).
// With a - g = (0.3, -0.7, 4) and omega = (-0.5, 1.5, 2): f = (-4, -0.3, -0.7), w = (-2, 0.5, 1.5).
TEST(ImuModel, YawPitchRotationClosedForm) {
  TorsoMotion m;
  m.rotation = (Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitY()))
                   .toRotationMatrix();
  m.angular_velocity = Eigen::Vector3d(-0.5, 1.5, 2.0);
  m.linear_acceleration = Eigen::Vector3d(0.3, -0.7, -9.81 + 4.0);  // a - g = (0.3, -0.7, 4)
  const ImuSample s = ReadOnce({}, m);
  EXPECT_LT((s.specific_force - Eigen::Vector3d(-4.0, -0.3, -0.7)).norm(), 1e-12) << s.specific_force.transpose();
  EXPECT_LT((s.angular_rate - Eigen::Vector3d(-2.0, 0.5, 1.5)).norm(), 1e-12) << s.angular_rate.transpose();
}

TEST(ImuModel, FreeFallReadsZeroSpecificForce) {
  TorsoMotion m;
  m.rotation = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  m.linear_acceleration = Eigen::Vector3d(0, 0, -9.81);
  EXPECT_LT(ReadOnce({}, m).specific_force.norm(), 1e-12);
}

TEST(ImuModel, ConstantBiasIsAddedInTheImuFrame) {
  ImuConfig c;
  c.gyro_bias = Eigen::Vector3d(0.01, -0.02, 0.03);
  c.accel_bias = Eigen::Vector3d(-0.1, 0.2, 0.3);
  TorsoMotion m;
  m.rotation = Eigen::AngleAxisd(1.1, Eigen::Vector3d(0, 1, 1).normalized()).toRotationMatrix();
  m.angular_velocity = Eigen::Vector3d(1, 2, 3);
  ImuModel imu("imu", c);
  Harness h(imu);
  for (int k = 0; k < 10; ++k) {
    const ImuSample s = h.Step(m);
    EXPECT_LT((s.angular_rate - (m.rotation.transpose() * m.angular_velocity + c.gyro_bias)).norm(), 1e-12);
    EXPECT_LT((s.specific_force - (m.rotation.transpose() * Eigen::Vector3d(0, 0, 9.81) + c.accel_bias)).norm(), 1e-12);
  }
}

TEST(ImuModel, GravityIsAParameter) {
  ImuConfig c;
  c.gravity = 1.62;
  EXPECT_LT((ReadOnce(c, {}).specific_force - Eigen::Vector3d(0, 0, 1.62)).norm(), 1e-15);
}

// 1e5 samples: the mean is the bias within 5 standard errors, the standard deviation is within
// 2 % (its standard error is 1/sqrt(2N) = 0.22 %), axes and successive samples are uncorrelated.
TEST(ImuModel, NoiseHasTheRequestedStatistics) {
  ImuConfig c;
  c.gyro_noise_stddev = Eigen::Vector3d(0.5, 1.0, 2.0);
  c.accel_noise_stddev = Eigen::Vector3d(0.05, 0.1, 0.3);
  c.gyro_bias = Eigen::Vector3d(0.1, 0.0, -0.2);
  c.accel_bias = Eigen::Vector3d(0.0, 0.3, 0.0);
  c.seed = 12345;
  ImuModel imu("imu", c);
  Harness h(imu);
  const int n = 100000;
  Eigen::Matrix<double, 6, 1> sum = Eigen::Matrix<double, 6, 1>::Zero();
  Eigen::Matrix<double, 6, 6> outer = Eigen::Matrix<double, 6, 6>::Zero();
  Eigen::Matrix<double, 6, 1> lag = Eigen::Matrix<double, 6, 1>::Zero(), prev = Eigen::Matrix<double, 6, 1>::Zero();
  Eigen::Matrix<double, 6, 1> mean_expected, sigma;
  mean_expected << c.gyro_bias, Eigen::Vector3d(0, 0, 9.81) + c.accel_bias;
  sigma << c.gyro_noise_stddev, c.accel_noise_stddev;
  for (int k = 0; k < n; ++k) {
    const ImuSample s = h.Step(TorsoMotion{});
    Eigen::Matrix<double, 6, 1> x;
    x << s.angular_rate, s.specific_force;
    sum += x;
    const Eigen::Matrix<double, 6, 1> d = x - mean_expected;
    outer += d * d.transpose();
    if (k > 0) lag += d.cwiseProduct(prev);
    prev = d;
  }
  const Eigen::Matrix<double, 6, 1> mean = sum / n;
  const Eigen::Matrix<double, 6, 6> cov = outer / n;
  double worst_sd = 0.0;
  for (int i = 0; i < 6; ++i) {
    EXPECT_NEAR(mean[i], mean_expected[i], 5.0 * sigma[i] / std::sqrt(n)) << "axis " << i;
    const double sd = std::sqrt(cov(i, i));
    EXPECT_NEAR(sd / sigma[i], 1.0, 0.02) << "axis " << i;
    worst_sd = std::max(worst_sd, std::abs(sd / sigma[i] - 1.0));
    EXPECT_LT(std::abs(lag[i] / (n - 1)) / (sigma[i] * sigma[i]), 0.02) << "lag-1 correlation, axis " << i;
    for (int j = 0; j < i; ++j) EXPECT_LT(std::abs(cov(i, j)) / (sigma[i] * sigma[j]), 0.02) << i << "," << j;
  }
  Report("worst relative stddev error over 1e5 samples", worst_sd);
}

std::vector<ImuSample> NoisyRun(std::uint64_t seed, int n) {
  ImuConfig c;
  c.gyro_noise_stddev.setConstant(1.0);
  c.accel_noise_stddev.setConstant(0.2);
  c.seed = seed;
  ImuModel imu("imu", c);
  Harness h(imu);
  std::vector<ImuSample> out;
  for (int k = 0; k < n; ++k) out.push_back(h.Step(TorsoMotion{}));
  return out;
}

TEST(ImuModel, SameSeedSameSamplesDifferentSeedDiffers) {
  const auto a = NoisyRun(7, 500), b = NoisyRun(7, 500), c = NoisyRun(8, 500);
  int equal = 0;
  for (size_t k = 0; k < a.size(); ++k) {
    ASSERT_EQ(a[k].angular_rate, b[k].angular_rate) << k;
    ASSERT_EQ(a[k].specific_force, b[k].specific_force) << k;
    for (int i = 0; i < 3; ++i)
      equal += (a[k].angular_rate[i] == c[k].angular_rate[i]) + (a[k].specific_force[i] == c[k].specific_force[i]);
  }
  EXPECT_EQ(equal, 0);
}

// A constant torso motion as a block (the ImuModel's input has no default).
class StillTorso final : public System {
 public:
  StillTorso() : System("torso") { y_ = DeclareOutput<TorsoMotion>("y", "", &StillTorso::Calc, {}); }
  OutputPort<TorsoMotion> y() const { return y_; }

 private:
  void Calc(const Context&, TorsoMotion* m) const { *m = TorsoMotion{}; }
  OutputPort<TorsoMotion> y_;
};

// In a diagram (base step 0.5 ms, IMU at 2 ms): a new draw every 4 ticks, held in between; a
// second Context of the same diagram, and Initialize(), repeat the samples.
TEST(ImuModel, InADiagramSamplesAreHeldAndRunsRepeat) {
  ImuConfig c;
  c.gyro_noise_stddev.setConstant(1.0);
  c.seed = 3;
  DiagramBuilder b("imu_only");
  auto& src = b.Add<StillTorso>();
  auto& imu = b.Add<ImuModel>("imu", c);
  b.Connect(src.y(), imu.torso());
  auto diagram = b.Build();
  auto run = [&](Simulator& sim) {
    std::vector<double> v;
    for (int k = 0; k < 40; ++k) {
      sim.AdvanceTo(k * 0.5e-3);
      v.push_back(sim.context().Get(imu.sample()).angular_rate.x());
    }
    return v;
  };
  Simulator one(*diagram), two(*diagram);
  const auto first = run(one);
  for (int k = 0; k < 40; ++k) {
    if (k % 4) {
      EXPECT_EQ(first[k], first[k - 1]) << "tick " << k;
    } else if (k > 0) {
      EXPECT_NE(first[k], first[k - 1]) << "tick " << k;
    }
  }
  EXPECT_EQ(run(two), first);
  one.Initialize();
  EXPECT_EQ(run(one), first);
}

TEST(ImuModel, NonFiniteInputPropagatesWithoutThrowing) {
  TorsoMotion m;
  m.linear_acceleration[0] = std::numeric_limits<double>::quiet_NaN();
  m.angular_velocity[2] = std::numeric_limits<double>::infinity();
  ImuSample s;
  EXPECT_NO_THROW(s = ReadOnce({}, m));
  EXPECT_TRUE(std::isnan(s.specific_force[0]));
  EXPECT_FALSE(s.angular_rate.allFinite());
}

TEST(ImuModel, BadParametersNameTheParameter) {
  ImuConfig c;
  c.gyro_noise_stddev = Eigen::Vector3d(0.1, -1, 0);
  ExpectInputError([&] { ImuModel("imu", c); }, {"ImuModel 'imu'", "gyro_noise_stddev", ">= 0", "-1"});
  c = ImuConfig();
  c.accel_bias[1] = std::numeric_limits<double>::quiet_NaN();
  ExpectInputError([&] { ImuModel("imu", c); }, {"accel_bias", "finite"});
  c = ImuConfig();
  c.period_s = -0.002;
  ExpectInputError([&] { ImuModel("imu", c); }, {"period", ">= 0"});
}

TEST(ImuModel, RegistryMakesItFromParameters) {
  BlockRegistry r;
  RegisterSensorBlocks(r);
  ASSERT_TRUE(r.Has("ImuModel"));
  YAML::Node n = YAML::Load("{gyro_noise_stddev: [0.1, 0.2, 0.3], accel_bias: 0.5, period: 0.004, seed: 18446744073709551615}");
  auto block = r.Make("ImuModel", "imu", Params(n, "spec.yaml:3"));
  const auto& imu = dynamic_cast<const ImuModel&>(*block);
  EXPECT_EQ(imu.config().gyro_noise_stddev, Eigen::Vector3d(0.1, 0.2, 0.3));
  EXPECT_EQ(imu.config().accel_bias, Eigen::Vector3d::Constant(0.5));
  EXPECT_EQ(imu.period(), 0.004);
  EXPECT_EQ(imu.config().seed, 18446744073709551615ull);
  EXPECT_EQ(imu.GetInput<TorsoMotion>("torso").index, imu.torso().index);
  EXPECT_EQ(imu.GetOutput<ImuSample>("sample").index, imu.sample().index);
  ExpectInputError([&] { r.Make("ImuModel", "imu", Params(YAML::Load("{gyro_noise_stdev: 1}"), "spec.yaml:3")); },
                   {"gyro_noise_stdev"});
  ExpectInputError([&] { r.Make("ImuModel", "imu", Params(YAML::Load("{accel_noise_stddev: -2}"), "spec.yaml:4")); },
                   {"spec.yaml:4", "accel_noise_stddev"});
  ExpectInputError([&] { r.Make("ImuModel", "imu", Params(YAML::Load("{seed: -1}"), "spec.yaml:5")); }, {"seed"});
}

// A PD on the joints holding the nominal stance, Kp 60 N m/rad, Kd 1 N m s/rad (test-local: the
// project's JointPdHold lives in diagrams/, above this layer). Sampled at 2 ms, Kd = 2 already
// makes the light shanks oscillate and the feet chatter; Kd = 4 is unstable.
class StanceHold final : public System {
 public:
  using V6 = Eigen::Matrix<double, 6, 1>;
  explicit StanceHold(const Eigen::VectorXd& q_ref) : System("hold"), q_ref_(q_ref) {
    DeclarePeriod(2e-3);
    state_ = DeclareInput<RobotState>("state");
    tau_ = DeclareOutput<V6>("tau", "N m", &StanceHold::Calc, {state_.index});
  }
  InputPort<RobotState> state() const { return state_; }
  OutputPort<V6> tau() const { return tau_; }

 private:
  void Calc(const Context& c, V6* tau) const {
    const RobotState& s = c.input(state_);
    *tau = 60.0 * (q_ref_ - s.q.tail<6>()) - 1.0 * s.v.tail<6>();
  }
  V6 q_ref_;
  InputPort<RobotState> state_;
  OutputPort<V6> tau_;
};

// BRAVER on the vertical gantry, 5 cm above the ground, legs held by a PD: about 0.1 s of free
// fall, the landing, then standing. The noiseless IMU reads ~0 in the air and ~(0, 0, g) at rest.
TEST(ImuModel, OnTheRealPlantDroppedOnTheGround) {
  PlantConfig pc;
  pc.gantry = Gantry::kVerticalOnly;
  pc.initial_joint_positions = BraverNominalStance();
  pc.initial_torso_height = SimbodyPlant(pc).StandingConfiguration(BraverNominalStance(), 0.05)[2];
  DiagramBuilder b("drop");
  auto& plant = b.Add<BraverPlant>("plant", pc);
  auto& imu = b.Add<ImuModel>("imu");
  auto& hold = b.Add<StanceHold>(BraverNominalStance());
  b.Connect(plant.torso(), imu.torso());
  b.Connect(plant.state(), hold.state());
  b.Connect(hold.tau(), plant.tau());
  auto diagram = b.Build();
  Simulator sim(*diagram);
  sim.Initialize();
  double worst_air = 0.0, first_contact = -1.0, peak = 0.0;
  for (int k = 1; k <= 750; ++k) {  // 1.5 s
    sim.AdvanceTo(k * 2e-3);
    const ImuSample& s = sim.context().Get(imu.sample());
    const ContactTruth& c = sim.context().Get(plant.contact());
    if (first_contact < 0 && (c.in_contact[0] || c.in_contact[1])) first_contact = sim.time();
    if (first_contact < 0) worst_air = std::max(worst_air, s.specific_force.norm());
    peak = std::max(peak, s.specific_force.z());
  }
  const ImuSample& rest = sim.context().Get(imu.sample());
  Report("free fall: largest |f| (m/s^2)", worst_air);
  Report("first contact (s)", first_contact);
  Report("landing: peak f_z (m/s^2)", peak);
  Report("at rest: |f - (0, 0, 9.81)| (m/s^2)", (rest.specific_force - Eigen::Vector3d(0, 0, 9.81)).norm());
  EXPECT_GT(first_contact, 0.08);  // sqrt(2 * 0.05 / 9.81) = 0.101 s
  EXPECT_LT(first_contact, 0.12);
  EXPECT_LT(worst_air, 1e-6);
  EXPECT_GT(peak, 15.0);  // the landing decelerates the torso
  EXPECT_LT((rest.specific_force - Eigen::Vector3d(0, 0, 9.81)).norm(), 2e-3);
  EXPECT_LT(rest.angular_rate.norm(), 1e-9);  // the gantry holds the orientation
}

}  // namespace
}  // namespace braver
