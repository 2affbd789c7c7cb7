// Physics tests particular to MujocoPlant: agreement with SimbodyPlant in flight, bad configs. What both engines must do (free fall, the gantry drop, momentum from a
// known wrench, accelerations against RobotModel, rope, box, clamping) is in
// tests/plants/plant_simulation_test.cc.
#include "plants/mujoco_plant.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "systems/model/robot_model.h"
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

// The energies are computed on request (not at every step): those of the state just set or
// reached. A pure translation at v: kinetic 1/2 M |v|^2; potential M g z_com.
TEST(MujocoPlantTest, EnergiesAreThoseOfTheCurrentState) {
  PlantConfig config = Mujoco();
  config.contact.enabled = false;
  MujocoPlant plant(config);
  const double mass = plant.model().total_mass();
  Eigen::VectorXd q = plant.StandingConfiguration(Stance(), 0.3);
  Eigen::VectorXd v = Eigen::VectorXd::Zero(12);
  v.segment<3>(3) << 0.4, -0.2, 1.5;  // m/s
  plant.SetState(0.0, q, v);
  EXPECT_NEAR(plant.KineticEnergy(), 0.5 * mass * v.segment<3>(3).squaredNorm(), 1e-12);
  EXPECT_NEAR(plant.PotentialEnergy(), mass * kG * plant.state().com_position.z(), 1e-12);
  // In free flight without torques: ballistic, so at t the CoM is at z0 + vz t - g t^2 / 2.
  const double z0 = plant.state().com_position.z();
  plant.AdvanceTo(0.1);
  EXPECT_NEAR(plant.PotentialEnergy(), mass * kG * plant.state().com_position.z(), 1e-12);
  EXPECT_NEAR(plant.state().com_position.z(), z0 + 1.5 * 0.1 - 0.5 * kG * 0.01, 1e-3);
  const Eigen::Vector3d vc = plant.state().com_velocity;
  EXPECT_NEAR(plant.KineticEnergy(), 0.5 * mass * vc.squaredNorm(), 1e-9);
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

}  // namespace
}  // namespace braver
