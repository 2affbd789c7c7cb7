// Physics tests particular to SimbodyPlant: energy with its integrators, the default state, other
// robots, the rope's shared momentum, bad configs. What both engines must do is in
// tests/plants/plant_simulation_test.cc.
#include "plants/simbody_plant.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "systems/model/robot_model.h"
#include "systems/framework/input_error.h"
#include "tests/plants/plant_test_util.h"

namespace braver {
namespace {

using namespace braver::testing;  // kG, kTick, ModelPath, Stance, HoldJoints, SumFz, FlyingState

class EnergyTest : public ::testing::TestWithParam<std::string> {};

TEST_P(EnergyTest, ConservedInFlightWithoutContactDampingOrTorque) {
  PlantConfig config;
  config.contact.enabled = false;
  config.integrator.kind = PlantIntegrator::kRungeKuttaMerson;
  config.integrator.accuracy = 1e-9;
  SimbodyPlant plant(UrdfModel::FromFile(ModelPath(GetParam())), config);
  Eigen::VectorXd q, v;
  FlyingState(plant, 11, &q, &v);
  plant.SetState(0.0, q, v);
  const double e0 = plant.KineticEnergy() + plant.PotentialEnergy();
  double worst = 0.0;
  for (int k = 1; k <= 1000; ++k) {
    plant.AdvanceTo(k * kTick);
    const double e = plant.KineticEnergy() + plant.PotentialEnergy();
    worst = std::max(worst, std::abs(e - e0) / std::abs(e0));
  }
  std::printf("[ %s ] energy drift over 2 s (RK-Merson, accuracy 1e-9): %.2e relative to %.3f J\n",
              GetParam().c_str(), worst, e0);
  EXPECT_LT(worst, 1e-6);
}

INSTANTIATE_TEST_SUITE_P(Models, EnergyTest,
                         ::testing::Values("braver.urdf", "test_biped.urdf", "test_hopper.urdf"));

TEST(SimbodyPlantTest, DefaultIntegratorKeepsEnergyErrorSmall) {
  PlantConfig config;
  config.contact.enabled = false;
  SimbodyPlant plant(config);
  Eigen::VectorXd q, v;
  FlyingState(plant, 11, &q, &v);
  plant.SetState(0.0, q, v);
  const double e0 = plant.KineticEnergy() + plant.PotentialEnergy();
  double worst = 0.0;
  for (int k = 1; k <= 1000; ++k) {
    plant.AdvanceTo(k * kTick);
    worst = std::max(worst, std::abs(plant.KineticEnergy() + plant.PotentialEnergy() - e0) / e0);
  }
  std::printf("energy error over 2 s with semi-explicit Euler at 0.5 ms: %.2e relative\n", worst);
  EXPECT_LT(worst, 1e-2);  // first order, but bounded (symplectic)
}

TEST(SimbodyPlantTest, BadConfigIsAnInputError) {
  PlantConfig config;
  config.cart.enabled = true;
  config.cart.mass = -1.0;
  try {
    SimbodyPlant plant(config);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("PlantConfig.cart.mass"));
  }
  PlantConfig wrong_joints;
  wrong_joints.initial_joint_positions = Eigen::VectorXd::Zero(4);
  EXPECT_THROW(SimbodyPlant plant(wrong_joints), InputError);
}

// ---- Props ----

TEST(SimbodyPlantTest, RopeDragsTheCartAndMomentumIsShared) {
  // In space: a constant push on the robot; the rope tightens and drags the cart along. The
  // momentum of robot plus cart grows by the push's impulse; the rope is internal to that pair.
  PlantConfig config;
  config.gravity = false;
  config.contact.enabled = false;
  config.cart.enabled = true;
  config.initial_joint_positions = Stance();
  config.initial_torso_height = 0.5;
  config.cart.friction = 0.0;  // no weight here, and no ground force on the cart but its support
  config.integrator.kind = PlantIntegrator::kRungeKuttaMerson;
  config.integrator.accuracy = 1e-9;
  SimbodyPlant plant(config);
  RobotModel model(plant.model(), 0.0);
  const Eigen::Vector3d push(30.0, 0.0, 0.0);
  plant.SetExternalWrench(push, Eigen::Vector3d::Zero());
  double max_tension = 0.0;
  for (int k = 1; k <= 750; ++k) {
    plant.AdvanceTo(k * kTick);
    max_tension = std::max(max_tension, plant.state().rope_tension);
  }
  const PlantState& s = plant.state();
  EXPECT_GT(max_tension, 1.0);
  EXPECT_GT(s.cart_velocity.x(), 0.5);
  model.Update(s.q, s.v);
  const Eigen::Vector3d momentum =
      model.centroidal_momentum().tail<3>() + config.cart.mass * s.cart_velocity;
  EXPECT_NEAR(momentum.x(), push.x() * 1.5, 1e-6 * push.x() * 1.5);
  EXPECT_NEAR(momentum.y(), 0.0, 1e-9);
  // The cart has no vertical freedom: its vertical rope force goes into the ground.
}

TEST(SimbodyPlantTest, WorksWithAnotherRobot) {
  PlantConfig config;
  config.gantry = Gantry::kVerticalOnly;
  SimbodyPlant plant(UrdfModel::FromFile(ModelPath("test_biped.urdf")), config);
  EXPECT_EQ(plant.num_joints(), 6);
  Eigen::VectorXd crouch(6);
  crouch << 0.0, -0.6, -1.2, 0.0, -0.6, -1.2;  // this model's knee flexion is negative
  plant.SetState(0.0, plant.StandingConfiguration(crouch), Eigen::VectorXd::Zero(12));
  while (plant.time() < 2.0 - 1e-9) {
    const PlantState& s = plant.state();
    plant.SetJointTorques(400.0 * (crouch - s.joint_positions) - 2.0 * s.joint_velocities);
    plant.AdvanceTo(plant.time() + kTick);
  }
  const double weight = plant.state().mass * kG;
  EXPECT_NEAR(SumFz(plant.state()), weight, 0.01 * weight);
}

}  // namespace
}  // namespace braver
