// The closed-loop acceptance of the controller and the estimators on the MuJoCo plant
// (PlantEngine::kMujoco), unchanged gains: the claims of walk_loop_test.cc,
// estimation_loop_test.cc, observer_comparison_test.cc and compensation_comparison_test.cc, each
// scenario walked once (they are the expensive part of the suite).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "diagrams/compensation_comparison.h"
#include "diagrams/estimate_error.h"
#include "diagrams/observer_comparison.h"
#include "diagrams/push_recovery.h"
#include "diagrams/walk_run.h"
#include "tests/test_time.h"

namespace braver {
namespace {

WalkOptions OnMujoco(double speed, double duration, const std::vector<std::string>& disturbances = {}) {
  WalkOptions o;
  o.plant.engine = PlantEngine::kMujoco;
  o.speed = speed;
  o.duration_s = duration;
  o.disturbances = DisturbanceSpec::ParseAll(disturbances);
  return o;
}

void Print(const char* what, const WalkSummary& s) {
  std::printf("MuJoCo %s: fell %d, mean speed %.4f m/s, drift x %.3f m, y %.3f m, yaw %.3f rad, |roll| %.3f, "
              "|pitch| %.3f rad, height %.4f..%.4f m (start %.4f), QP failures %d, realtime x%.1f\n",
              what, s.fell, s.mean_speed_x, s.drift_x_m, s.lateral_drift_m, s.yaw_drift_rad, s.max_abs_roll,
              s.max_abs_pitch, s.height_min, s.height_max, s.height_initial, s.qp_failures, s.realtime_factor);
}

TEST(WalkLoopMujoco, WalksAtFiveCentimetresPerSecondForThirtySeconds) {
  const WalkResult r = RunWalk(OnMujoco(0.05, test::TestDuration(30.0, 10.0)));  // sanitizers: shorter
  const WalkSummary& s = r.summary;
  Print("0.05 m/s, 30 s", s);
  EXPECT_EQ(s.engine, "mujoco");
  EXPECT_FALSE(s.fell) << s.reason;
  EXPECT_NEAR(s.mean_speed_x, 0.05, 0.02);
  EXPECT_LE(s.height_max - s.height_initial, 0.03);
  EXPECT_LE(s.height_initial - s.height_min, 0.03);
  EXPECT_LE(s.max_abs_roll, 0.15);
  EXPECT_LE(s.max_abs_pitch, 0.15);
  EXPECT_LE(s.yaw_drift_rad, 0.3);
  EXPECT_EQ(s.qp_failures, 0);
}

TEST(WalkLoopMujoco, SteppingInPlaceDriftsLittle) {
  const WalkResult r = RunWalk(OnMujoco(0.0, test::TestDuration(30.0, 10.0)));
  Print("in place, 30 s", r.summary);
  EXPECT_FALSE(r.summary.fell) << r.summary.reason;
  EXPECT_LE(r.summary.drift_x_m, 0.25);
  EXPECT_LE(r.summary.lateral_drift_m, 0.25);
}

TEST(WalkLoopMujoco, WalksAtThirtyCentimetresPerSecond) {
  const WalkResult r = RunWalk(OnMujoco(0.3, test::TestDuration(20.0, 8.0)));
  Print("0.3 m/s, 20 s", r.summary);
  EXPECT_FALSE(r.summary.fell) << r.summary.reason;
  EXPECT_NEAR(r.summary.mean_speed_x, 0.3, 0.05);
}

TEST(WalkLoopMujoco, ConstantLateralForceOfTenNewtons) {
  const WalkResult r = RunWalk(OnMujoco(0.05, test::TestDuration(20.0, 8.0), {"force:y:step:amp=10"}));
  Print("10 N lateral, 20 s", r.summary);
  EXPECT_FALSE(r.summary.fell) << r.summary.reason;
}

struct PushCase {
  char axis;
  double amp;
  double min_peak_dv;
};

class PushMujoco : public ::testing::TestWithParam<PushCase> {};

TEST_P(PushMujoco, RecoversWithinTheHardwareTime) {
  const auto [axis, amp, min_peak] = GetParam();
  // At 5 s of a 10 s walk (sanitizers: whole gait cycles earlier, 3 s before the end; walk_loop_test.cc).
  const double start = test::TestEventTime(5.0, 0.4, 2.0);
  const WalkResult r = RunWalk(OnMujoco(0.05, start + test::TestDuration(5.0, 3.0),
                                        {std::string("force:") + axis + ":pulse:amp=" + std::to_string(amp) + ":start=" +
                                         std::to_string(start) + ":duration=0.1"}));
  ASSERT_FALSE(r.summary.fell) << r.summary.reason;
  const PushRecovery p = AnalyzePush(*r.loop.log, r.log_context(), axis, start, 0.1, axis == 'x' ? 0.05 : 0.0);
  std::printf("MuJoCo push %c %.0f N: peak dv %.3f m/s, recovered after %.3f s\n", axis, amp, p.peak_dv, p.recovery_s);
  EXPECT_GE(p.peak_dv, min_peak);
  EXPECT_GE(p.recovery_s, 0.0);
  EXPECT_LE(p.recovery_s, 1.8);
}

INSTANTIATE_TEST_SUITE_P(ForwardAndLateral, PushMujoco, ::testing::Values(PushCase{'x', 75.0, 0.8}, PushCase{'y', 65.0, 0.8}));

TEST(WalkLoopMujoco, IpoptBackendWalksThreeSecondsWithTorquesCloseToTheDenseRun) {
  WalkOptions o = OnMujoco(0.05, test::TestDuration(3.0, 1.0));  // torques compared over the first
  // second: the sanitizers walk that second only (Ipopt's allocations are slow under ASan)
  const WalkResult dense = RunWalk(o);
  o.qp_solver = "ipopt";
  const WalkResult ipopt = RunWalk(o);
  ASSERT_FALSE(ipopt.summary.fell) << ipopt.summary.reason;
  double max_diff = 0.0;
  for (const auto& name : dense.loop.model->joint_names()) {
    const auto a = dense.loop.log->Series(dense.log_context(), "tau_" + name);
    const auto b = ipopt.loop.log->Series(ipopt.log_context(), "tau_" + name);
    for (size_t k = 0; k < 500 && k < a.size(); ++k) max_diff = std::max(max_diff, std::abs(a[k] - b[k]));
  }
  std::printf("MuJoCo: max |tau_dense - tau_ipopt| over the first second: %.3g N m\n", max_diff);
  EXPECT_LT(max_diff, 0.05);
}

// Fig. 5: the proposed estimate is the truth through its moving average (N = 200), within 2 N
// (force) and 0.5 N m (roll torque) RMS after 2 s; noiseless sensors.
struct SineCase {
  const char* disturbance;
  const char* column;
  const char* truth;
  double tolerance;
};

class SineMujoco : public ::testing::TestWithParam<SineCase> {};

TEST_P(SineMujoco, ProposedEstimateIsTheMovingAverageOfTheTruth) {
  const SineCase& c = GetParam();
  const WalkResult r = RunWalk(OnMujoco(0.05, test::TestDuration(12.0, 6.0), {c.disturbance}));
  ASSERT_FALSE(r.summary.fell) << r.summary.reason;
  const std::string proposed = ObserverColumn(c.column, "proposed");
  const double to_maf = LogRmseToMovingAverage(*r.loop.log, r.log_context(), proposed, c.truth, 200, 2.0);
  const double to_truth = LogRmse(*r.loop.log, r.log_context(), proposed, c.truth, 2.0);
  std::printf("MuJoCo %s: proposed RMSE %.3f against the truth, %.3f against MAF(truth)\n", c.disturbance, to_truth, to_maf);
  EXPECT_LE(to_maf, c.tolerance);
}

INSTANTIATE_TEST_SUITE_P(ForceAndTorque, SineMujoco,
                         ::testing::Values(SineCase{"force:y:sine:amp=10:period=2", "f_ext_%s_y", "f_ext_true_y", 2.0},
                                           SineCase{"torque:x:sine:amp=2.5:period=2", "tau_ext_%s_x", "tau_ext_true_x", 0.5}));

// Table I's ordering under eq. 32's gyro noise (1 rad/s, seeded): the proposed estimator has the
// lowest mean MSE of the roll-torque sine.
TEST(WalkLoopMujoco, ProposedHasTheLowestMseUnderGyroNoise) {
  ObserverComparisonOptions o;
  o.engine = PlantEngine::kMujoco;
  o.runs = 2;
  o.duration_s = 6.0;
  o.observers = {"proposed", "gm:50", "gm:5"};
  const ObserverComparison c = CompareObservers(o);
  ASSERT_EQ(c.scores.size(), 3u);
  EXPECT_EQ(c.falls, 0);
  for (const auto& s : c.scores) std::printf("MuJoCo Table I: %s MSE %.4f (N m)^2, Var %.6f\n", s.name.c_str(), s.mse_mean, s.mse_var);
  EXPECT_LT(c.scores[0].mse_mean, c.scores[1].mse_mean);
  EXPECT_LT(c.scores[0].mse_mean, c.scores[2].mse_mean);
}

// `run drag` on MuJoCo: every variant walks, the compensating ones drag the cart with its
// friction through the rope's slope (6.40 N, see compensation_comparison_test.cc), and either
// compensation pitches the torso less than none (the paper's claim). The proposed estimate is
// the truth through its own 0.4 s moving average (eq. 18) to 0.3 N in x (0.058 N measured); its
// RMSE against the instantaneous truth is the stride-rate oscillation of the rope's pull that
// MuJoCo's closed loop sustains (the 7 kg cart's rope rings at 2.69 Hz, next to the 2.5 Hz stride
// frequency, which the one-cycle average cannot see), measured, not asserted, and so is the order
// of GM and the proposed estimator, which is not Simbody's (the README's engine comparison).
TEST(WalkLoopMujoco, DraggingTheCartPullsWithItsFriction) {
  CompensationComparisonOptions o;
  o.walk.plant.engine = PlantEngine::kMujoco;
  ApplyLoadSpec("cart", &o.walk.plant);
  o.walk.speed = 0.1;
  o.walk.duration_s = 8.0;
  double proposed_to_average = -1.0;
  const auto variants = CompareCompensation(o, [&](const std::string& name, const WalkResult& r) {
    if (name == "proposed") {
      proposed_to_average = LogRmseToMovingAverage(*r.loop.log, r.log_context(), "f_ext_proposed_x", "f_ext_true_x",
                                                   200, o.t0_s);
    }
  });
  std::printf("MuJoCo drag proposed: f_x against the truth through the 0.4 s moving average, RMSE %.3f N\n",
              proposed_to_average);
  EXPECT_GE(proposed_to_average, 0.0);
  EXPECT_LT(proposed_to_average, 0.3);
  ASSERT_GE(variants.size(), 3u);
  ASSERT_EQ(variants[0].name, "off");
  ASSERT_EQ(variants[1].name, "gm10");
  ASSERT_EQ(variants[2].name, "proposed");
  const double sin_theta = (0.38 + 0.0635 - 0.15) / 0.5, tan_theta = sin_theta / std::sqrt(1.0 - sin_theta * sin_theta);
  const double pull = 0.1 * 7.0 * 9.81 / (1.0 + 0.1 * tan_theta);
  for (const auto& v : variants) {
    std::printf("MuJoCo drag %s: pitch RMS %.3f deg, true f_x %.2f N, estimate RMSE f_x %.2f N\n", v.name.c_str(),
                v.pitch_rms_deg, v.wrench_true_mean[0], v.estimate_rmse[0]);
    EXPECT_FALSE(v.fell) << v.name;
    if (v.name != "off") {
      EXPECT_NEAR(-v.wrench_true_mean[0], pull, 0.1 * pull) << v.name;
    }
  }
  for (size_t i = 1; i < variants.size(); ++i) EXPECT_LT(variants[i].pitch_rms_deg, variants[0].pitch_rms_deg) << variants[i].name;
}

}  // namespace
}  // namespace braver
