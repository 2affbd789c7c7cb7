// Physics tests of MujocoPlant: free fall, the gantry drop (contact forces carry m g), momentum
// from a known wrench, accelerations against RobotModel, agreement with SimbodyPlant in flight,
// rope, box, clamping. The same claims as tests/plants/simbody_plant_test.cc, on MuJoCo.
#include "plants/mujoco_plant.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "plants/robot_model.h"
#include "plants/simbody_plant.h"
#include "systems/framework/input_error.h"
#include "tests/plants/plant_test_util.h"

namespace braver {
namespace {

using namespace braver::testing;  // kG, kTick, Stance, HoldJoints, SumFz, FlyingState, HoldAndAverage

PlantConfig Mujoco() {
  PlantConfig c;
  c.engine = PlantEngine::kMujoco;
  return c;
}

TEST(MujocoPlantTest, FreeFallAcceleratesAtG) {
  MujocoPlant plant(Mujoco());
  const Eigen::VectorXd q = plant.StandingConfiguration(Stance(), 2.0);
  plant.SetState(0.0, q, Eigen::VectorXd::Zero(12));
  for (int k = 1; k <= 150; ++k) plant.AdvanceTo(k * kTick);
  const PlantState& s = plant.state();
  EXPECT_NEAR(s.time, 0.3, 1e-12);
  EXPECT_LT((s.torso_linear_acceleration - Eigen::Vector3d(0, 0, -kG)).norm(), 1e-9);
  EXPECT_LT(s.torso_angular_acceleration.norm(), 1e-9);
  EXPECT_LT((s.com_velocity - Eigen::Vector3d(0, 0, -kG * 0.3)).norm(), 1e-9);
  EXPECT_LT(s.v.tail(6).norm(), 1e-9);
  EXPECT_FALSE(s.in_contact[0]);
  EXPECT_EQ(s.contact_forces[0], Eigen::Vector3d::Zero());
  EXPECT_EQ(s.external_wrench, (Eigen::Matrix<double, 6, 1>::Zero()));
  // Semi-implicit Euler: the height error is g h t / 2 at most.
  EXPECT_NEAR(s.q[2], q[2] - 0.5 * kG * 0.3 * 0.3, 0.5 * kG * 0.5e-3 * 0.3 + 1e-12);
  EXPECT_EQ(plant.steps_taken(), 600);
}

TEST(MujocoPlantTest, RungeKutta4FallsExactly) {
  PlantConfig config = Mujoco();
  config.integrator.kind = PlantIntegrator::kRungeKutta4;
  MujocoPlant plant(config);
  const Eigen::VectorXd q = plant.StandingConfiguration(Stance(), 2.0);
  plant.SetState(0.0, q, Eigen::VectorXd::Zero(12));
  for (int k = 1; k <= 150; ++k) plant.AdvanceTo(k * kTick);
  EXPECT_NEAR(plant.state().q[2], q[2] - 0.5 * kG * 0.3 * 0.3, 1e-9);
}

// The drop of `braver run drop`: 2 cm above the ground on the vertical gantry, legs held.
TEST(MujocoPlantTest, DropOnTheGantryTheFeetCarryItsWeight) {
  PlantConfig config = Mujoco();
  config.gantry = Gantry::kVerticalOnly;
  config.initial_joint_positions = Stance();
  MujocoPlant plant(config);
  plant.SetState(0.0, plant.StandingConfiguration(Stance(), 0.02), Eigen::VectorXd::Zero(12));
  EXPECT_FALSE(plant.state().in_contact[0]);
  const Means m = HoldAndAverage(&plant, Stance(), 2.5, 0.5);
  const PlantState& s = plant.state();
  const double weight = s.mass * kG;
  std::printf("MuJoCo drop: sum of contact forces %.4f N (mean of the last 0.5 s), m g %.4f N, foot height %.2e m\n",
              m.fz, weight, s.contact_points[0].z());
  EXPECT_NEAR(m.fz, weight, 0.01 * weight);
  EXPECT_NEAR(SumFz(s), weight, 0.01 * weight);
  EXPECT_TRUE(s.in_contact[0]);
  EXPECT_TRUE(s.in_contact[1]);
  EXPECT_GT(s.contact_forces[0].z(), 0.3 * weight);
  EXPECT_GT(s.contact_forces[1].z(), 0.3 * weight);
  EXPECT_LT(s.v.norm(), 0.05);
  EXPECT_NEAR(s.contact_points[0].z(), 0.0, 2e-3);
  EXPECT_NEAR(s.torso_position.x(), 0.0, 1e-12);
  EXPECT_TRUE(s.torso_rotation.isApprox(Eigen::Matrix3d::Identity(), 1e-12));
}

TEST(MujocoPlantTest, FixedGantryHoldsTheTorso) {
  PlantConfig config = Mujoco();
  config.gantry = Gantry::kFixedTorso;
  config.initial_torso_height = 0.8;
  MujocoPlant plant(config);
  for (int k = 1; k <= 100; ++k) plant.AdvanceTo(k * kTick);
  const PlantState& s = plant.state();
  EXPECT_EQ(s.torso_position, Eigen::Vector3d(0, 0, 0.8));
  EXPECT_EQ(s.v.head<6>(), (Eigen::Matrix<double, 6, 1>::Zero()));
  EXPECT_GT(s.v.tail(6).norm(), 0.1);
}

TEST(MujocoPlantTest, ExternalWrenchChangesMomentumAsExpected) {
  PlantConfig config = Mujoco();
  config.gravity = false;
  config.contact.enabled = false;
  config.integrator.kind = PlantIntegrator::kRungeKutta4;
  config.integrator.max_step = 1e-4;
  MujocoPlant plant(config);
  RobotModel model(plant.model(), 0.0);
  Eigen::VectorXd q, v;
  FlyingState(plant, 5, &q, &v);
  plant.SetState(0.0, q, v);
  const Eigen::Vector3d force(3.0, -2.0, 5.0), torque(0.4, -0.3, 0.2);
  plant.SetExternalWrench(force, torque);
  plant.AdvanceTo(0.0);
  model.Update(plant.state().q, plant.state().v);
  const Eigen::Matrix<double, 6, 1> h0 = model.centroidal_momentum();
  Eigen::Vector3d angular_impulse = Eigen::Vector3d::Zero();
  Eigen::Matrix<double, 6, 1> w_prev = plant.state().external_wrench;
  const double dt = 0.5e-3;
  for (int k = 1; k <= 400; ++k) {
    plant.AdvanceTo(k * dt);
    const Eigen::Matrix<double, 6, 1>& w = plant.state().external_wrench;
    angular_impulse += 0.5 * dt * (w.tail<3>() + w_prev.tail<3>());
    w_prev = w;
  }
  EXPECT_LT((plant.state().external_wrench.head<3>() - force).norm(), 1e-12);
  model.Update(plant.state().q, plant.state().v);
  const Eigen::Matrix<double, 6, 1> dh = model.centroidal_momentum() - h0;
  std::printf("MuJoCo momentum change: linear %.3e, angular %.3e (relative error)\n",
              (dh.tail<3>() - force * 0.2).norm() / (force * 0.2).norm(),
              (dh.head<3>() - angular_impulse).norm() / angular_impulse.norm());
  EXPECT_LT((dh.tail<3>() - force * 0.2).norm(), 1e-7 * (force * 0.2).norm());
  EXPECT_LT((dh.head<3>() - angular_impulse).norm(), 1e-5 * angular_impulse.norm());
}

// MuJoCo's v_dot against our own CRBA/RNEA: v_dot = M^-1 (S' tau + J' F - h).
TEST(MujocoPlantTest, TorsoAccelerationsMatchRobotModel) {
  PlantConfig config = Mujoco();
  config.contact.enabled = false;
  MujocoPlant plant(config);
  RobotModel model(plant.model());
  std::mt19937 gen(99);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::VectorXd q, v;
    FlyingState(plant, 100 + trial, &q, &v);
    Eigen::VectorXd tau(6);
    for (int i = 0; i < 6; ++i) tau[i] = 5.0 * n(gen);
    const Eigen::Vector3d force(n(gen), n(gen), n(gen)), torque(n(gen), n(gen), n(gen));
    plant.SetJointTorques(tau);
    plant.SetExternalWrench(force, torque);
    plant.SetState(0.0, q, v);
    model.Update(plant.state().q, plant.state().v);
    Eigen::VectorXd generalized = Eigen::VectorXd::Zero(12);
    generalized.tail(6) = tau;
    const Eigen::Vector3d r = plant.state().torso_rotation * plant.model().bodies()[0].inertial.com;
    generalized.head<3>() = torque + r.cross(force);
    generalized.segment<3>(3) = force;
    const Eigen::VectorXd vdot = model.mass_matrix().ldlt().solve(generalized - model.bias_forces());
    const PlantState& s = plant.state();
    const double scale = vdot.head<6>().cwiseAbs().maxCoeff();
    EXPECT_LT((s.torso_angular_acceleration - vdot.head<3>()).norm(), 1e-9 * scale) << trial;
    EXPECT_LT((s.torso_linear_acceleration - vdot.segment<3>(3)).norm(), 1e-9 * scale) << trial;
  }
}

// Both engines integrate the same dynamics: from one flying state with the same torques and
// wrench, RK4 at 0.1 ms on each, the states after 0.2 s agree to 1e-6. At the run-time setting
// (0.5 ms semi-explicit Euler on each) the difference is the integrators' first-order error.
TEST(MujocoPlantTest, AgreesWithSimbodyInFlight) {
  auto run = [](PlantEngine engine, PlantIntegrator integrator, double step, int seed, Eigen::VectorXd* q_end,
                Eigen::VectorXd* v_end) {
    PlantConfig config;
    config.engine = engine;
    config.contact.enabled = false;
    config.integrator.kind = integrator;
    config.integrator.max_step = step;
    const std::unique_ptr<PlantSimulation> plant = MakePlantSimulation(config);
    Eigen::VectorXd q, v;
    FlyingState(*plant, seed, &q, &v);
    plant->SetState(0.0, q, v);
    Eigen::VectorXd tau(6);
    tau << 0.2, -0.3, 0.15, -0.1, 0.25, -0.2;  // N m: the light legs stay below ~10 rad/s
    plant->SetJointTorques(tau);
    plant->SetExternalWrench(Eigen::Vector3d(4.0, -3.0, 6.0), Eigen::Vector3d(0.3, 0.2, -0.4));
    for (int k = 1; k <= 100; ++k) plant->AdvanceTo(k * kTick);
    *q_end = plant->state().q;
    *v_end = plant->state().v;
  };
  for (int seed : {7, 8, 9}) {
    Eigen::VectorXd qs, vs, qm, vm;
    run(PlantEngine::kSimbody, PlantIntegrator::kRungeKutta4, 1e-4, seed, &qs, &vs);
    run(PlantEngine::kMujoco, PlantIntegrator::kRungeKutta4, 1e-4, seed, &qm, &vm);
    const double dq = (qs - qm).cwiseAbs().maxCoeff(), dv = (vs - vm).cwiseAbs().maxCoeff();
    run(PlantEngine::kSimbody, PlantIntegrator::kSemiExplicitEuler, 5e-4, seed, &qs, &vs);
    run(PlantEngine::kMujoco, PlantIntegrator::kSemiExplicitEuler, 5e-4, seed, &qm, &vm);
    const double eq = (qs - qm).cwiseAbs().maxCoeff(), ev = (vs - vm).cwiseAbs().maxCoeff();
    std::printf("flight 0.2 s, seed %d: RK4 0.1 ms max |q_S - q_M| %.2e, |v_S - v_M| %.2e; "
                "Euler 0.5 ms %.2e, %.2e\n", seed, dq, dv, eq, ev);
    EXPECT_LT(dq, 1e-6);
    EXPECT_LT(dv, 1e-6);
    // Both are symplectic Euler (v first, then q with the new v); they differ in the quaternion
    // update (Simbody: q += h N(q) u, renormalized; MuJoCo: the exact rotation of h omega).
    EXPECT_LT(eq, 1e-7);
    EXPECT_LT(ev, 1e-7);
  }
}

TEST(MujocoPlantTest, TorquesAreClampedToEffortLimits) {
  MujocoPlant plant(Mujoco());
  Eigen::VectorXd tau(6);
  tau << 100, -100, 39, -39, 41, 0;
  plant.SetJointTorques(tau);
  plant.AdvanceTo(kTick);
  Eigen::VectorXd expected(6);
  expected << 40, -40, 39, -39, 40, 0;
  EXPECT_EQ(plant.state().joint_torques, expected);
  EXPECT_THROW(plant.SetJointTorques(Eigen::VectorXd::Zero(5)), std::invalid_argument);
}

TEST(MujocoPlantTest, SetStateRoundTripAndStanding) {
  PlantConfig config = Mujoco();
  config.initial_joint_positions = Stance();
  MujocoPlant plant(config);
  EXPECT_NEAR(plant.state().q[2], 0.3597 + 0.022, 1e-4);
  EXPECT_NEAR(plant.state().contact_points[0].z(), 0.0, 1e-12);
  Eigen::VectorXd q, v;
  FlyingState(plant, 3, &q, &v);
  plant.SetState(1.5, q, v);
  EXPECT_EQ(plant.time(), 1.5);
  EXPECT_LT((plant.state().q - q).norm(), 1e-14);
  EXPECT_LT((plant.state().v - v).norm(), 1e-14);
  EXPECT_THROW(plant.AdvanceTo(1.0), std::invalid_argument);
}

TEST(MujocoPlantTest, BadConfigIsAnInputError) {
  PlantConfig config = Mujoco();
  config.integrator.kind = PlantIntegrator::kRungeKuttaMerson;
  try {
    MujocoPlant plant(config);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("RungeKuttaMerson"));
  }
  PlantConfig soft = Mujoco();
  soft.mujoco.timeconst = 0.0;
  EXPECT_THROW(MujocoPlant plant(soft), InputError);
  EXPECT_THROW(ParsePlantEngine("bullet"), InputError);
  EXPECT_EQ(ParsePlantEngine("mujoco"), PlantEngine::kMujoco);
}

