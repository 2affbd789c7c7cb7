// Closed-loop checks of the disturbance estimators (issue 5): walking at 0.05 m/s, true state,
// compensation off unless said otherwise.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "diagrams/estimate_error.h"
#include "diagrams/observer_comparison.h"
#include "diagrams/walk_run.h"
#include "tests/test_time.h"

namespace braver {
namespace {

WalkOptions Walk(double duration, const std::vector<std::string>& disturbances) {
  WalkOptions o;
  o.duration_s = duration;
  o.disturbances = DisturbanceSpec::ParseAll(disturbances);
  return o;
}

// The observers of the paper's Fig. 6 / Table I side by side, in one 12 s walk at 0.05 m/s.
struct SineCase {
  const char* disturbance;
  const char* column;  // "f_ext_%s_y" style: %s the observer's log name
  const char* truth;
  double maf_tolerance;  // RMSE bound of the proposed estimate against the moving average of the truth
};

const SineCase kForce{"force:y:sine:amp=10:period=2", "f_ext_%s_y", "f_ext_true_y", 2.0};
const SineCase kTorque{"torque:x:sine:amp=2.5:period=2", "tau_ext_%s_x", "tau_ext_true_x", 0.5};
const char* const kGm[] = {"gm100", "gm10", "gm5", "gm1", "gm0.1"};

WalkResult RunSide(const SineCase& c, double gyro_noise) {
  WalkOptions o = Walk(12.0, {c.disturbance});
  o.observers = {"proposed", "gm:100", "gm:10", "gm:5", "gm:1", "gm:0.1"};
  o.imu.gyro_noise_stddev.setConstant(gyro_noise);
  o.imu.seed = 7;
  return RunWalk(o);
}

// Issue 5 asks for RMSE <= 2 N (force) and <= 0.5 N m (roll torque) against the truth with the
// MAF on; that cannot hold with the MAF of N = 200 (0.4 s): for a 0.5 Hz sine it has gain
// 0.935 and delay 0.2 s, an error of |1 - 0.935 e^{-i 0.2 pi}| = 0.60 of the amplitude (4.23 N,
// 1.06 N m RMS) even on the exact truth (tests/primitives/moving_average_test.cc checks that
// figure in closed form). What the estimator itself adds is measured against the truth passed
// through the same moving average: within the bounds, far within.
class SineTracking : public ::testing::TestWithParam<SineCase> {};

TEST_P(SineTracking, ProposedEstimateIsTheMovingAverageOfTheTruth) {
  const SineCase& c = GetParam();
  const WalkResult r = RunSide(c, 0.0);
  ASSERT_FALSE(r.summary.fell) << r.summary.reason;
  const auto& log = *r.loop.log;
  const std::string proposed = ObserverColumn(c.column, "proposed");
  const double to_maf = LogRmseToMovingAverage(log, r.log_context(), proposed, c.truth, 200, 2.0);
  const double to_truth = LogRmse(log, r.log_context(), proposed, c.truth, 2.0);
  std::printf("%s: proposed RMSE %.3f against the truth, %.3f against MAF(truth)", c.disturbance, to_truth, to_maf);
  for (const char* gm : kGm) std::printf(", %s %.3f", gm, LogRmse(log, r.log_context(), ObserverColumn(c.column, gm), c.truth, 2.0));
  std::printf("\n");
  EXPECT_LE(to_maf, c.maf_tolerance);
  // The error against the truth is the moving average's: within 10 % of it.
  const double maf_alone = LogRmseToMovingAverage(log, r.log_context(), c.truth, c.truth, 200, 2.0);
  EXPECT_NEAR(to_truth, maf_alone, 0.1 * maf_alone);
}

// The paper's Fig. 6 / Table I claim with its eq. 32 test noise (gyro N(0, 1) rad/s, seeded):
// the proposed estimator (MAF on) has a lower RMSE than the GM observer at every cut-off. The
// observers run on the proprioceptive state (IMU + encoders + leg odometry).
TEST_P(SineTracking, ProposedBeatsEveryGmObserverUnderThePapersGyroNoise) {
  const SineCase& c = GetParam();
  const WalkResult r = RunSide(c, 1.0);
  ASSERT_FALSE(r.summary.fell) << r.summary.reason;
  const auto& log = *r.loop.log;
  const double proposed = LogRmse(log, r.log_context(), ObserverColumn(c.column, "proposed"), c.truth, 2.0);
  std::printf("%s, gyro noise 1 rad/s: proposed %.3f", c.disturbance, proposed);
  for (const char* gm : kGm) {
    const double e = LogRmse(log, r.log_context(), ObserverColumn(c.column, gm), c.truth, 2.0);
    std::printf(", %s %.3f", gm, e);
    EXPECT_LT(proposed, e) << gm;
  }
  std::printf("\n");
}

INSTANTIATE_TEST_SUITE_P(ForceAndTorque, SineTracking, ::testing::Values(kForce, kTorque));

TEST(EstimationLoop, CompensationReducesTheLateralTrackingError) {
  double rms[2];
  for (int on = 0; on < 2; ++on) {
    WalkOptions o = Walk(test::TestDuration(20.0, 8.0), {"force:y:step:amp=10:start=2"});
    o.compensation = on == 1;
    const WalkResult r = RunWalk(o);
    ASSERT_FALSE(r.summary.fell) << r.summary.reason;
    const double y0 = r.loop.log->Series(r.log_context(), "base_y").front();
    rms[on] = LogRms(*r.loop.log, r.log_context(), "base_y", y0, 2.0);  // the commanded path is y = y0
  }
  std::printf("lateral tracking error RMS: off %.4f m, on %.4f m, factor %.2f\n", rms[0], rms[1], rms[0] / rms[1]);
  EXPECT_LT(rms[1], rms[0]);
}

TEST(EstimationLoop, WalksOnTheEstimatedState) {
  WalkOptions o = Walk(test::TestDuration(30.0, 10.0), {});
  o.estimated_state = true;
  const WalkResult r = RunWalk(o);
  ASSERT_FALSE(r.summary.fell) << r.summary.reason;
  double sum = 0;
  for (const char* axis : {"vx", "vy", "vz"}) {
    const double e = LogRmse(*r.loop.log, r.log_context(), std::string("base_est_") + axis, std::string("base_") + axis, 1.0);
    sum += e * e;
  }
  std::printf("base velocity estimate RMSE (3-D): %.4f m/s; mean speed %.3f m/s\n", std::sqrt(sum), r.summary.mean_speed_x);
  EXPECT_LE(std::sqrt(sum), 0.05);
}

TEST(EstimationLoop, NanImuSampleIsHeldFlaggedAndNeverReachesATorque) {
  WalkOptions o = Walk(6.0, {});
  o.imu_nan_start_s = 3.0;
  o.imu_nan_duration_s = 0.01;
  o.compensation = true;
  const WalkResult r = RunWalk(o);
  ASSERT_FALSE(r.summary.fell) << r.summary.reason;
  const auto& log = *r.loop.log;
  for (const auto& name : r.loop.model->joint_names()) {
    for (double v : log.Series(r.log_context(), "tau_" + name)) ASSERT_TRUE(std::isfinite(v));
  }
  for (const char* c : {"f_ext_proposed_x", "f_ext_proposed_y", "tau_ext_proposed_x", "base_est_vx"}) {
    for (double v : log.Series(r.log_context(), c)) ASSERT_TRUE(std::isfinite(v)) << c;
  }
  // The flag is raised: the CoM force estimator counted the bad samples.
  const auto bad = log.Series(r.log_context(), "proposed_bad_samples");
  EXPECT_EQ(bad.front(), 0.0);
  EXPECT_GE(bad.back(), 5.0);  // 0.01 s of NaN samples at 500 Hz
}

}  // namespace
}  // namespace braver
