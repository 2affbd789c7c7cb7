// BraverPlant as a block: a diverging simulation stops with a reason instead of throwing or
// handing NaN downstream (non-finite inputs, a failed integrator step, a non-finite state).
#include "plants/braver_plant.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>

#include "tests/allocation_counter.h"

namespace braver {
namespace {

using ::testing::HasSubstr;
using V6 = Eigen::Matrix<double, 6, 1>;

// The plant driven directly through a Context: inputs held in members, one Update per 2 ms.
struct Rig {
  static PlantConfig Config(Gantry gantry) {
    PlantConfig c;
    c.initial_joint_positions = BraverNominalStance();
    c.gantry = gantry;
    return c;
  }
  explicit Rig(Gantry gantry = Gantry::kNone) : plant("plant", Config(gantry), 2e-3) {
    ctx.set_input_source(plant.tau().index, &tau);
    ctx.set_input_source(plant.wrench().index, &wrench);
    plant.Initialize(ctx);
  }
  BraverPlant plant;
  double time = 0.0;
  V6 tau = V6::Zero(), wrench = V6::Zero();
  Context ctx{plant, &time};
  // With `hold`, tau = hold_bias + 60 (q_nominal - q) - 1 qd on the joints (the drop scenario's
  // stance PD), so that the robot stands.
  bool hold = false;
  V6 hold_bias = V6::Zero();
  void Step(int n) {
    for (int k = 0; k < n; ++k) {
      if (hold) {
        const PlantState& x = plant.plant(ctx).state();
        tau = hold_bias + 60.0 * (BraverNominalStance() - x.q.tail<6>()) - 1.0 * x.v.tail<6>();
      }
      plant.Update(ctx);
      time += 2e-3;
    }
  }
};

TEST(BraverPlant, ANonFiniteInputStopsTheSimulationWithItsName) {
  Rig r;
  r.Step(5);
  EXPECT_EQ(r.plant.Divergence(r.ctx), "");
  const double t_before = r.plant.plant(r.ctx).time();
  r.wrench[1] = std::numeric_limits<double>::quiet_NaN();
  r.Step(3);
  EXPECT_THAT(r.plant.Divergence(r.ctx), HasSubstr("at t = 0.0100 s the external wrench input is not finite"));
  EXPECT_EQ(r.plant.plant(r.ctx).time(), t_before);  // integrated no further
  EXPECT_TRUE(r.plant.plant(r.ctx).state().q.allFinite());

  Rig s;
  s.tau[4] = std::numeric_limits<double>::infinity();
  s.Step(1);
  EXPECT_THAT(s.plant.Divergence(s.ctx), HasSubstr("at t = 0.0000 s the joint torque input is not finite"));
  // A fresh Initialize (a new run from the same context) clears it.
  s.tau.setZero();
  s.time = 0.0;
  s.plant.Initialize(s.ctx);
  s.Step(2);
  EXPECT_EQ(s.plant.Divergence(s.ctx), "");
}

// An absurd push (1e12 N on 8.6 kg: 1e11 m/s^2) makes the physics diverge within the pulse; a
// hard but physical one (600 N, ten times the demo's push) does not.
TEST(BraverPlant, AnAbsurdPushDivergesWithTheTimeAndTheWrench) {
  Rig r;
  r.Step(5);
  r.wrench[0] = 1e12;
  r.Step(50);  // 0.1 s
  const std::string why = r.plant.Divergence(r.ctx);
  EXPECT_THAT(why, HasSubstr("at t = "));
  EXPECT_THAT(why, HasSubstr("external force |f| = 1e+12 N"));
  EXPECT_EQ(why.find('\n'), std::string::npos) << why;

  Rig control;
  control.Step(5);
  control.wrench[0] = 600.0;
  control.Step(50);
  EXPECT_EQ(control.plant.Divergence(control.ctx), "");
  EXPECT_TRUE(control.plant.plant(control.ctx).state().v.allFinite());
}

// The plant's 2 ms step on the tick path, standing on a vertical gantry under the stance PD.
// Simbody's forward dynamics (realize(Acceleration): calcTreeForwardDynamicsOperator) builds
// temporary SimTK::Vectors on the heap (a handle and its data) inside the library, 11 per 2 ms
// step as measured here (4 semi-explicit Euler steps and the outputs' accelerations); none are
// ours. Asserted: the same count in every stretch of the run (no growth) and at most 12.
TEST(BraverPlant, AllocatesOnlySimbodysTemporariesPerStep) {
  test::ExpectCounterSeesEveryAllocator();
  Rig r(Gantry::kVerticalOnly);
  r.hold = true;
  r.Step(50);  // warm-up: contact made, every cache sized
  long halves[2];
  for (long& count : halves) {
    const long before = test::AllocationCount();
    for (int k = 0; k < 250; ++k) {
      r.hold_bias.setConstant(2.0 * std::sin(0.05 * k));
      r.wrench[1] = 5.0 * std::cos(0.02 * k);
      r.Step(1);
    }
    count = test::AllocationCount() - before;
  }
  std::printf("[ measured ] heap allocations per 2 ms plant step (inside Simbody's forward dynamics): %.2f, then %.2f\n",
              halves[0] / 250.0, halves[1] / 250.0);
  EXPECT_EQ(halves[0], halves[1]);
  EXPECT_LE(halves[1], 250 * 12);
  EXPECT_EQ(r.plant.Divergence(r.ctx), "");
  EXPECT_GT(r.plant.plant(r.ctx).state().q[2], 0.3);  // still standing
}

}  // namespace
}  // namespace braver
