// SimbodyBuilder is reached through SimbodyPlant (tests cannot include Simbody headers): the
// Simbody system it builds must have RobotModel's mass matrix and the URDF's mass, and its
// gantry mobilizers must hold what they promise.
#include "plants/simbody_builder.h"

#include <gtest/gtest.h>

#include <random>

#include "systems/model/robot_model.h"
#include "plants/simbody_plant.h"
#include "systems/framework/data_path.h"

namespace braver {
namespace {

std::string ModelPath(const std::string& file) {
  return DataPath("plants/models/" + file);
}

PlantConfig Bare() {
  PlantConfig config;
  config.contact.enabled = false;
  return config;
}

class BuilderTest : public ::testing::TestWithParam<std::string> {};

TEST_P(BuilderTest, EnergiesMatchRobotModel) {
  const UrdfModel urdf = UrdfModel::FromFile(ModelPath(GetParam()));
  SimbodyPlant plant(urdf, Bare());
  RobotModel model(urdf);
  std::mt19937 gen(1);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int trial = 0; trial < 10; ++trial) {
    Eigen::VectorXd q = Eigen::VectorXd::Zero(model.nq()), v(model.nv());
    for (int i = 0; i < 3; ++i) q[i] = n(gen);
    q.segment<4>(3) = Eigen::Vector4d(n(gen), n(gen), n(gen), n(gen)).normalized();
    for (int i = 7; i < model.nq(); ++i) q[i] = n(gen);
    for (int i = 0; i < model.nv(); ++i) v[i] = n(gen);
    plant.SetState(0.0, q, v);
    model.Update(plant.state().q, plant.state().v);
    const double ke = 0.5 * v.dot(model.mass_matrix() * v);
    EXPECT_NEAR(plant.KineticEnergy(), ke, 1e-12 * ke);
    const double pe = model.total_mass() * 9.81 * model.com_position().z();
    EXPECT_NEAR(plant.PotentialEnergy(), pe, 1e-12 * std::abs(pe) + 1e-12);
    EXPECT_LT((plant.state().com_position - model.com_position()).norm(), 1e-12);
  }
}

INSTANTIATE_TEST_SUITE_P(Models, BuilderTest,
                         ::testing::Values("braver.urdf", "test_biped.urdf", "test_hopper.urdf"));

TEST(SimbodyBuilderTest, BoxMassIsAddedToTheTorso) {
  PlantConfig config = Bare();
  config.box.enabled = true;
  config.box.start = 0.0;
  config.box.mass = 2.0;
  SimbodyPlant plant(config);
  Eigen::VectorXd q = plant.StandingConfiguration(Eigen::VectorXd::Constant(6, 0.5), 1.0);
  Eigen::VectorXd v = Eigen::VectorXd::Zero(12);
  v[3] = 1.0;  // pure translation at 1 m/s
  plant.SetState(0.0, q, v);
  EXPECT_NEAR(plant.KineticEnergy(), 0.5 * (plant.model().total_mass() + 2.0), 1e-12);
  EXPECT_NEAR(plant.state().mass, plant.model().total_mass(), 0.0);  // robot only
}

TEST(SimbodyBuilderTest, VerticalGantryKeepsXYAndOrientation) {
  PlantConfig config = Bare();
  config.gantry = Gantry::kVerticalOnly;
  config.initial_torso_height = 0.7;
  SimbodyPlant plant(config);
  Eigen::VectorXd tau(6);
  tau << 5, -5, 5, 5, -5, 5;
  plant.SetJointTorques(tau);
  for (int k = 1; k <= 100; ++k) plant.AdvanceTo(k * 0.002);
  const PlantState& s = plant.state();
  EXPECT_EQ(s.torso_position.head<2>(), Eigen::Vector2d::Zero());
  EXPECT_TRUE(s.torso_rotation.isApprox(Eigen::Matrix3d::Identity(), 1e-15));
  EXPECT_NEAR(s.torso_linear_velocity.z(), s.v[5], 0.0);
  EXPECT_LT(s.torso_position.z(), 0.7 - 0.01);  // falls
}

}  // namespace
}  // namespace braver
