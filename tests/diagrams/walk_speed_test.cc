// Closed-loop speed range (issue 13): the ends of the range `--speed` accepts (-1.1 and 1.1 m/s)
// walk 20 s from a standing start, and speed profiles with accelerations forward and backward,
// up to the top speed and down through 0 to the bottom one, are tracked.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "diagrams/walk_loop.h"
#include "diagrams/walk_run.h"
#include "tests/test_time.h"

namespace braver {
namespace {

// Mean forward velocity over [t0, t1) from the logged torso position (m/s).
double MeanVx(const WalkResult& r, double t0, double t1) {
  const auto t = r.loop.log->Series(r.log_context(), "t"), x = r.loop.log->Series(r.log_context(), "base_x");
  const auto i0 = std::lower_bound(t.begin(), t.end(), t0) - t.begin(), i1 = std::lower_bound(t.begin(), t.end(), t1) - t.begin();
  return (x[i1] - x[i0]) / (t[i1] - t[i0]);
}

// A 20 s walk along `profile` (t:v knots); fails the test if it fell.
WalkResult WalkProfile(const char* profile) {
  WalkOptions o;
  o.speed_profile = ParseSpeedProfile(profile, kMinWalkSpeed, kMaxWalkSpeed);
  o.duration_s = 20.0;
  WalkResult r = RunWalk(o);
  EXPECT_FALSE(r.summary.fell) << r.summary.reason << " at " << r.summary.fall_time_s << " s";
  return r;
}

class RangeEnd : public ::testing::TestWithParam<double> {};

// The command is limited to 0.3 m/s^2 (1.1 m/s at ~3.7 s): the speed is judged from 5 s on.
TEST_P(RangeEnd, WalksTwentySecondsFromAStepCommand) {
  WalkOptions o;
  o.speed = GetParam();
  o.duration_s = test::TestDuration(20.0, 9.0);  // sanitizers: shorter
  const WalkResult r = RunWalk(o);
  ASSERT_FALSE(r.summary.fell) << r.summary.reason << " at " << r.summary.fall_time_s << " s";
  std::printf("step command %.2f m/s: mean speed %.3f m/s over the walk, %.3f m/s from 5 s\n", o.speed,
              r.summary.mean_speed_x, MeanVx(r, 5.0, o.duration_s - 0.1));
  EXPECT_NEAR(MeanVx(r, 5.0, o.duration_s - 0.1), o.speed, 0.06);
  EXPECT_LE(r.summary.max_abs_pitch, 0.2);
  EXPECT_EQ(r.summary.qp_failures, 0);
}

INSTANTIATE_TEST_SUITE_P(Accepted, RangeEnd, ::testing::Values(kMinWalkSpeed, kMaxWalkSpeed));

// 0 -> 0.7 m/s over 3 s, held, then down through 0 to -0.5 m/s over 4 s, held, back to 0.
TEST(SpeedProfile, AcceleratesForwardAndBackwardAndTracksEachHold) {
  const WalkResult r = WalkProfile("0:0,3:0.7,8:0.7,12:-0.5,16:-0.5,18:0");
  if (r.summary.fell) return;
  EXPECT_NEAR(MeanVx(r, 5.0, 8.0), 0.7, 0.07);
  EXPECT_NEAR(MeanVx(r, 13.5, 16.0), -0.5, 0.07);
  EXPECT_NEAR(MeanVx(r, 19.0, 19.9), 0.0, 0.1);
  // Distance along the profile: 1.05 + 3.5 + (0.7 - 0.5) / 2 * 4 - 2.0 - 0.5 = 2.45 m.
  EXPECT_LE(r.summary.drift_x_m, 0.3);
  EXPECT_EQ(r.summary.qp_failures, 0);
}

// A profile between the ends of the range and the two holds it is judged on (m/s, s).
struct TwoHolds {
  const char* profile;
  double t0_a, t1_a, v_a;
  double t0_b, t1_b, v_b;
  double tol;  // m/s
};

class TopSpeedProfile : public ::testing::TestWithParam<TwoHolds> {};

TEST_P(TopSpeedProfile, TracksBothHolds) {
  const TwoHolds& c = GetParam();
  const WalkResult r = WalkProfile(c.profile);
  if (r.summary.fell) return;
  EXPECT_NEAR(MeanVx(r, c.t0_a, c.t1_a), c.v_a, c.tol);
  EXPECT_NEAR(MeanVx(r, c.t0_b, c.t1_b), c.v_b, c.tol);
  EXPECT_LE(r.summary.max_abs_pitch, 0.2);
  EXPECT_EQ(r.summary.qp_failures, 0);
}

INSTANTIATE_TEST_SUITE_P(
    Range, TopSpeedProfile,
    ::testing::Values(
        // Up to the top speed and back through 0: 0 -> 1.1 m/s over 3 s (limited to 0.3 m/s^2:
        // 1.1 at ~3.7 s), held to 8 s, then down to -0.5 m/s by 12 s (the limited command gets
        // there at ~13.3 s).
        TwoHolds{"0:0,3:1.1,8:1.1,12:-0.5,20:-0.5", 5.5, 8.0, kMaxWalkSpeed, 14.0, 19.9, -0.5, 0.07},
        // Steeper than the controller's limit (0.3 m/s^2): 0 -> max in 1 s, held, max -> min in
        // 2 s. The limited command reaches 1.1 at ~3.7 s and -1.1 at ~16.3 s, so each hold is
        // judged after the limited command has reached it and the walk has settled.
        TwoHolds{"0:0,1:1.1,9:1.1,11:-1.1,20:-1.1", 6.5, 9.0, kMaxWalkSpeed, 17.5, 19.9, kMinWalkSpeed, 0.08}));

}  // namespace
}  // namespace braver
