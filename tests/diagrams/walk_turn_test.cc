// Closed-loop turning (issue 13): BRAVER has no hip yaw, so a commanded yaw rate (the third entry
// of the controller's command, integrated into the trunk planner's heading reference) is tracked
// through the stance forces' yaw moment and the feet stepping in the turning heading frame. Both
// ends of the range `--yaw-rate` accepts and a slow turn, stepping forward at 0.05 m/s (world x):
// the mean yaw rate after the first 2 s (measured within 1 % of the command at 0.1-3 rad/s).
#include <gtest/gtest.h>

#include <cmath>

#include "diagrams/walk_loop.h"
#include "diagrams/walk_run.h"

namespace braver {
namespace {

// Mean yaw rate (rad/s) over [t0, end] from the logged yaw, unwrapped.
double MeanYawRate(const WalkResult& r, double t0) {
  const auto t = r.loop.log->Series(r.log_context(), "t"), yaw = r.loop.log->Series(r.log_context(), "yaw");
  double unwrapped = yaw[0], start = 0.0, t_start = -1.0;
  for (size_t i = 1; i < t.size(); ++i) {
    unwrapped += std::remainder(yaw[i] - yaw[i - 1], 2 * M_PI);
    if (t_start < 0.0 && t[i] >= t0) {
      t_start = t[i];
      start = unwrapped;
    }
  }
  return (unwrapped - start) / (t.back() - t_start);
}

class YawRate : public ::testing::TestWithParam<double> {};

TEST_P(YawRate, IsTrackedWhileWalking) {
  WalkOptions o;
  o.speed = 0.05;
  o.yaw_rate = GetParam();
  o.duration_s = 5.0;
  const WalkResult r = RunWalk(o);
  ASSERT_FALSE(r.summary.fell) << r.summary.reason << " at " << r.summary.fall_time_s << " s";
  const double rate = MeanYawRate(r, 2.0);
  std::printf("yaw rate command %.2f rad/s: mean %.4f rad/s after 2 s\n", o.yaw_rate, rate);
  EXPECT_NEAR(rate, o.yaw_rate, 0.05 * std::abs(o.yaw_rate));
  EXPECT_LE(r.summary.max_abs_roll, 0.1);
  EXPECT_LE(r.summary.max_abs_pitch, 0.1);
  EXPECT_EQ(r.summary.qp_failures, 0);
}

INSTANTIATE_TEST_SUITE_P(AcceptedRange, YawRate, ::testing::Values(0.5, -kMaxYawRate, kMaxYawRate));

}  // namespace
}  // namespace braver