// ---- Props ----

TEST(MujocoPlantTest, RopeIsSlackAtRestLength) {
  PlantConfig config = Mujoco();
  config.gantry = Gantry::kFixedTorso;
  config.cart.enabled = true;
  config.initial_joint_positions = Stance();
  MujocoPlant plant(config);
  const Eigen::Vector3d cart0 = plant.state().cart_position;
  EXPECT_NEAR(plant.state().rope_length, config.cart.rope_rest_length, 1e-12);
  EXPECT_LT(cart0.x(), -0.1);
  double worst = 0.0;
  for (int k = 1; k <= 250; ++k) {
    plant.AdvanceTo(k * kTick);
    worst = std::max(worst, plant.state().rope_tension);
  }
  EXPECT_LT(worst, 1e-9);
  EXPECT_LT((plant.state().cart_position - cart0).norm(), 1e-9);
  EXPECT_LT(plant.state().external_wrench.norm(), 1e-8);
}

TEST(MujocoPlantTest, RopePullsOnlyWhenStretched) {
  PlantConfig config = Mujoco();
  config.gantry = Gantry::kFixedTorso;
  config.cart.enabled = true;
  config.cart.friction = 0.0;
  config.cart.initial_distance = config.cart.rope_rest_length + 0.02;
  config.initial_joint_positions = Stance();
  MujocoPlant plant(config);
  const PlantState& s = plant.state();
  const double stretch = s.rope_length - config.cart.rope_rest_length;
  ASSERT_GT(stretch, 0.02);
  EXPECT_NEAR(s.rope_tension, config.cart.rope_stiffness * stretch, 1e-9);
  const Eigen::Vector3d towards_cart = (s.cart_position - s.torso_position - config.cart.torso_attachment).normalized();
  EXPECT_LT((s.external_wrench.head<3>() - s.rope_tension * towards_cart).norm(), 1e-9);
  bool was_slack = false;
  for (int k = 1; k <= 500; ++k) {
    HoldJoints(&plant, Stance(), k * kTick);
    const PlantState& o = plant.state();
    if (o.rope_tension > 0.0) {
      EXPECT_GT(o.rope_length, config.cart.rope_rest_length) << "t = " << o.time;
    }
    if (o.rope_length <= config.cart.rope_rest_length) {
      EXPECT_EQ(o.rope_tension, 0.0);
      was_slack = true;
    }
  }
  EXPECT_TRUE(was_slack);
}

