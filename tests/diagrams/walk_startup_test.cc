// Closed-loop start-up under load (issue 13), on the shipped controller configuration: every
// acceptance disturbance of the walking tests already present at t = 0 (3 N and 10 N steps
// forward and lateral, a 3 N backward step, the roll sine, the cart, the box), compensation off
// and on, at 0 and 0.3 m/s, and BRAVER starts and walks. A forward load sensed while standing
// starts the gait at 0.1 s (gait_scheduler.h); a test turns that off (load_force 0) and sees 5 N
// forward topple the robot within its first steps, the mechanism it guards against. 10 N forward
// uncompensated and -10 N backward compensated at 0 m/s walk since foot_placement.max_width is
// 0.28 m (they fell at 0.30: 1.0 s and 0.81 s); the known limit, asserted below: -10 N backward
// compensated at 0.3 m/s falls (0.80 s).
#include <gtest/gtest.h>

#include <cctype>
#include <string>
#include <vector>

#include "diagrams/walk_loop.h"
#include "diagrams/walk_run.h"
#include "plants/disturbance_spec.h"
#include "tests/test_time.h"

namespace braver {
namespace {

struct StartCase {
  std::string disturbance;  // DisturbanceSpec, or "" for none
  std::string load;         // load spec, or "" for none
  bool compensation;
  double speed;             // m/s
};

std::string Name(const StartCase& c) {
  std::string n = c.disturbance.empty() ? c.load : c.disturbance;
  n += (c.compensation ? "_compensated_" : "_uncompensated_") + std::to_string(static_cast<int>(c.speed * 10)) + "dm_s";
  for (char& ch : n) ch = std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
  return n;
}

WalkOptions StartOptions(const StartCase& c, double duration) {
  WalkOptions o;
  o.speed = c.speed;
  o.duration_s = duration;
  o.compensation = c.compensation;
  if (!c.disturbance.empty()) o.disturbances = DisturbanceSpec::ParseAll({c.disturbance});
  if (!c.load.empty()) ApplyLoadSpec(c.load, &o.plant);
  return o;
}

class StartUnderLoad : public ::testing::TestWithParam<StartCase> {};

TEST_P(StartUnderLoad, StartsAndWalksSixSeconds) {
  const StartCase& c = GetParam();
  const WalkResult r = RunWalk(StartOptions(c, test::TestDuration(6.0, 4.0)));  // sanitizers: shorter
  const WalkSummary& s = r.summary;
  ASSERT_FALSE(s.fell) << s.reason << " at " << s.fall_time_s << " s";
  // It walks at the command (an uncompensated load leaves a speed error that the foot
  // placement's clamped integral cannot remove, largest in the first steps: -10 N backward
  // measured, with the start's sway, -0.295 m/s at 0 m/s and +0.027 m/s at 0.3 m/s over these
  // 6 s, -0.363 and -0.047 m/s over the sanitizer pass's 4 s) and stays upright at its height.
  EXPECT_NEAR(s.mean_speed_x, c.speed, c.compensation ? 0.1 : 0.45);
  EXPECT_LE(s.max_abs_roll, 0.2);
  EXPECT_LE(s.max_abs_pitch, 0.2);
  EXPECT_LE(s.height_initial - s.height_min, 0.05);
  EXPECT_EQ(s.qp_failures, 0);
}

std::vector<StartCase> Cases() {
  std::vector<StartCase> out;
  for (double v : {0.0, 0.3}) {
    for (bool comp : {false, true}) {
      for (const char* d : {"force:x:step:amp=3", "force:x:step:amp=-3", "force:y:step:amp=3", "force:y:step:amp=10",
                            "force:y:step:amp=-10", "torque:x:sine:amp=2.5:period=2"}) {
        out.push_back({d, "", comp, v});
      }
      for (const char* l : {"cart", "box:start=0"}) out.push_back({"", l, comp, v});
    }
    out.push_back({"force:x:step:amp=10", "", true, v});
    out.push_back({"force:x:step:amp=10", "", false, v});
    out.push_back({"force:x:step:amp=-10", "", false, v});
  }
  out.push_back({"force:x:step:amp=-10", "", true, 0.0});
  out.push_back({"force:x:step:amp=-10", "", true, 0.3});  // since the start's sway (below)
  return out;
}

INSTANTIATE_TEST_SUITE_P(FromTimeZero, StartUnderLoad, ::testing::ValuesIn(Cases()),
                         [](const ::testing::TestParamInfo<StartCase>& info) { return Name(info.param); });

// The mechanism: without the load-sensed start (standing 0.3 s, right leg first whatever the
// load) a 5 N forward force from t = 0 topples the robot within its first steps (measured 0.86 s;
// 3 N walks since foot_placement.max_width is 0.28 m, it fell at 0.30); with it the same walk stands.
TEST(StartUnderLoad, WithoutTheSensedStartFiveNewtonsForwardFall) {
  WalkOptions o = StartOptions({"force:x:step:amp=5", "", false, 0.0}, 3.0);
  EXPECT_FALSE(RunWalk(o).summary.fell);
  o.controller.gait.load_force = 0.0;
  const WalkResult r = RunWalk(o);
  EXPECT_TRUE(r.summary.fell);
  EXPECT_LT(r.summary.fall_time_s, 2.0);
}

// A known limit before the start's sway (start_sway.h): compensated, -10 N backward at 0.3 m/s
// from t = 0 fell (0.80 s; 0.9 s with max_width 0.30), also with the foot placement's
// external-force shift in full at once (ext_tau 0) and the joint feedback's chatter guard off.
// With the sway it walks (a case of Cases()); without it, it still falls within 2 s.
TEST(StartUnderLoad, TenNewtonsBackwardCompensatedAtWalkingSpeedFallsWithoutTheSway) {
  const StartCase c{"force:x:step:amp=-10", "", true, 0.3};
  WalkOptions o = StartOptions(c, 3.0);
  o.controller.trunk.sway.shift = 0.0;
  o.controller.trunk.sway.speed = 0.0;
  const WalkSummary s = RunWalk(o).summary;
  EXPECT_TRUE(s.fell) << Name(c) << " walks without the sway";
  EXPECT_LT(s.fall_time_s, 2.0);
}

}  // namespace
}  // namespace braver
