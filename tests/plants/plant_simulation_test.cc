// What every PlantSimulation must do, on each engine (SimbodyPlant, MujocoPlant): free fall, the
// drop on the vertical gantry (the feet carry m g), the fixed gantry, momentum from a known
// wrench, accelerations against RobotModel (our own CRBA/RNEA), clamping, state round trip, the
// rope (slack at rest, tension only when stretched, the cart ringing on it as the closed form of a
// damped oscillator) and the box (its weight only in its window).
#include "plants/plant_simulation.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "systems/model/robot_model.h"
#include "tests/plants/plant_test_util.h"

namespace braver {
namespace {

using namespace braver::testing;  // kG, kTick, ModelPath, Stance, HoldJoints, SumFz, FlyingState, HoldAndAverage

class PlantSimulationTest : public ::testing::TestWithParam<PlantEngine> {
 protected:
  PlantConfig Config() const {
    PlantConfig c;
    c.engine = GetParam();
    return c;
  }
  // Each engine's most accurate integrator: Simbody's error-controlled RK-Merson (1e-10), MuJoCo's
  // RK4 at 0.1 ms.
  PlantConfig Accurate() const {
    PlantConfig c = Config();
    if (c.engine == PlantEngine::kMujoco) {
      c.integrator.kind = PlantIntegrator::kRungeKutta4;
      c.integrator.max_step = 1e-4;
    } else {
      c.integrator.kind = PlantIntegrator::kRungeKuttaMerson;
      c.integrator.accuracy = 1e-10;
    }
    return c;
  }
  const char* Engine() const { return PlantEngineName(GetParam()); }
};

TEST_P(PlantSimulationTest, FreeFallAcceleratesAtG) {
  const auto plant = MakePlantSimulation(Config());
  const Eigen::VectorXd q = plant->StandingConfiguration(Stance(), 2.0);
  plant->SetState(0.0, q, Eigen::VectorXd::Zero(12));
  for (int k = 1; k <= 150; ++k) plant->AdvanceTo(k * kTick);
  const PlantState& s = plant->state();
  EXPECT_NEAR(s.time, 0.3, 1e-12);
  EXPECT_LT((s.torso_linear_acceleration - Eigen::Vector3d(0, 0, -kG)).norm(), 1e-9);
  EXPECT_LT(s.torso_angular_acceleration.norm(), 1e-9);
  EXPECT_LT((s.com_velocity - Eigen::Vector3d(0, 0, -kG * 0.3)).norm(), 1e-9);
  EXPECT_LT(s.v.tail(6).norm(), 1e-9);  // nothing moves inside a uniformly falling body
  EXPECT_FALSE(s.in_contact[0]);
  EXPECT_EQ(s.contact_forces[0], Eigen::Vector3d::Zero());
  EXPECT_EQ(s.external_wrench, (Eigen::Matrix<double, 6, 1>::Zero()));
  // Semi-explicit Euler: the height error is g h t / 2 at most.
  EXPECT_NEAR(s.q[2], q[2] - 0.5 * kG * 0.3 * 0.3, 0.5 * kG * 0.5e-3 * 0.3 + 1e-12);
  EXPECT_EQ(plant->steps_taken(), 600);
}

TEST_P(PlantSimulationTest, RungeKutta4FallsExactly) {
  PlantConfig config = Config();
  config.integrator.kind = PlantIntegrator::kRungeKutta4;
  const auto plant = MakePlantSimulation(config);
  const Eigen::VectorXd q = plant->StandingConfiguration(Stance(), 2.0);
  plant->SetState(0.0, q, Eigen::VectorXd::Zero(12));
  for (int k = 1; k <= 150; ++k) plant->AdvanceTo(k * kTick);
  EXPECT_NEAR(plant->state().q[2], q[2] - 0.5 * kG * 0.3 * 0.3, 1e-9);
}

// The drop of `braver run drop`: 2 cm above the ground on the vertical gantry, legs held.
TEST_P(PlantSimulationTest, DropOnTheGantryTheFeetCarryItsWeight) {
  PlantConfig config = Config();
  config.gantry = Gantry::kVerticalOnly;
  config.initial_joint_positions = Stance();
  const auto plant = MakePlantSimulation(config);
  plant->SetState(0.0, plant->StandingConfiguration(Stance(), 0.02), Eigen::VectorXd::Zero(12));
  EXPECT_FALSE(plant->state().in_contact[0]);
  const Means m = HoldAndAverage(plant.get(), Stance(), 2.5, 0.5);
  const PlantState& s = plant->state();
  const double weight = s.mass * kG;
  std::printf("%s drop: sum of contact forces %.4f N (mean of the last 0.5 s), m g %.4f N, foot height %.2e m\n",
              Engine(), m.fz, weight, s.contact_points[0].z());
  EXPECT_NEAR(m.fz, weight, 0.01 * weight);
  EXPECT_NEAR(SumFz(s), weight, 0.01 * weight);
  EXPECT_TRUE(s.in_contact[0]);
  EXPECT_TRUE(s.in_contact[1]);
  EXPECT_GT(s.contact_forces[0].z(), 0.3 * weight);  // shared by both feet
  EXPECT_GT(s.contact_forces[1].z(), 0.3 * weight);
  EXPECT_LT(s.v.norm(), 0.05);  // settled
  EXPECT_NEAR(s.contact_points[0].z(), 0.0, 2e-3);
  EXPECT_NEAR(s.torso_position.x(), 0.0, 1e-12);  // the gantry holds x, y and the orientation
  EXPECT_TRUE(s.torso_rotation.isApprox(Eigen::Matrix3d::Identity(), 1e-12));
  EXPECT_EQ(s.external_wrench, (Eigen::Matrix<double, 6, 1>::Zero()));
}

TEST_P(PlantSimulationTest, FixedGantryHoldsTheTorso) {
  PlantConfig config = Config();
  config.gantry = Gantry::kFixedTorso;
  config.initial_torso_height = 0.8;
  const auto plant = MakePlantSimulation(config);
  for (int k = 1; k <= 100; ++k) plant->AdvanceTo(k * kTick);
  const PlantState& s = plant->state();
  EXPECT_EQ(s.torso_position, Eigen::Vector3d(0, 0, 0.8));
  EXPECT_EQ(s.v.head<6>(), (Eigen::Matrix<double, 6, 1>::Zero()));
  EXPECT_GT(s.v.tail(6).norm(), 0.1);  // the legs swing under gravity
}

TEST_P(PlantSimulationTest, ExternalWrenchChangesMomentumAsExpected) {
  PlantConfig config = Accurate();
  config.gravity = false;
  config.contact.enabled = false;
  const auto plant = MakePlantSimulation(config);
  RobotModel model(plant->model(), 0.0);
  Eigen::VectorXd q, v;
  FlyingState(*plant, 5, &q, &v);
  plant->SetState(0.0, q, v);
  const Eigen::Vector3d force(3.0, -2.0, 5.0), torque(0.4, -0.3, 0.2);
  plant->SetExternalWrench(force, torque);
  plant->AdvanceTo(0.0);  // outputs with the wrench applied
  model.Update(plant->state().q, plant->state().v);
  const Eigen::Matrix<double, 6, 1> h0 = model.centroidal_momentum();
  Eigen::Vector3d impulse = Eigen::Vector3d::Zero(), angular_impulse = Eigen::Vector3d::Zero();
  Eigen::Matrix<double, 6, 1> w_prev = plant->state().external_wrench;
  const double dt = 0.5e-3;
  for (int k = 1; k <= 400; ++k) {
    plant->AdvanceTo(k * dt);
    const Eigen::Matrix<double, 6, 1>& w = plant->state().external_wrench;
    impulse += 0.5 * dt * (w.head<3>() + w_prev.head<3>());
    angular_impulse += 0.5 * dt * (w.tail<3>() + w_prev.tail<3>());
    w_prev = w;
  }
  EXPECT_LT((plant->state().external_wrench.head<3>() - force).norm(), 1e-12);
  model.Update(plant->state().q, plant->state().v);
  const Eigen::Matrix<double, 6, 1> dh = model.centroidal_momentum() - h0;
  std::printf("%s momentum change: linear %.3e, angular %.3e (relative error)\n", Engine(),
              (dh.tail<3>() - force * 0.2).norm() / (force * 0.2).norm(),
              (dh.head<3>() - angular_impulse).norm() / angular_impulse.norm());
  EXPECT_LT((dh.tail<3>() - force * 0.2).norm(), 1e-7 * (force * 0.2).norm());
  EXPECT_LT((dh.head<3>() - angular_impulse).norm(), 1e-5 * angular_impulse.norm());
  EXPECT_LT((impulse - force * 0.2).norm(), 1e-12);
}

// The plant and RobotModel (own CRBA/RNEA) agree on v_dot = M^-1 (S' tau + J' F - h), on
// BRAVER and on the two test robots.
class AccelerationTest : public ::testing::TestWithParam<std::tuple<PlantEngine, std::string>> {};

TEST_P(AccelerationTest, TorsoAccelerationsMatchRobotModel) {
  PlantConfig config;
  config.engine = std::get<0>(GetParam());
  config.urdf_path = ModelPath(std::get<1>(GetParam()));
  config.contact.enabled = false;
  const auto plant = MakePlantSimulation(config);
  RobotModel model(plant->model());
  const int nj = plant->num_joints();
  std::mt19937 gen(99);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::VectorXd q, v;
    FlyingState(*plant, 100 + trial, &q, &v);
    Eigen::VectorXd tau(nj);
    for (int i = 0; i < nj; ++i) tau[i] = 5.0 * n(gen);
    const Eigen::Vector3d force(n(gen), n(gen), n(gen)), torque(n(gen), n(gen), n(gen));
    plant->SetJointTorques(tau);
    plant->SetExternalWrench(force, torque);
    plant->SetState(0.0, q, v);
    model.Update(plant->state().q, plant->state().v);
    Eigen::VectorXd generalized = Eigen::VectorXd::Zero(6 + nj);
    generalized.tail(nj) = tau;
    const Eigen::Vector3d r = plant->state().torso_rotation * plant->model().bodies()[0].inertial.com;
    generalized.head<3>() = torque + r.cross(force);
    generalized.segment<3>(3) = force;
    const Eigen::VectorXd vdot = model.mass_matrix().ldlt().solve(generalized - model.bias_forces());
    const PlantState& s = plant->state();
    const double scale = vdot.head<6>().cwiseAbs().maxCoeff();
    EXPECT_LT((s.torso_angular_acceleration - vdot.head<3>()).norm(), 1e-9 * scale) << trial;
    EXPECT_LT((s.torso_linear_acceleration - vdot.segment<3>(3)).norm(), 1e-9 * scale) << trial;
  }
}

INSTANTIATE_TEST_SUITE_P(EnginesAndModels, AccelerationTest,
                         ::testing::Combine(::testing::Values(PlantEngine::kSimbody, PlantEngine::kMujoco),
                                            ::testing::Values("braver.urdf", "test_biped.urdf", "test_hopper.urdf")));

// The engines' shared output helpers against closed forms.
TEST(PlantOutputHelpers, ExternalWrenchIsEveryForceMovedToTheCom) {
  const Eigen::Vector3d c(0.1, -0.2, 0.4), link_com(0.3, 0.0, 0.5), rope_point(-0.1, 0.0, 0.45);
  const Eigen::Vector3d f(2.0, -1.0, 3.0), t(0.1, 0.2, -0.3), rope(-5.0, 0.0, 1.0);
  Eigen::Matrix<double, 6, 1> box;
  box << 0.0, 0.0, -9.81, 0.05, -0.02, 0.0;
  const Eigen::Matrix<double, 6, 1> w = ExternalWrenchAboutCom(f, t, link_com, rope, rope_point, box, c);
  // f at (0.2, 0.2, 0.1) from c: r x f = (0.2*3 - 0.1*-1, 0.1*2 - 0.2*3, 0.2*-1 - 0.2*2) = (0.7, -0.4, -0.6);
  // rope at (-0.2, 0.2, 0.05): r x rope = (0.2*1 - 0.05*0, 0.05*-5 - -0.2*1, -0.2*0 - 0.2*-5) = (0.2, -0.05, 1.0).
  EXPECT_NEAR((w.head<3>() - Eigen::Vector3d(-3.0, -1.0, 4.0 - 9.81)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((w.tail<3>() - Eigen::Vector3d(0.1 + 0.7 + 0.2 + 0.05, 0.2 - 0.4 - 0.05 - 0.02, -0.3 - 0.6 + 1.0)).norm(), 0.0,
              1e-15);
}

TEST(PlantOutputHelpers, CoordinatesAreTorsoThenJoints) {
  PlantState s;
  s.torso_position = Eigen::Vector3d(1, 2, 3);
  s.torso_angular_velocity = Eigen::Vector3d(4, 5, 6);
  s.torso_linear_velocity = Eigen::Vector3d(7, 8, 9);
  s.joint_positions = Eigen::Vector2d(10, 11);
  s.joint_velocities = Eigen::Vector2d(12, 13);
  s.q = Eigen::VectorXd::Zero(9);
  s.v = Eigen::VectorXd::Zero(8);
  AssembleCoordinates(Eigen::Quaterniond(0.5, -0.5, 0.5, -0.5), &s);
  Eigen::VectorXd q(9), v(8);
  q << 1, 2, 3, 0.5, -0.5, 0.5, -0.5, 10, 11;
  v << 4, 5, 6, 7, 8, 9, 12, 13;
  EXPECT_EQ(s.q, q);
  EXPECT_EQ(s.v, v);
}

TEST_P(PlantSimulationTest, TorquesAreClampedToEffortLimits) {
  const auto plant = MakePlantSimulation(Config());
  Eigen::VectorXd tau(6);
  tau << 100, -100, 39, -39, 41, 0;
  plant->SetJointTorques(tau);
  plant->AdvanceTo(kTick);
  Eigen::VectorXd expected(6);
  expected << 40, -40, 39, -39, 40, 0;
  EXPECT_EQ(plant->state().joint_torques, expected);
  EXPECT_THROW(plant->SetJointTorques(Eigen::VectorXd::Zero(5)), std::invalid_argument);
}

TEST_P(PlantSimulationTest, StandsAtTheNominalStanceAndSetsStates) {
  PlantConfig config = Config();
  config.initial_joint_positions = Stance();
  const auto plant = MakePlantSimulation(config);
  EXPECT_NEAR(plant->state().q[2], 0.3597 + 0.022, 1e-4);  // BRAVER's hip height at the nominal stance
  EXPECT_NEAR(plant->state().contact_points[0].z(), 0.0, 1e-12);
  EXPECT_EQ(plant->state().joint_positions, Stance());
  Eigen::VectorXd q, v;
  FlyingState(*plant, 3, &q, &v);
  plant->SetState(1.5, q, v);
  EXPECT_EQ(plant->time(), 1.5);
  EXPECT_LT((plant->state().q - q).norm(), 1e-14);
  EXPECT_LT((plant->state().v - v).norm(), 1e-14);
  EXPECT_THROW(plant->AdvanceTo(1.0), std::invalid_argument);
}

TEST_P(PlantSimulationTest, RopeIsSlackAtRestLength) {
  PlantConfig config = Config();
  config.gantry = Gantry::kFixedTorso;
  config.cart.enabled = true;
  config.initial_joint_positions = Stance();
  const auto plant = MakePlantSimulation(config);
  const Eigen::Vector3d cart0 = plant->state().cart_position;
  EXPECT_NEAR(plant->state().rope_length, config.cart.rope_rest_length, 1e-12);
  EXPECT_LT(cart0.x(), -0.1);  // behind the torso
  double worst = 0.0;
  for (int k = 1; k <= 250; ++k) {
    plant->AdvanceTo(k * kTick);
    worst = std::max(worst, plant->state().rope_tension);
  }
  EXPECT_LT(worst, 1e-9);
  EXPECT_LT((plant->state().cart_position - cart0).norm(), 1e-9);
  EXPECT_LT(plant->state().external_wrench.norm(), 1e-8);
}

TEST_P(PlantSimulationTest, RopePullsOnlyWhenStretched) {
  PlantConfig config = Config();
  config.gantry = Gantry::kFixedTorso;
  config.cart.enabled = true;
  config.cart.friction = 0.0;
  config.cart.initial_distance = config.cart.rope_rest_length + 0.02;
  config.initial_joint_positions = Stance();
  const auto plant = MakePlantSimulation(config);
  const PlantState& s = plant->state();
  const double stretch = s.rope_length - config.cart.rope_rest_length;
  ASSERT_GT(stretch, 0.02);
  EXPECT_NEAR(s.rope_tension, config.cart.rope_stiffness * stretch, 1e-9);
  // The rope pulls the torso back and down towards the cart; that is the external wrench.
  const Eigen::Vector3d towards_cart = (s.cart_position - s.torso_position - config.cart.torso_attachment).normalized();
  EXPECT_LT((s.external_wrench.head<3>() - s.rope_tension * towards_cart).norm(), 1e-9);
  bool was_slack = false;
  for (int k = 1; k <= 500; ++k) {
    HoldJoints(plant.get(), Stance(), k * kTick);
    const PlantState& o = plant->state();
    if (o.rope_tension > 0.0) {
      EXPECT_GT(o.rope_length, config.cart.rope_rest_length) << "t = " << o.time;
    }
    if (o.rope_length <= config.cart.rope_rest_length) {
      EXPECT_EQ(o.rope_tension, 0.0);
      was_slack = true;
    }
    EXPECT_GE(o.rope_tension, 0.0);
  }
  EXPECT_TRUE(was_slack);  // the frictionless cart rolled towards the robot
}

// The cart on a horizontal rope, released stretched by d from rest with no friction, is a damped
// oscillator while the rope is taut: s'' = -(k/m) s - (b/m) s' for the stretch s, so
// s(t) = d e^(-z w t) (cos(w_d t) + z / sqrt(1 - z^2) sin(w_d t)), w = sqrt(k/m), z = b / (2 sqrt(k m)),
// w_d = w sqrt(1 - z^2); the tension k s + b s' reaches 0 at t_slack (before s does), and from then
// on the cart coasts at -s'(t_slack). Each engine follows the closed form: the rope and the cart
// integrate the same on both (the rope is evaluated at each step's start on MuJoCo, as Simbody's
// semi-explicit Euler evaluates its forces).
TEST_P(PlantSimulationTest, TheCartRingsOnItsRopeAsADampedOscillator) {
  PlantConfig config = Config();
  config.gantry = Gantry::kFixedTorso;
  config.initial_torso_height = 0.5;  // feet in the air: nothing but the rope acts on the cart
  config.cart.enabled = true;
  config.cart.friction = 0.0;
  config.cart.attachment_height = 0.5 + config.cart.torso_attachment.z();  // a horizontal rope
  const double d = 0.02, k = config.cart.rope_stiffness, b = config.cart.rope_damping, m = config.cart.mass;
  config.cart.initial_distance = config.cart.rope_rest_length + d;
  const auto plant = MakePlantSimulation(config);
  ASSERT_NEAR(plant->state().rope_length - config.cart.rope_rest_length, d, 1e-12);
  const double w = std::sqrt(k / m), z = b / (2.0 * std::sqrt(k * m)), wd = w * std::sqrt(1.0 - z * z);
  auto stretch = [&](double t) {
    return d * std::exp(-z * w * t) * (std::cos(wd * t) + z / std::sqrt(1.0 - z * z) * std::sin(wd * t));
  };
  auto rate = [&](double t) { return -d * w / std::sqrt(1.0 - z * z) * std::exp(-z * w * t) * std::sin(wd * t); };
  auto tension = [&](double t) { return k * stretch(t) + b * rate(t); };
  double lo = 0.0, hi = M_PI / (2.0 * wd);  // tension > 0 at lo, < 0 at hi
  for (int i = 0; i < 60; ++i) (tension(0.5 * (lo + hi)) > 0.0 ? lo : hi) = 0.5 * (lo + hi);
  const double t_slack = lo, v_slack = -rate(t_slack);
  double worst = 0.0, first_slack = -1.0;
  const double x0 = plant->state().cart_position.x();
  for (int i = 1; i <= 100; ++i) {
    const double t = i * kTick;
    plant->AdvanceTo(t);
    const PlantState& s = plant->state();
    const double travelled = d - stretch(std::min(t, t_slack)) + v_slack * std::max(0.0, t - t_slack);
    EXPECT_NEAR(s.cart_position.x() - x0, travelled, 2e-4) << "t = " << t;
    if (t < t_slack - kTick) worst = std::max(worst, std::abs(s.rope_tension - tension(t)));
    if (first_slack < 0.0 && s.rope_tension == 0.0) first_slack = t;
  }
  std::printf("%s cart on its rope: tension within %.3f N of the closed form (k d = %.0f N), slack at %.3f s "
              "(closed form %.4f s), coasting at %.4f m/s (closed form %.4f)\n",
              Engine(), worst, k * d, first_slack, t_slack, plant->state().cart_velocity.x(), v_slack);
  EXPECT_LT(worst, 0.01 * k * d);
  EXPECT_NEAR(first_slack, t_slack, kTick);
  EXPECT_NEAR(plant->state().cart_velocity.x(), v_slack, 0.005 * v_slack);
}

TEST_P(PlantSimulationTest, BoxAddsItsWeightDuringItsWindowOnly) {
  PlantConfig config = Config();
  config.gantry = Gantry::kVerticalOnly;
  config.initial_joint_positions = Stance();
  config.box.enabled = true;
  config.box.mass = 2.0;
  config.box.start = 1.5;
  config.box.duration = 1.5;
  const auto plant = MakePlantSimulation(config);
  const double robot_weight = plant->state().mass * kG;
  const double box_weight = config.box.mass * kG;

  const Means before = HoldAndAverage(plant.get(), Stance(), 1.4, 0.4);
  EXPECT_FALSE(plant->state().box_attached);
  EXPECT_EQ(plant->state().external_wrench, (Eigen::Matrix<double, 6, 1>::Zero()));
  EXPECT_NEAR(before.fz, robot_weight, 0.01 * robot_weight);

  HoldJoints(plant.get(), Stance(), 1.5);
  EXPECT_TRUE(plant->state().box_attached);  // attached at exactly its start time

  const Means during = HoldAndAverage(plant.get(), Stance(), 2.9, 0.4);
  const PlantState& s = plant->state();
  EXPECT_TRUE(s.box_attached);
  EXPECT_NEAR(during.fz, robot_weight + box_weight, 0.01 * (robot_weight + box_weight));
  EXPECT_NEAR(during.external_force.z(), -box_weight, 0.01 * box_weight);
  EXPECT_NEAR(s.external_wrench[2], -box_weight, 0.05 * box_weight);
  EXPECT_NEAR(s.external_wrench[0], 0.0, 0.02 * box_weight);
  // Weight at the box centre, about the robot CoM (static part).
  const Eigen::Vector3d box = s.torso_position + s.torso_rotation * config.box.center;
  const Eigen::Vector3d torque = (box - s.com_position).cross(Eigen::Vector3d(0, 0, -box_weight));
  EXPECT_LT((s.external_wrench.tail<3>() - torque).norm(), 0.05 * box_weight * 0.05);

  HoldJoints(plant.get(), Stance(), 3.0);
  EXPECT_FALSE(plant->state().box_attached);  // removed at exactly start + duration
  EXPECT_EQ(plant->state().external_wrench, (Eigen::Matrix<double, 6, 1>::Zero()));
  const Means after = HoldAndAverage(plant.get(), Stance(), 4.5, 0.4);
  EXPECT_NEAR(after.fz, robot_weight, 0.01 * robot_weight);
  EXPECT_EQ(after.external_force, Eigen::Vector3d::Zero());
}

TEST_P(PlantSimulationTest, BoxFallingWithTheRobotExertsNothing) {
  PlantConfig config = Config();
  config.contact.enabled = false;
  config.box.enabled = true;
  config.box.start = 0.0;
  const auto plant = MakePlantSimulation(config);
  plant->SetState(0.0, plant->StandingConfiguration(Stance(), 1.0), Eigen::VectorXd::Zero(12));
  for (int k = 1; k <= 50; ++k) plant->AdvanceTo(k * kTick);
  const PlantState& s = plant->state();
  EXPECT_TRUE(s.box_attached);
  EXPECT_LT(s.external_wrench.norm(), 1e-9);
  EXPECT_LT((s.torso_linear_acceleration - Eigen::Vector3d(0, 0, -kG)).norm(), 1e-9);
}

INSTANTIATE_TEST_SUITE_P(Engines, PlantSimulationTest, ::testing::Values(PlantEngine::kSimbody, PlantEngine::kMujoco),
                         [](const ::testing::TestParamInfo<PlantEngine>& i) { return std::string(PlantEngineName(i.param)); });

}  // namespace
}  // namespace braver
