// Closed-loop fault injection (issue 13, the robustness matrix): every single fault of
// diagrams/sweeps/robustness.yaml at 0.05 m/s, on the true and on the estimated state, walks
// (shortened to 5 s, the faults' windows inside it) and never sends a non-finite or out-of-limit
// torque (checked on the log), except the rows the controller does not survive yet, whose
// mechanism is checked instead (KnownLimits: friction 0.3); the class beyond the matrix's rows
// (FaultClass: slopes of 5 deg in each direction, friction 0.4-0.6); the start sway's mechanism
// (off: friction 0.35 falls); the slip
// detector's mechanism (off: friction 0.5 on the estimated state falls; on the nominal ground it
// never acts); the delay's mechanism (the joint feedback's chatter guard off: 2 ticks fall); a 2-tick actuator delay shifts the applied torques by exactly two samples; on a 3 deg slope the feet's mean force balances gravity, i.e. it has m g cos(s) along
// the slope's normal and m g sin(s) up the slope; the controller keeps the nominal model.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <string>
#include <vector>

#include "diagrams/fault_summary.h"
#include "diagrams/walk_loop.h"
#include "diagrams/walk_run.h"
#include "tests/test_time.h"

namespace braver {
namespace {

struct Fault {
  std::string name;
  std::function<void(WalkOptions*)> apply;
};

// The single faults of robustness.yaml (the same values), as WalkOptions; the windows start at
// 2 s here (4 s in the 20 s sweep) so that a short walk contains them.
std::vector<Fault> SingleFaults() {
  return {
      {"torso_mass_m20", [](WalkOptions* o) { o->plant.model_error.torso_mass_scale = 0.8; }},
      {"torso_mass_p20", [](WalkOptions* o) { o->plant.model_error.torso_mass_scale = 1.2; }},
      {"torso_com_x", [](WalkOptions* o) { o->plant.model_error.torso_com_offset.x() = 0.015; }},
      {"torso_com_y", [](WalkOptions* o) { o->plant.model_error.torso_com_offset.y() = 0.015; }},
      {"leg_inertia_m30", [](WalkOptions* o) { o->plant.model_error.leg_inertia_scale = 0.7; }},
      {"leg_inertia_p30", [](WalkOptions* o) { o->plant.model_error.leg_inertia_scale = 1.3; }},
      {"friction_0_5", [](WalkOptions* o) { o->plant.contact.friction = 0.5; }},
      {"friction_0_35", [](WalkOptions* o) { o->plant.contact.friction = 0.35; }},
      {"stiffness_x0_3", [](WalkOptions* o) { o->plant.contact.stiffness *= 0.3; }},
      {"stiffness_x3", [](WalkOptions* o) { o->plant.contact.stiffness *= 3.0; }},
      {"slope_up", [](WalkOptions* o) { Terrain::ParseSlope("up:3", &o->plant.terrain); }},
      {"slope_down", [](WalkOptions* o) { Terrain::ParseSlope("down:3", &o->plant.terrain); }},
      {"slope_sideways", [](WalkOptions* o) { Terrain::ParseSlope("left:3", &o->plant.terrain); }},
      {"step_up", [](WalkOptions* o) { o->plant.terrain.steps = {{0.1, 0.01}}; }},
      {"step_down", [](WalkOptions* o) { o->plant.terrain.steps = {{0.1, -0.01}}; }},
      {"gyro_bias", [](WalkOptions* o) { o->imu.gyro_bias.setConstant(0.05); }},
      {"accel_bias", [](WalkOptions* o) { o->imu.accel_bias.setConstant(0.2); }},
      {"encoder_noise", [](WalkOptions* o) { o->encoders.position_noise_stddev.setConstant(0.002); o->encoders.seed = 3; }},
      {"encoder_stuck", [](WalkOptions* o) { o->encoder_stuck_joint = 2; o->encoder_stuck_start_s = 2.0; o->encoder_stuck_duration_s = 0.05; }},
      {"imu_lost", [](WalkOptions* o) { o->imu_nan_start_s = 2.0; o->imu_nan_duration_s = 0.02; }},
      {"mahony", [](WalkOptions* o) { o->attitude = "mahony"; }},
      {"torque_limit_60", [](WalkOptions* o) { o->actuators.limit_fraction = 0.6; }},
      {"delay_1", [](WalkOptions* o) { o->actuators.delay_samples = 1; }},
      {"delay_2", [](WalkOptions* o) { o->actuators.delay_samples = 2; }},
      {"torque_noise", [](WalkOptions* o) { o->actuators.noise_stddev = 0.5; o->actuators.seed = 5; }},
  };
}

WalkOptions Walk(double duration) {
  WalkOptions o;
  o.speed = 0.05;
  o.duration_s = duration;
  return o;
}

void ExpectTorquesFiniteAndWithinLimits(const WalkResult& r, const WalkOptions& o, const std::string& what) {
  const FaultSummary f = SummarizeFaults(r.loop, r.log_context(), Terrain(o.plant.terrain), o.actuators.limit_fraction);
  EXPECT_TRUE(f.torques_finite) << what;
  EXPECT_LE(f.max_torque_ratio, 1.0 + 1e-12) << what;
  EXPECT_LE(f.max_applied_torque_ratio, 1.0 + 1e-12) << what;
}

// One fault at 0.05 m/s on the true or the estimated state; the torques are checked on its log.
WalkResult RunFault(const Fault& fault, bool estimated, double duration, std::string* what) {
  WalkOptions o = Walk(duration);
  o.estimated_state = estimated;
  fault.apply(&o);
  WalkResult r = RunWalk(o);
  *what = fault.name + (estimated ? " (estimated state)" : " (true state)");
  ExpectTorquesFiniteAndWithinLimits(r, o, *what);
  return r;
}

class SingleFault : public ::testing::TestWithParam<std::tuple<int, bool>> {};

TEST_P(SingleFault, WalksAtFiveCentimetresPerSecondWithFiniteTorquesWithinLimits) {
  const Fault fault = SingleFaults()[std::get<0>(GetParam())];
  std::string what;
  const WalkResult r = RunFault(fault, std::get<1>(GetParam()), test::TestDuration(5.0, 3.0), &what);
  EXPECT_FALSE(r.summary.fell) << what << ": " << r.summary.reason;
  EXPECT_FALSE(r.summary.diverged) << what << ": " << r.summary.reason;
  EXPECT_EQ(r.summary.qp_failures, 0) << what;
  std::printf("[ measured ] %s: max |roll| %.4f, |pitch| %.4f rad, drift %.3f m\n", what.c_str(), r.summary.max_abs_roll,
              r.summary.max_abs_pitch, r.summary.drift_x_m);
}

INSTANTIATE_TEST_SUITE_P(Matrix, SingleFault, ::testing::Combine(::testing::Range(0, static_cast<int>(SingleFaults().size())), ::testing::Bool()),
                         [](const auto& info) {
                           return SingleFaults()[std::get<0>(info.param)].name + (std::get<1>(info.param) ? "_estimated" : "_truth");
                         });

// The class beyond the matrix's rows at 0.05 m/s on both states (4 s each): slopes of 5 deg up,
// down, left and right (measured 2026-12-15 with 20 s runs of `run walk`: they walk at 0.05 and
// 0.3 m/s on every state but right 5 deg at 0.3 m/s with the Mahony attitude); friction 0.6 with
// the Mahony attitude (fell at 1.18 s before the slip detector), 0.55, 0.45 on the Mahony attitude
// (fell at 0.71 s before the start sway) and 0.4 (fell at 0.7-0.8 s before the start sway; 0.35-0.8
// walk 20 s at both speeds on every state since). 3 ticks of delay are not in the class
// yet: 0.05 m/s walks (ThreeTickDelay... below), 0.3 m/s falls; friction 0.3 falls
// (KnownLimitsLowFriction).
class FaultClass : public ::testing::TestWithParam<std::tuple<int, bool>> {};

std::vector<Fault> ClassFaults() {
  return {
      {"slope_up_5", [](WalkOptions* o) { Terrain::ParseSlope("up:5", &o->plant.terrain); }},
      {"slope_down_5", [](WalkOptions* o) { Terrain::ParseSlope("down:5", &o->plant.terrain); }},
      {"slope_left_5", [](WalkOptions* o) { Terrain::ParseSlope("left:5", &o->plant.terrain); }},
      {"slope_right_5", [](WalkOptions* o) { Terrain::ParseSlope("right:5", &o->plant.terrain); }},
      {"friction_0_4", [](WalkOptions* o) { o->plant.contact.friction = 0.4; }},
      {"friction_0_45_mahony", [](WalkOptions* o) { o->plant.contact.friction = 0.45; o->attitude = "mahony"; }},
      {"friction_0_55", [](WalkOptions* o) { o->plant.contact.friction = 0.55; }},
      {"friction_0_6_mahony", [](WalkOptions* o) { o->plant.contact.friction = 0.6; o->attitude = "mahony"; }},
  };
}

TEST_P(FaultClass, WalksAtFiveCentimetresPerSecond) {
  std::string what;
  const WalkResult r = RunFault(ClassFaults()[std::get<0>(GetParam())], std::get<1>(GetParam()), test::TestDuration(4.0, 3.0), &what);
  ASSERT_FALSE(r.summary.fell) << what << ": " << r.summary.reason;
  EXPECT_EQ(r.summary.qp_failures, 0) << what;
  EXPECT_LE(std::max(r.summary.max_abs_roll, r.summary.max_abs_pitch), 0.15) << what;  // upright
  std::printf("[ measured ] %s: max |roll| %.4f, |pitch| %.4f rad, torso height min %.3f m\n", what.c_str(), r.summary.max_abs_roll,
              r.summary.max_abs_pitch, r.summary.height_min);
}

INSTANTIATE_TEST_SUITE_P(Class, FaultClass, ::testing::Combine(::testing::Range(0, static_cast<int>(ClassFaults().size())), ::testing::Bool()),
                         [](const auto& info) {
                           return ClassFaults()[std::get<0>(info.param)].name + (std::get<1>(info.param) ? "_estimated" : "_truth");
                         });

// The hidden-class case the chatter guard used to tip: a 5 deg slope to the right on the estimated
// state with the Mahony attitude (4 s at 0.05 m/s). The left foot's first touch-down rings its
// knee (E 20-28 (rad/s)^2 at 0.68 s); when a stance leg could latch the soft gains the robot fell
// at 1.05 s. The guard reads only the swing legs now (joint_feedback.h): it does not latch here,
// and the walk equals the one without the guard (same torques to the last bit).
TEST(FaultInjection, RightFiveDegreeSlopeOnTheMahonyAttitudeWalksAndTheGuardStaysOff) {
  WalkOptions o = Walk(test::TestDuration(4.0, 3.0));
  Terrain::ParseSlope("right:5", &o.plant.terrain);
  o.estimated_state = true;
  o.attitude = "mahony";
  const WalkResult r = RunWalk(o);
  ASSERT_FALSE(r.summary.fell) << r.summary.reason;
  EXPECT_EQ(r.summary.qp_failures, 0);
  // The first touch-down rolls the torso by 0.153 rad at 1.25 s (measured), recovered by 2 s; the
  // fall limit is 0.8 rad.
  EXPECT_LE(std::max(r.summary.max_abs_roll, r.summary.max_abs_pitch), 0.25);
  ExpectTorquesFiniteAndWithinLimits(r, o, "right 5 deg, mahony");
  WalkOptions off = o;
  off.controller.joint_feedback.chatter_threshold = 0.0;
  const WalkResult ro = RunWalk(off);
  const FaultSummary a = SummarizeFaults(r.loop, r.log_context(), Terrain(o.plant.terrain), 1.0);
  const FaultSummary b = SummarizeFaults(ro.loop, ro.log_context(), Terrain(o.plant.terrain), 1.0);
  EXPECT_EQ(a.max_torque_ratio, b.max_torque_ratio) << "the guard latched";
  EXPECT_EQ(r.summary.max_abs_roll, ro.summary.max_abs_roll) << "the guard latched";
  std::printf("[ measured ] right 5 deg, mahony: max |roll| %.4f, |pitch| %.4f rad, torso height min %.3f m\n",
              r.summary.max_abs_roll, r.summary.max_abs_pitch, r.summary.height_min);
}

// 3 ticks (6 ms) of actuator delay at 0.05 m/s on the estimated state (4 s): with the joint
// feedback's chatter guard off it falls (0.56 s); with it (joint_feedback.h) it walks since the
// start sway (start_sway.h; before it this fell at 0.75 s while 0.3 m/s walked). At 0.3 m/s 3
// ticks fall now on the true and the estimated state (0.75 s, 0.57 s; a known limit: the
// README's matrix section).
TEST(FaultInjection, ThreeTickDelayWalksAtFiveCentimetresPerSecondOnTheEstimatedState) {
  WalkOptions o = Walk(test::TestDuration(4.0, 3.0));
  o.estimated_state = true;
  o.actuators.delay_samples = 3;
  const WalkResult r = RunWalk(o);
  ASSERT_FALSE(r.summary.fell) << r.summary.reason;
  EXPECT_FALSE(r.summary.diverged) << r.summary.reason;
  EXPECT_EQ(r.summary.qp_failures, 0);
  ExpectTorquesFiniteAndWithinLimits(r, o, "delay 3 at 0.05 m/s");
  o.controller.joint_feedback.chatter_threshold = 0.0;  // no guard: falls
  const WalkResult soft = RunWalk(o);
  EXPECT_TRUE(soft.summary.fell || soft.summary.diverged);
  std::printf("[ measured ] delay 3, 0.05 m/s estimated: max |roll| %.4f, |pitch| %.4f rad; without the guard: fell at %.3f s\n",
              r.summary.max_abs_roll, r.summary.max_abs_pitch, soft.summary.duration_s);
}

// The delay's mechanism: with the joint feedback's chatter guard off (joint_feedback.h) the
// default gains (kp 20/60 N m/rad, kd 0.8/0.5 N m s/rad, stance/swing) and 2 ticks of delay tip
// the robot within 1 s (measured 0.59 s); with it the same walk goes on (SingleFaults' delay_2).
TEST(FaultInjection, TwoTickDelayFallsWithoutTheChatterGuard) {
  WalkOptions o = Walk(3.0);
  o.actuators.delay_samples = 2;
  o.controller.joint_feedback.chatter_threshold = 0.0;
  const WalkResult delayed = RunWalk(o);
  EXPECT_TRUE(delayed.summary.fell);
  EXPECT_LT(delayed.summary.fall_time_s, 1.5);
  ExpectTorquesFiniteAndWithinLimits(delayed, o, "delay 2, no guard");
}

// The start's sway (start_sway.h): before it, friction 0.35 (and 0.4) slid the stance foot at the
// first lift-off on either state (the CoM stood 0.148 m beside it at 0.372 m: a point foot's force
// then needs friction ~0.4) and fell at 0.7-0.8 s (SingleFaults' friction_0_35 walks with it).
// Without the sway it still falls, within 1.5 s.
TEST(FaultInjection, FrictionPointThreeFiveFallsWithoutTheStartSway) {
  for (bool estimated : {false, true}) {
    WalkOptions f = Walk(2.0);
    f.plant.contact.friction = 0.35;
    f.estimated_state = estimated;
    f.controller.trunk.sway.shift = 0.0;
    f.controller.trunk.sway.speed = 0.0;
    const WalkResult r = RunWalk(f);
    EXPECT_TRUE(r.summary.fell) << "friction 0.35 walks without the sway (" << estimated << ")";
    EXPECT_LT(r.summary.duration_s, 1.5);
    ExpectTorquesFiniteAndWithinLimits(r, f, "friction 0.35, no sway");
  }
}

// Where the low-friction class ends (measured 2026-12-15, 20 s `run walk` at 0.05 and 0.3 m/s on
// the three set-ups): 0.35 and above walk; 0.33 falls (0.95-1.0 s) but at 0.3 m/s on the true and
// the estimated state; 0.3 falls on every set-up. The steady gait's feet land w = 0.12 m beside
// the CoM (lateral_offset) with the CoM at 0.37 m: a stance asks ~0.33 of the ground at its ends,
// and the slip-narrowed clamp (max_width_slip 0.135 m) does not go below that. When 0.3 walks,
// move it to FaultClass.
TEST(FaultInjection, KnownLimitsLowFriction) {
  for (bool estimated : {false, true}) {
    WalkOptions f = Walk(2.0);
    f.plant.contact.friction = 0.3;
    f.estimated_state = estimated;
    const WalkResult r = RunWalk(f);
    EXPECT_TRUE(r.summary.fell) << "friction 0.3 walks now (" << estimated << "): make it a survivor";
    ExpectTorquesFiniteAndWithinLimits(r, f, "friction 0.3");
  }
}

// The slip detector's mechanism (slip_detector.h), without the start sway (which lets friction
// 0.5 walk without the detector): friction 0.5 on the estimated state slides the stance foot from
// the first lift-off (0.33 s); without the detector the first step's catch lands the foot up to
// 0.35 m beside the CoM and the walk falls within 1.5 s (measured 0.98 s), with it the lateral
// clamp narrows to max_width_slip and the walk goes on (4 s). On the nominal ground it never
// latches: the walk with it equals the one without it to the last bit.
TEST(FaultInjection, SlipDetectorWalksFrictionHalfOnTheEstimatedStateAndLeavesTheNominalWalkAlone) {
  WalkOptions o = Walk(test::TestDuration(4.0, 3.0));
  o.plant.contact.friction = 0.5;
  o.estimated_state = true;
  o.controller.trunk.sway.shift = 0.0;
  o.controller.trunk.sway.speed = 0.0;
  const WalkResult r = RunWalk(o);
  ASSERT_FALSE(r.summary.fell) << r.summary.reason;
  EXPECT_FALSE(r.summary.diverged) << r.summary.reason;
  EXPECT_EQ(r.summary.qp_failures, 0);
  ExpectTorquesFiniteAndWithinLimits(r, o, "friction 0.5, estimated");
  WalkOptions off = o;
  off.controller.slip.speed = 0.0;
  off.duration_s = 2.0;
  const WalkResult ro = RunWalk(off);
  EXPECT_TRUE(ro.summary.fell || ro.summary.diverged) << "friction 0.5 walks without the detector";
  EXPECT_LT(ro.summary.duration_s, 1.5);
  ExpectTorquesFiniteAndWithinLimits(ro, off, "friction 0.5, estimated, no detector");
  std::printf("[ measured ] friction 0.5, estimated: max |roll| %.4f, |pitch| %.4f rad; without the slip detector: fell at %.3f s\n",
              r.summary.max_abs_roll, r.summary.max_abs_pitch, ro.summary.duration_s);
  for (const bool estimated : {false, true}) {
    WalkOptions n = Walk(3.0);
    n.estimated_state = estimated;
    WalkOptions n_off = n;
    n_off.controller.slip.speed = 0.0;
    const WalkResult a = RunWalk(n), b = RunWalk(n_off);
    const FaultSummary fa = SummarizeFaults(a.loop, a.log_context(), Terrain(n.plant.terrain), 1.0);
    const FaultSummary fb = SummarizeFaults(b.loop, b.log_context(), Terrain(n.plant.terrain), 1.0);
    EXPECT_EQ(fa.max_torque_ratio, fb.max_torque_ratio) << "the detector latched on the nominal ground " << estimated;
    EXPECT_EQ(a.summary.max_abs_roll, b.summary.max_abs_roll) << estimated;
    EXPECT_EQ(a.summary.drift_x_m, b.summary.drift_x_m) << estimated;
  }
}

// tau_applied_k = tau_(k-2) (the log's rows are the 2 ms controller samples), zero before.
TEST(FaultInjection, ActuatorDelayOfTwoTicksShiftsTheAppliedTorquesByTwoSamples) {
  WalkOptions o = Walk(2.0);
  o.actuators.delay_samples = 2;
  const WalkResult r = RunWalk(o);
  ASSERT_FALSE(r.summary.fell) << r.summary.reason;
  const auto& log = *r.loop.log;
  int compared = 0;
  for (const auto& n : r.loop.model->joint_names()) {
    const auto cmd = log.Series(r.log_context(), "tau_" + n), applied = log.Series(r.log_context(), "tau_applied_" + n);
    ASSERT_EQ(cmd.size(), applied.size());
    EXPECT_EQ(applied[0], 0.0);
    EXPECT_EQ(applied[1], 0.0);
    for (size_t k = 2; k < cmd.size(); ++k, ++compared) ASSERT_EQ(applied[k], cmd[k - 2]) << n << " row " << k;
  }
  EXPECT_GT(compared, 5000);
}

// Over whole gait cycles the feet carry the robot's weight: sum of contact forces ~ m g (world
// up) plus m times the mean acceleration (~0). In the slope's frame that is m g cos(s) along the
// normal and m g sin(s) up the slope (friction holds the robot on it): the contact normal is
// the slope's, not world z. Margins: the mean acceleration over 3 s of walking moves the mean
// force by < 2 % of m g (measured 0.3 %).
TEST(FaultInjection, OnAThreeDegreeSlopeTheFeetPushAlongTheSlopeNormalAndFrictionHoldsTheRobot) {
  WalkOptions o = Walk(4.0);
  Terrain::ParseSlope("up:3", &o.plant.terrain);
  const WalkResult r = RunWalk(o);
  ASSERT_FALSE(r.summary.fell) << r.summary.reason;
  const auto& log = *r.loop.log;
  const auto& c = r.log_context();
  const auto t = log.Series(c, "t");
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  long rows = 0;
  for (const char* side : {"left", "right"}) {
    const auto x = log.Series(c, std::string("grf_") + side + "_x"), y = log.Series(c, std::string("grf_") + side + "_y"),
               z = log.Series(c, std::string("grf_") + side + "_z");
    for (size_t k = 0; k < t.size(); ++k)
      if (t[k] >= 1.0) sum += Eigen::Vector3d(x[k], y[k], z[k]);
  }
  for (double tk : t) rows += tk >= 1.0;
  const Eigen::Vector3d mean = sum / static_cast<double>(rows);
  const double mg = r.loop.model->total_mass() * 9.81, s = 3.0 * std::numbers::pi / 180.0;
  const Terrain terrain(o.plant.terrain);
  const Eigen::Vector3d n = terrain.normal(), up_slope = terrain.ground_to_world().col(0);
  std::printf("[ measured ] mean contact force %.3f %.3f %.3f N; normal %.3f (m g cos s %.3f), up-slope %.3f (m g sin s %.3f)\n", mean.x(),
              mean.y(), mean.z(), mean.dot(n), mg * std::cos(s), mean.dot(up_slope), mg * std::sin(s));
  EXPECT_NEAR(mean.dot(n), mg * std::cos(s), 0.02 * mg);
  EXPECT_NEAR(mean.dot(up_slope), mg * std::sin(s), 0.02 * mg);
}

// The plant simulates the heavier torso; the controller's model is the URDF's.
TEST(FaultInjection, ModelErrorChangesThePlantOnlyAndTheControllerKeepsTheNominalModel) {
  WalkOptions o = Walk(0.1);
  o.plant.model_error.torso_mass_scale = 1.2;
  const WalkLoop loop = BuildWalkLoop(o);
  const double nominal = UrdfModel::FromFile(UrdfModel::BraverUrdfPath()).total_mass();
  EXPECT_NEAR(loop.model->total_mass(), nominal, 1e-12);
  EXPECT_NEAR(loop.plant->model().total_mass(), nominal + 0.2 * 4.394, 1e-12);
}

}  // namespace
}  // namespace braver
