// Closed loop on the on-board attitude (issue 13, the est+mahony rows of the robustness matrix):
// the controller on `--state estimated --attitude mahony` (the MahonyFilter on the IMU's gyro and
// accelerometer, the base state estimator on the filter's attitude) walks at 0.05 and 0.3 m/s,
// nominal and with the gyro-bias (0.05 rad/s) and accelerometer-bias (0.2 m/s^2) rows, with finite
// torques within the limits. The filter's attitude error against the truth (log: base_est_roll,
// pitch, yaw, what the controller receives, against roll, pitch, yaw) after the first second:
//   nominal     tilt RMS < 5 mrad (the gait-cycle window and the velocity aid; the published
//               filter initialized on one start-up sample was 0.2 rad off and fell at 0.86 s);
//   gyro bias   b^ -> b on the horizontal axes (k_I), tilt RMS < 10 mrad; yaw is not observed:
//               its error grows as b_z t (closed form, 10 %);
//   accel bias  a bias b_a is indistinguishable from a tilt: the mean roll and pitch errors are
//               atan(b_a / g) in magnitude (closed form, 15 %, plus the nominal's 5 mrad).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <tuple>

#include "diagrams/estimate_error.h"
#include "diagrams/fault_summary.h"
#include "diagrams/walk_loop.h"
#include "diagrams/walk_run.h"
#include "tests/test_time.h"

namespace braver {
namespace {

enum class Row { kNominal, kGyroBias, kAccelBias };
constexpr double kGyroBias = 0.05, kAccelBias = 0.2, kG = 9.81;

std::string RowName(Row r) { return r == Row::kNominal ? "nominal" : r == Row::kGyroBias ? "gyro_bias" : "accel_bias"; }

class AttitudeFilterWalk : public ::testing::TestWithParam<std::tuple<Row, double>> {};

TEST_P(AttitudeFilterWalk, WalksOnTheFilteredAttitudeWithTheErrorOfItsClosedForm) {
  const auto [row, speed] = GetParam();
  WalkOptions o;
  o.speed = speed;
  o.duration_s = test::TestDuration(8.0, 5.0);
  o.estimated_state = true;
  o.attitude = "mahony";
  if (row == Row::kGyroBias) o.imu.gyro_bias.setConstant(kGyroBias);
  if (row == Row::kAccelBias) o.imu.accel_bias.setConstant(kAccelBias);
  const WalkResult r = RunWalk(o);
  const std::string what = RowName(row) + " at " + std::to_string(speed) + " m/s";
  ASSERT_FALSE(r.summary.fell) << what << ": " << r.summary.reason;
  EXPECT_FALSE(r.summary.diverged) << what;
  EXPECT_EQ(r.summary.qp_failures, 0) << what;
  const FaultSummary f = SummarizeFaults(r.loop, r.log_context(), Terrain(o.plant.terrain), o.actuators.limit_fraction);
  EXPECT_TRUE(f.torques_finite) << what;
  EXPECT_LE(f.max_torque_ratio, 1.0 + 1e-12) << what;

  const LogSink& log = *r.loop.log;
  const Context& ctx = r.log_context();
  const double roll = LogRmse(log, ctx, "base_est_roll", "roll", 1.0), pitch = LogRmse(log, ctx, "base_est_pitch", "pitch", 1.0);
  std::printf("[ measured ] %s: attitude error RMS roll %.4f, pitch %.4f rad; max |roll| %.4f, |pitch| %.4f rad\n", what.c_str(), roll,
              pitch, r.summary.max_abs_roll, r.summary.max_abs_pitch);
  const long last = log.num_rows(ctx) - 1;
  const double t_end = log.value(ctx, last, log.Column("t"));
  switch (row) {
    case Row::kNominal:
      EXPECT_LT(std::hypot(roll, pitch), 5e-3) << what;
      break;
    case Row::kGyroBias: {
      EXPECT_LT(std::hypot(roll, pitch), 10e-3) << what;
      EXPECT_NEAR(log.value(ctx, last, log.Column("attitude_bias_x")), kGyroBias, 0.1 * kGyroBias) << what;
      EXPECT_NEAR(log.value(ctx, last, log.Column("attitude_bias_y")), kGyroBias, 0.1 * kGyroBias) << what;
      const double yaw_error = log.value(ctx, last, log.Column("base_est_yaw")) - log.value(ctx, last, log.Column("yaw"));
      EXPECT_NEAR(yaw_error, kGyroBias * t_end, 0.1 * kGyroBias * t_end) << what << ": yaw follows the biased gyro";
      break;
    }
    case Row::kAccelBias: {
      // f = R' (a + g e_z) + b_a: the filter's gravity is tilted by atan(b / g) about each
      // horizontal axis (b_x and b_y = b).
      const double tilt = std::atan2(kAccelBias, kG);
      const double mean_roll = LogMean(log, ctx, "base_est_roll", 1.0) - LogMean(log, ctx, "roll", 1.0);
      const double mean_pitch = LogMean(log, ctx, "base_est_pitch", 1.0) - LogMean(log, ctx, "pitch", 1.0);
      std::printf("[ measured ] %s: mean error roll %.4f, pitch %.4f rad (atan(b / g) = %.4f)\n", what.c_str(), mean_roll, mean_pitch, tilt);
      // 15 % of the closed form plus the nominal row's bound (its own error adds).
      EXPECT_NEAR(std::abs(mean_roll), tilt, 0.15 * tilt + 5e-3) << what;
      EXPECT_NEAR(std::abs(mean_pitch), tilt, 0.15 * tilt + 5e-3) << what;
      break;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Rows, AttitudeFilterWalk,
                         ::testing::Combine(::testing::Values(Row::kNominal, Row::kGyroBias, Row::kAccelBias), ::testing::Values(0.05, 0.3)),
                         [](const auto& info) {
                           return RowName(std::get<0>(info.param)) + (std::get<1>(info.param) < 0.1 ? "_slow" : "_fast");
                         });

}  // namespace
}  // namespace braver
