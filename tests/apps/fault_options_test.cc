// The fault flags of `run walk`: each flag lands in WalkOptions exactly as defined (units, axes,
// the joint by name or index, windows), the controller keeps --urdf under --plant-urdf, and
// every bad value exits 2 naming the flag.
#include "apps/fault_options.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "tests/apps/run_braver.h"

namespace braver {
namespace {

WalkOptions Parse(std::vector<std::string> args) {
  CLI::App app("test");
  FaultFlags f;
  AddFaultOptions(app, &f);
  std::reverse(args.begin(), args.end());  // CLI11 parses a reversed vector
  app.parse(args);
  WalkOptions o;
  ApplyFaultFlags(f, 9, &o);
  return o;
}

TEST(FaultOptions, DefaultsAreTheFaultFreeRobot) {
  const WalkOptions o = Parse({});
  EXPECT_TRUE(o.plant.model_error.identity());
  EXPECT_TRUE(o.plant.terrain.flat());
  EXPECT_EQ(o.plant.contact.friction, ContactConfig{}.friction);
  EXPECT_EQ(o.plant.contact.stiffness, ContactConfig{}.stiffness);
  EXPECT_EQ(o.imu.gyro_bias, Eigen::Vector3d::Zero());
  EXPECT_EQ(o.encoders.position_noise_stddev, JointEncodersConfig::Vector6::Zero());
  EXPECT_EQ(o.encoder_stuck_joint, -1);
  EXPECT_LT(o.imu_nan_start_s, 0.0);
  EXPECT_EQ(o.attitude, "exact");
  EXPECT_TRUE(o.actuators.identity());
  EXPECT_TRUE(o.model_urdf_path.empty());
}

TEST(FaultOptions, EveryFlagLandsAsDefined) {
  const WalkOptions o = Parse({"--plant-scale", "torso_mass=1.2,torso_com_x=0.015,leg_inertia=0.7", "--friction", "0.35",
                               "--ground-stiffness", "3", "--slope", "down:3", "--step", "0.3:0.01", "--step", "1:-0.01",
                               "--gyro-bias", "0.05", "--accel-bias", "0,0.2,-0.1", "--encoder-noise", "0.002",
                               "--encoder-stuck", "left_knee_joint:4:0.05", "--imu-dropout", "4:0.02", "--attitude", "mahony",
                               "--torque-limit", "0.6", "--actuator-delay", "2", "--torque-noise", "0.5"});
  EXPECT_EQ(o.plant.model_error.torso_mass_scale, 1.2);
  EXPECT_EQ(o.plant.model_error.torso_com_offset, Eigen::Vector3d(0.015, 0, 0));
  EXPECT_EQ(o.plant.model_error.leg_inertia_scale, 0.7);
  EXPECT_EQ(o.plant.contact.friction, 0.35);
  EXPECT_EQ(o.plant.contact.stiffness, 3 * ContactConfig{}.stiffness);
  EXPECT_EQ(o.plant.terrain.slope_deg, 3.0);
  EXPECT_EQ(o.plant.terrain.slope_heading_deg, 180.0);
  ASSERT_EQ(o.plant.terrain.steps.size(), 2u);
  EXPECT_EQ(o.plant.terrain.steps[1].x, 1.0);
  EXPECT_EQ(o.plant.terrain.steps[1].height, -0.01);
  EXPECT_EQ(o.imu.gyro_bias, Eigen::Vector3d::Constant(0.05));
  EXPECT_EQ(o.imu.accel_bias, Eigen::Vector3d(0, 0.2, -0.1));
  EXPECT_EQ(o.encoders.position_noise_stddev, JointEncodersConfig::Vector6::Constant(0.002));
  EXPECT_EQ(o.encoder_stuck_joint, 2);  // left knee in q order
  EXPECT_EQ(o.encoder_stuck_start_s, 4.0);
  EXPECT_EQ(o.encoder_stuck_duration_s, 0.05);
  EXPECT_EQ(o.imu_nan_start_s, 4.0);
  EXPECT_EQ(o.imu_nan_duration_s, 0.02);
  EXPECT_EQ(o.attitude, "mahony");
  EXPECT_EQ(o.actuators.limit_fraction, 0.6);
  EXPECT_EQ(o.actuators.delay_samples, 2);
  EXPECT_EQ(o.actuators.noise_stddev, 0.5);
  // Distinct seeded streams from --seed 9.
  EXPECT_NE(o.actuators.seed, o.encoders.seed);
  EXPECT_EQ(Parse({"--encoder-stuck", "4:1:0.1"}).encoder_stuck_joint, 4);
}

TEST(FaultOptions, PlantUrdfLeavesTheControllerOnTheNominalUrdf) {
  const WalkOptions o = Parse({"--plant-urdf", "/some/other.urdf"});
  EXPECT_EQ(o.plant.urdf_path, "/some/other.urdf");
  EXPECT_EQ(o.model_urdf_path, UrdfModel::BraverUrdfPath());
}

TEST(FaultOptions, BadValuesExitTwoNamingTheFlag) {
  using app_testing::RunBraver;
  for (const auto& bad : std::vector<std::vector<std::string>>{
           {"--plant-scale", "torso=2"}, {"--plant-scale", "torso_mass=10"}, {"--friction", "-1"}, {"--ground-stiffness", "0"},
           {"--slope", "up"}, {"--slope", "north:3"}, {"--step", "0.3"}, {"--gyro-bias", "a,b"}, {"--gyro-bias", "2"},
           {"--accel-bias", "1,2"}, {"--encoder-noise", "-0.1"}, {"--encoder-stuck", "elbow:1:1"}, {"--encoder-stuck", "0:1"},
           {"--imu-dropout", "1:-1"}, {"--attitude", "kalman"}, {"--torque-limit", "1.5"}, {"--actuator-delay", "99"},
           {"--torque-noise", "-1"}, {"--slope", "up:3", "--engine", "mujoco"}}) {
    std::vector<std::string> args = {"run", "walk", "--validate"};
    args.insert(args.end(), bad.begin(), bad.end());
    testing::internal::CaptureStderr();
    const int rc = RunBraver(args);
    const std::string err = testing::internal::GetCapturedStderr();
    EXPECT_EQ(rc, 2) << bad[0] << " " << bad[1];
    const std::string named = bad.size() > 2 ? "simbody" : bad[0];
    EXPECT_NE(err.find(named), std::string::npos) << bad[0] << " " << bad[1] << ": " << err;
  }
  EXPECT_EQ(RunBraver({"run", "walk", "--validate", "--slope", "up:3", "--step", "0.3:0.01", "--torque-limit", "0.6"}), 0);
}

}  // namespace
}  // namespace braver