TEST(MujocoPlantTest, BoxAddsItsWeightDuringItsWindowOnly) {
  PlantConfig config = Mujoco();
  config.gantry = Gantry::kVerticalOnly;
  config.initial_joint_positions = Stance();
  config.box.enabled = true;
  config.box.start = 1.5;
  config.box.duration = 1.5;
  MujocoPlant plant(config);
  const double robot_weight = plant.state().mass * kG;
  const double box_weight = config.box.mass * kG;
  const Means before = HoldAndAverage(&plant, Stance(), 1.4, 0.4);
  EXPECT_FALSE(plant.state().box_attached);
  EXPECT_EQ(plant.state().external_wrench, (Eigen::Matrix<double, 6, 1>::Zero()));
  EXPECT_NEAR(before.fz, robot_weight, 0.01 * robot_weight);
  HoldJoints(&plant, Stance(), 1.5);
  EXPECT_TRUE(plant.state().box_attached);
  const Means during = HoldAndAverage(&plant, Stance(), 2.9, 0.4);
  const PlantState& s = plant.state();
  EXPECT_NEAR(during.fz, robot_weight + box_weight, 0.01 * (robot_weight + box_weight));
  EXPECT_NEAR(during.external_force.z(), -box_weight, 0.01 * box_weight);
  EXPECT_NEAR(s.external_wrench[2], -box_weight, 0.05 * box_weight);
  const Eigen::Vector3d box = s.torso_position + s.torso_rotation * config.box.center;
  const Eigen::Vector3d torque = (box - s.com_position).cross(Eigen::Vector3d(0, 0, -box_weight));
  EXPECT_LT((s.external_wrench.tail<3>() - torque).norm(), 0.05 * box_weight * 0.05);
  HoldJoints(&plant, Stance(), 3.0);
  EXPECT_FALSE(plant.state().box_attached);
  EXPECT_EQ(plant.state().external_wrench, (Eigen::Matrix<double, 6, 1>::Zero()));
  const Means after = HoldAndAverage(&plant, Stance(), 4.5, 0.4);
  EXPECT_NEAR(after.fz, robot_weight, 0.01 * robot_weight);
}

TEST(MujocoPlantTest, BoxFallingWithTheRobotExertsNothing) {
  PlantConfig config = Mujoco();
  config.contact.enabled = false;
  config.box.enabled = true;
  config.box.start = 0.0;
  MujocoPlant plant(config);
  plant.SetState(0.0, plant.StandingConfiguration(Stance(), 1.0), Eigen::VectorXd::Zero(12));
  for (int k = 1; k <= 50; ++k) plant.AdvanceTo(k * kTick);
  const PlantState& s = plant.state();
  EXPECT_TRUE(s.box_attached);
  EXPECT_LT(s.external_wrench.norm(), 1e-9);
  EXPECT_LT((s.torso_linear_acceleration - Eigen::Vector3d(0, 0, -kG)).norm(), 1e-9);
}

}  // namespace
}  // namespace braver
