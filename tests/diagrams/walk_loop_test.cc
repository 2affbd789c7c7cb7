// Closed-loop acceptance of the walking controller (issue 4), true state, no compensation.
#include "diagrams/walk_loop.h"

#include <gtest/gtest.h>

#include <cstdio>

#include "diagrams/push_recovery.h"
#include "diagrams/walk_run.h"
#include "systems/framework/simulator.h"
#include "tests/allocation_counter.h"
#include "tests/test_time.h"

namespace braver {
namespace {

WalkOptions Options(double speed, double duration) {
  WalkOptions o;
  o.speed = speed;
  o.duration_s = duration;
  return o;
}

TEST(WalkLoop, WalksAtFiveCentimetresPerSecondForThirtySeconds) {
  const WalkResult r = RunWalk(Options(0.05, test::TestDuration(30.0, 10.0)));  // 30 s (sanitizers: shorter)
  const WalkSummary& s = r.summary;
  EXPECT_FALSE(s.fell) << s.reason;
  EXPECT_NEAR(s.mean_speed_x, 0.05, 0.02);
  EXPECT_LE(s.height_max - s.height_initial, 0.03);
  EXPECT_LE(s.height_initial - s.height_min, 0.03);
  EXPECT_LE(s.max_abs_roll, 0.15);
  EXPECT_LE(s.max_abs_pitch, 0.15);
  EXPECT_LE(s.yaw_drift_rad, 0.3);
  EXPECT_EQ(s.qp_failures, 0);
}

TEST(WalkLoop, SteppingInPlaceDriftsLittle) {
  const WalkResult r = RunWalk(Options(0.0, test::TestDuration(30.0, 10.0)));
  EXPECT_FALSE(r.summary.fell) << r.summary.reason;
  EXPECT_LE(r.summary.drift_x_m, 0.25);
  EXPECT_LE(r.summary.lateral_drift_m, 0.25);
}

TEST(WalkLoop, WalksAtThirtyCentimetresPerSecond) {
  const WalkResult r = RunWalk(Options(0.3, test::TestDuration(20.0, 8.0)));
  EXPECT_FALSE(r.summary.fell) << r.summary.reason;
  EXPECT_NEAR(r.summary.mean_speed_x, 0.3, 0.05);
}

// A constant 10 N sideways (world +y) without compensation: the walk is pushed sideways (its
// lateral drift is what compensation removes, tests/diagrams/estimation_loop_test.cc) but keeps
// tracking the commanded forward speed, level and at its height. The step starts at two
// instants half a gait cycle apart (a different stance foot takes it); measured over 20 s and
// 10 s (0.047-0.048 m/s forward, |roll| <= 0.036 rad, |pitch| <= 0.014 rad, height within
// 6.1 mm, yaw 0.011 rad, lateral drift 1.7-2.5 m towards +y), the bounds leave about twice that.
TEST(WalkLoop, ConstantLateralForceOfTenNewtonsKeepsTheForwardSpeedAndTheAttitude) {
  for (const char* start : {"0", "0.2"}) {
    WalkOptions o = Options(0.05, test::TestDuration(20.0, 10.0));
    o.disturbances = DisturbanceSpec::ParseAll({std::string("force:y:step:amp=10:start=") + start});
    const WalkResult r = RunWalk(o);
    const WalkSummary& s = r.summary;
    std::printf("10 N lateral from %s s: mean speed %.4f m/s, lateral drift %.3f m, max |roll| %.4f, |pitch| %.4f rad, height %.4f..%.4f m (initial %.4f), yaw drift %.4f rad\n",
                start, s.mean_speed_x, s.lateral_drift_m, s.max_abs_roll, s.max_abs_pitch, s.height_min, s.height_max,
                s.height_initial, s.yaw_drift_rad);
    ASSERT_FALSE(s.fell) << s.reason;
    EXPECT_NEAR(s.mean_speed_x, 0.05, 0.008) << start;
    EXPECT_LE(s.max_abs_roll, 0.07) << start;
    EXPECT_LE(s.max_abs_pitch, 0.03) << start;
    EXPECT_LE(s.height_initial - s.height_min, 0.012) << start;
    EXPECT_LE(s.height_max - s.height_initial, 0.012) << start;
    EXPECT_LE(s.yaw_drift_rad, 0.03) << start;
    EXPECT_GE(s.lateral_drift_m, 0.5) << start;  // the force does reach the walk
    EXPECT_EQ(s.qp_failures, 0) << start;
  }
}

// A forward push of 75 N for 0.1 s (0.87 m/s of impulse on 8.6 kg): the paper's hardware
// result is recovery within 1.8 s. Lateral pushes are recovered only up to about 40 N for
// 0.1 s (0.47 m/s; 0.66 m/s peak change measured) within 1.8 s: larger ones are survived or not
// depending on the gait phase they hit (the swing leg may be the wrong one), see issue notes.
struct PushCase {
  char axis;
  double amp;
  double min_peak_dv;
};

class Push : public ::testing::TestWithParam<PushCase> {};

TEST_P(Push, RecoversWithinTheHardwareTime) {
  const auto [axis, amp, min_peak] = GetParam();
  // At 5 s, 5 s before the end (sanitizers: whole gait cycles earlier, and 3 s before the end: a
  // 1.8 s recovery and its 1 s hold after the 0.1 s push).
  const double start = test::TestEventTime(5.0, 0.4, 2.0);
  WalkOptions o = Options(0.05, start + test::TestDuration(5.0, 3.0));
  o.disturbances = DisturbanceSpec::ParseAll({std::string("force:") + axis + ":pulse:amp=" + std::to_string(amp) +
                                              ":start=" + std::to_string(start) + ":duration=0.1"});
  const WalkResult r = RunWalk(o);
  ASSERT_FALSE(r.summary.fell) << r.summary.reason;
  const PushRecovery p = AnalyzePush(*r.loop.log, r.log_context(), axis, start, 0.1, axis == 'x' ? 0.05 : 0.0);
  RecordProperty("peak_dv", std::to_string(p.peak_dv));
  RecordProperty("recovery_s", std::to_string(p.recovery_s));
  std::printf("push %c %.0f N: peak dv %.3f m/s, recovered after %.3f s\n", axis, amp, p.peak_dv, p.recovery_s);
  EXPECT_GE(p.peak_dv, min_peak);
  EXPECT_GE(p.recovery_s, 0.0);
  EXPECT_LE(p.recovery_s, 1.8);
}

INSTANTIATE_TEST_SUITE_P(ForwardAndLateral, Push, ::testing::Values(PushCase{'x', 75.0, 0.8}, PushCase{'y', 65.0, 0.8}));

// A point foot catches a push only with the right foot at the right time, so pushes of 0.1 s
// are repeated at eight instants spread over one gait cycle (0.4 s): sideways 65 N (0.76 m/s
// of impulse; peak torso speed change 0.83-1.42 m/s) and forward 60 N (0.70 m/s; peak
// 0.77-1.05 m/s) are recovered at each (forward 65 N falls at two of the eight).
class PushAtEveryPhase : public ::testing::TestWithParam<PushCase> {};

TEST_P(PushAtEveryPhase, IsRecoveredWithinTheHardwareTime) {
  const auto [axis, amp, min_peak] = GetParam();
  const double command = axis == 'x' ? 0.05 : 0.0;
  for (int k = 0; k < 8; ++k) {
    const double start = test::TestEventTime(5.0, 0.4, 2.0) + 0.05 * k;  // sanitizers: earlier, the same phases
    WalkOptions o = Options(0.05, start + test::TestDuration(4.0, 3.0));
    o.disturbances = DisturbanceSpec::ParseAll({std::string("force:") + axis + ":pulse:amp=" + std::to_string(amp) +
                                                ":start=" + std::to_string(start) + ":duration=0.1"});
    const WalkResult r = RunWalk(o);
    ASSERT_FALSE(r.summary.fell) << "push at " << start << " s: " << r.summary.reason;
    const PushRecovery p = AnalyzePush(*r.loop.log, r.log_context(), axis, start, 0.1, command);
    std::printf("push %c %.0f N at %.2f s: peak dv %.3f m/s, recovered after %.3f s\n", axis, amp, start, p.peak_dv, p.recovery_s);
    EXPECT_GE(p.peak_dv, min_peak) << start;
    EXPECT_GE(p.recovery_s, 0.0) << start;
    EXPECT_LE(p.recovery_s, 1.8) << start;
  }
}

INSTANTIATE_TEST_SUITE_P(ForwardAndLateral, PushAtEveryPhase, ::testing::Values(PushCase{'x', 60.0, 0.75}, PushCase{'y', 65.0, 0.8}));

// The whole walking loop (plant, sensors, estimators, controller, telemetry, log) allocates only
// what Simbody's forward dynamics allocates (temporaries inside the library, see
// tests/plants/braver_plant_test.cc; the controller and the estimators allocate nothing, their
// own tests): measured 5000 per simulated second (10 per 2 ms tick); at most that, every second.
TEST(WalkLoop, AllocatesNoMoreThanTheSimbodyPlantDoes) {
  test::ExpectCounterSeesEveryAllocator();
  WalkOptions o = Options(0.1, 6.0);
  o.observers = {"proposed", "gm:10"};
  const WalkLoop loop = BuildWalkLoop(o);
  Simulator sim(*loop.diagram);
  sim.AdvanceTo(1.0);
  for (int s = 2; s <= 6; ++s) {
    const long before = test::AllocationCount();
    sim.AdvanceTo(s);
    const long n = test::AllocationCount() - before;
    std::printf("[ measured ] walking second %d: %ld heap allocations (Simbody's forward dynamics)\n", s, n);
    EXPECT_LE(n, 5000) << "second " << s;
  }
}

TEST(WalkLoop, IpoptBackendWalksThreeSecondsWithTorquesCloseToTheDenseRun) {
  WalkOptions o = Options(0.05, test::TestDuration(3.0, 1.0));  // torques compared over the first
  // second: the sanitizers walk that second only (Ipopt's allocations are slow under ASan)
  const WalkResult dense = RunWalk(o);
  o.qp_solver = "ipopt";
  const WalkResult ipopt = RunWalk(o);
  ASSERT_FALSE(ipopt.summary.fell) << ipopt.summary.reason;
  // Same torques up to the solvers' tolerances, compared over the first second (before the two
  // closed loops' tiny differences grow through the gait).
  const auto& log = *dense.loop.log;
  double max_diff = 0.0;
  for (const auto& name : dense.loop.model->joint_names()) {
    const auto a = log.Series(dense.log_context(), "tau_" + name);
    const auto b = ipopt.loop.log->Series(ipopt.log_context(), "tau_" + name);
    for (size_t k = 0; k < 500 && k < a.size(); ++k) max_diff = std::max(max_diff, std::abs(a[k] - b[k]));
  }
  std::printf("max |tau_dense - tau_ipopt| over the first second: %.3g N m\n", max_diff);
  EXPECT_LT(max_diff, 0.05);
}

}  // namespace
}  // namespace braver
