// BraverPlant as a block: a diverging simulation stops with a reason instead of throwing or
// handing NaN downstream (non-finite inputs, a failed integrator step, a non-finite state).
#include "plants/braver_plant.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <limits>

namespace braver {
namespace {

using ::testing::HasSubstr;
using V6 = Eigen::Matrix<double, 6, 1>;

// The plant driven directly through a Context: inputs held in members, one Update per 2 ms.
struct Rig {
  static PlantConfig Config() {
    PlantConfig c;
    c.initial_joint_positions = BraverNominalStance();
    return c;
  }
  BraverPlant plant{"plant", Config(), 2e-3};
  double time = 0.0;
  V6 tau = V6::Zero(), wrench = V6::Zero();
  Context ctx{plant, &time};
  Rig() {
    ctx.set_input_source(plant.tau().index, &tau);
    ctx.set_input_source(plant.wrench().index, &wrench);
    plant.Initialize(ctx);
  }
  void Step(int n) {
    for (int k = 0; k < n; ++k) {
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

}  // namespace
}  // namespace braver
