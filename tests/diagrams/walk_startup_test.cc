// Closed-loop start-up under load (issue 13): every acceptance disturbance of the walking tests
// already present at t = 0 (forces, a roll torque, the cart, the box), and BRAVER starts and
// walks, with compensation off and on, on the short stand (gait start_s 0.1, left first). The
// default gait (3 N forward from t = 0, standing 0.3 s, right leg first) falls at its first steps
// (0.9 s): standing on two point feet side by side the CoM diverges as an inverted pendulum
// (gait_scheduler.h); the last test checks that, so the test sees the mechanism it guards against.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "diagrams/walk_loop.h"
#include "diagrams/walk_run.h"
#include "plants/disturbance_spec.h"

namespace braver {
namespace {

struct StartCase {
  std::string disturbance;  // DisturbanceSpec, or "" for none
  std::string load;         // load spec, or "" for none
  bool compensation;
};

std::string Name(const StartCase& c) {
  std::string n = c.disturbance.empty() ? c.load : c.disturbance;
  for (char& ch : n) ch = std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
  return n + (c.compensation ? "_compensated" : "_uncompensated");
}

WalkOptions StartOptions(const StartCase& c, double duration) {
  WalkOptions o;
  o.speed = 0.05;
  o.duration_s = duration;
  o.compensation = c.compensation;
  o.controller.gait.start_s = 0.1;
  o.controller.gait.first_leg = 0;
  if (!c.disturbance.empty()) o.disturbances = DisturbanceSpec::ParseAll({c.disturbance});
  if (!c.load.empty()) ApplyLoadSpec(c.load, &o.plant);
  return o;
}

class StartUnderLoad : public ::testing::TestWithParam<StartCase> {};

TEST_P(StartUnderLoad, StartsAndWalksTenSeconds) {
  const WalkResult r = RunWalk(StartOptions(GetParam(), 10.0));
  const WalkSummary& s = r.summary;
  ASSERT_FALSE(s.fell) << s.reason << " at " << s.fall_time_s << " s";
  // It walks forward (the cart drags it back: at least a third of the command) and stays upright.
  EXPECT_GT(s.mean_speed_x, 0.05 / 3.0);
  EXPECT_LT(s.mean_speed_x, 0.05 + 0.1);
  EXPECT_LE(s.max_abs_roll, 0.2);
  EXPECT_LE(s.max_abs_pitch, 0.2);
  EXPECT_LE(s.height_initial - s.height_min, 0.05);
  EXPECT_EQ(s.qp_failures, 0);
}

INSTANTIATE_TEST_SUITE_P(
    FromTimeZero, StartUnderLoad,
    ::testing::Values(StartCase{"force:x:step:amp=3", "", false}, StartCase{"force:x:step:amp=3", "", true},
                      StartCase{"force:x:step:amp=-3", "", false}, StartCase{"force:x:step:amp=6", "", true},
                      StartCase{"force:y:step:amp=10", "", false}, StartCase{"force:y:step:amp=-10", "", true},
                      StartCase{"torque:x:sine:amp=2.5:period=2", "", false},
                      StartCase{"torque:x:sine:amp=2.5:period=2", "", true}, StartCase{"", "cart", false},
                      StartCase{"", "cart", true}, StartCase{"", "box:start=0", false}, StartCase{"", "box:start=0", true}),
    [](const ::testing::TestParamInfo<StartCase>& info) { return Name(info.param); });

// The mechanism: with the default start (standing 0.3 s, right leg first) the same 3 N forward
// force from t = 0 topples the robot within its first steps.
TEST(StartUnderLoad, DefaultLongStandFallsUnderThreeNewtonsForward) {
  WalkOptions o = StartOptions({"force:x:step:amp=3", "", false}, 3.0);
  o.controller.gait = GaitConfig{};
  const WalkResult r = RunWalk(o);
  EXPECT_TRUE(r.summary.fell);
  EXPECT_LT(r.summary.fall_time_s, 2.0);
}

}  // namespace
}  // namespace braver
