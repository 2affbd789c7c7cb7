// MahonyFilter against closed forms: pure gyro integration is the exponential map, a tilt
// error decays as (1 - k_P T)^k, a gyro bias leaves the steady tilt b / k_P without the integral
// term and none with it (b^ -> b, the output rate bias-corrected), the accelerometer
// initialization, the alignment window (a zero-mean acceleration averages out; the velocity aid
// removes a constant one, atan(a / g) without it), the gait-cycle window (a periodic sway of
// amplitude A tilts the published filter by (A / g) k_P / sqrt(k_P^2 + w^2) and the window by
// nothing), lost samples, and errors.
#include "systems/estimators/mahony_filter.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <algorithm>

#include <Eigen/Geometry>

#include "tests/block_test_util.h"

namespace braver {
namespace {

using test::ExpectInputError;
using Harness = test::Harness<ImuSample, ImuSample>;

constexpr double kG = 9.81, kT = 2e-3;

// What a perfect IMU at attitude R reads at rest with body rate w: f = R' (0, 0, g).
ImuSample AtRest(const Eigen::Matrix3d& r, const Eigen::Vector3d& w = Eigen::Vector3d::Zero()) {
  ImuSample s;
  s.specific_force = r.transpose() * Eigen::Vector3d(0, 0, kG);
  s.angular_rate = w;
  s.rotation = r;
  return s;
}

double Roll(const Eigen::Matrix3d& r) { return std::atan2(r(2, 1), r(2, 2)); }
double Pitch(const Eigen::Matrix3d& r) { return std::asin(-r(2, 0)); }

// The explicit complementary filter as published: no alignment window, no averaging (N = 1).
MahonyFilterConfig PerSample() {
  MahonyFilterConfig c;
  c.align_window_s = 0.0;
  c.window_s = 0.0;
  return c;
}

TEST(MahonyFilter, InitializesRollAndPitchFromTheAccelerometerWithZeroYaw) {
  const Eigen::Matrix3d truth = (Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(-0.2, Eigen::Vector3d::UnitY()) *
                                 Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX())).toRotationMatrix();
  const Eigen::Matrix3d expected = (Eigen::AngleAxisd(-0.2, Eigen::Vector3d::UnitY()) * Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX())).toRotationMatrix();
  MahonyFilter f("att", PerSample());
  Harness h(f);
  const ImuSample first = h.Step(AtRest(truth));
  EXPECT_TRUE(first.rotation.isIdentity(0.0));  // nothing seen yet
  EXPECT_LT((h.Step(AtRest(truth)).rotation - expected).norm(), 1e-12);
  EXPECT_LT((MahonyFilter::AttitudeFromAccel(AtRest(truth).specific_force) - expected).norm(), 1e-12);
  // f and omega pass through unchanged.
  EXPECT_EQ(first.specific_force, AtRest(truth).specific_force);
}

// With k_P = k_I = 0 (or no tilt error) the filter integrates the gyro exactly:
// R^(t) = R^(0) exp([w]x t) for a constant body rate.
TEST(MahonyFilter, ConstantRateIntegratesToTheExponentialMap) {
  MahonyFilterConfig c = PerSample();
  c.kp = c.ki = 0.0;
  MahonyFilter f("att", c);
  Harness h(f);
  const Eigen::Vector3d w(0.3, -0.5, 1.1);  // rad/s
  ImuSample s = AtRest(Eigen::Matrix3d::Identity(), w);
  ImuSample y;
  const int n = 1000;  // 2 s
  for (int k = 0; k <= n; ++k) y = h.Step(s);
  // The output at sample n is the attitude after n propagations.
  const Eigen::Matrix3d expected = Eigen::AngleAxisd(w.norm() * n * kT, w.normalized()).toRotationMatrix();
  EXPECT_LT((y.rotation - expected).norm(), 1e-9);
}

// A roll error d0 at rest, no gyro rate: e = -sin(d) on x, so d_(k+1) = d_k - k_P T sin(d_k);
// for small d: d_k = d0 (1 - k_P T)^k, i.e. exp(-k_P t).
TEST(MahonyFilter, TiltErrorDecaysAtTheRateKp) {
  MahonyFilterConfig c = PerSample();
  c.kp = 2.0;
  c.ki = 0.0;
  MahonyFilter f("att", c);
  Harness h(f);
  const double d0 = 0.01;  // rad
  // Initialize on a rolled reading, then the robot is level: the estimate starts d0 off.
  h.Step(AtRest(Eigen::AngleAxisd(d0, Eigen::Vector3d::UnitX()).toRotationMatrix()));
  ImuSample y;
  const int n = 250;  // 0.5 s = one time constant
  for (int k = 0; k < n; ++k) y = h.Step(AtRest(Eigen::Matrix3d::Identity()));
  // y is the estimate after k = n - 1 corrections by level samples (plus the first one's
  // propagation, which had no error to correct).
  const double expected = d0 * std::pow(1.0 - c.kp * kT, n - 1);
  EXPECT_NEAR(Roll(y.rotation), expected, 1e-3 * d0) << "expected " << expected;
  EXPECT_NEAR(Roll(y.rotation) / d0, std::exp(-c.kp * (n - 1) * kT), 5e-3);
}

// A gyro bias b on x, robot level and still. Without the integral term the equilibrium is
// k_P sin(d) = b (the correction cancels the bias): d = asin(b / k_P). With k_I > 0 the bias
// estimate converges to b and the tilt error to 0.
TEST(MahonyFilter, GyroBiasLeavesTiltBOverKpWithoutIntegralAndNoneWithIt) {
  const double b = 0.05;  // rad/s
  const ImuSample level = AtRest(Eigen::Matrix3d::Identity(), Eigen::Vector3d(b, 0, 0));
  {
    MahonyFilterConfig c;
    c.ki = 0.0;
    MahonyFilter f("att", c);
    Harness h(f);
    ImuSample y;
    for (int k = 0; k < 5000; ++k) y = h.Step(level);  // 10 s = 20 time constants
    EXPECT_NEAR(Roll(y.rotation), std::asin(b / c.kp), 1e-6);
  }
  MahonyFilterConfig c;
  c.kp = 2.0;
  c.ki = 1.0;
  MahonyFilter f("att", c);
  Harness h(f);
  ImuSample y;
  for (int k = 0; k < 20000; ++k) y = h.Step(level);  // 40 s
  EXPECT_NEAR(Roll(y.rotation), 0.0, 1e-5);
  Eigen::Vector3d bias;
  f.output_info(1).calc(h.context(), &bias);
  EXPECT_NEAR(bias.x(), b, 1e-5);
  EXPECT_NEAR(y.angular_rate.x(), 0.0, 1e-5);  // the output rate is bias-corrected: omega - b^
}

// Free fall (f = 0) and then noise-sized readings are no attitude: the filter stays level until
// |f| is near g.
TEST(MahonyFilter, DoesNotInitializeFromANearZeroSpecificForce) {
  MahonyFilter f("att", PerSample());
  Harness h(f);
  ImuSample falling;
  falling.specific_force << 1e-3, 2e-3, -1e-3;  // atan2 of these would be a 2 rad roll
  for (int k = 0; k < 10; ++k) h.Step(falling);
  const Eigen::Matrix3d rolled = Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitX()).toRotationMatrix();
  EXPECT_TRUE(h.Step(AtRest(rolled)).rotation.isIdentity(0.0));
  EXPECT_NEAR(Roll(h.Step(AtRest(rolled)).rotation), 0.1, 1e-12);
}

// A two-input rig: the IMU sample and the velocity aid (RobotState, torso velocity v(3..5)).
class AidedRig {
 public:
  explicit AidedRig(const MahonyFilter& f, bool aided) : f_(f), ctx_(f, &time_) {
    ctx_.set_input_source(0, &imu_);
    ctx_.set_input_source(1, aided ? static_cast<const void*>(&state_) : ctx_.default_storage(1));
    f_.Initialize(ctx_);
  }
  // The output at this sample, then the update.
  ImuSample Step(const ImuSample& imu, const Eigen::Vector3d& velocity) {
    imu_ = imu;
    state_.v.segment<3>(3) = velocity;
    ImuSample y;
    f_.output_info(0).calc(ctx_, &y);
    f_.Update(ctx_);
    time_ += f_.period();
    return y;
  }

 private:
  const MahonyFilter& f_;
  double time_ = 0.0;
  ImuSample imu_;
  RobotState state_;
  Context ctx_;
};

// What the IMU reads at attitude R with world acceleration a (m/s^2) and no rotation.
ImuSample Accelerating(const Eigen::Matrix3d& r, const Eigen::Vector3d& a) {
  ImuSample s;
  s.specific_force = r.transpose() * (a + Eigen::Vector3d(0, 0, kG));
  s.rotation = r;
  return s;
}

// Alignment over 0.1 s (50 samples) while the torso is shaken by a zero-mean acceleration of
// 3 m/s^2 alternating each sample: the output is level during the window and has the true roll
// and pitch (to round-off) at its end; one such sample alone (the published initialization)
// is atan(3 / g) off.
TEST(MahonyFilter, AlignmentAveragesOutAZeroMeanAccelerationAndIsLevelMeanwhile) {
  const Eigen::Matrix3d truth = (Eigen::AngleAxisd(-0.05, Eigen::Vector3d::UnitY()) * Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitX())).toRotationMatrix();
  MahonyFilterConfig c;
  c.align_window_s = 0.1;
  MahonyFilter f("att", c);
  AidedRig rig(f, false);
  const Eigen::Vector3d shake(3.0, -2.0, 1.0);
  ImuSample y;
  for (int k = 0; k < 50; ++k) {
    y = rig.Step(Accelerating(truth, k % 2 == 0 ? shake : -shake), Eigen::Vector3d::Zero());
    EXPECT_TRUE(y.rotation.isIdentity(1e-15)) << "sample " << k;  // the level prior
  }
  y = rig.Step(Accelerating(truth, shake), Eigen::Vector3d::Zero());
  EXPECT_NEAR(Roll(y.rotation), 0.1, 1e-12);
  EXPECT_NEAR(Pitch(y.rotation), -0.05, 1e-12);
  // The published filter's first sample: a 3 m/s^2 x acceleration shifts the pitch by about atan(3 / g).
  MahonyFilter published("att", PerSample());
  AidedRig one(published, false);
  one.Step(Accelerating(Eigen::Matrix3d::Identity(), shake), Eigen::Vector3d::Zero());
  const ImuSample first = one.Step(Accelerating(Eigen::Matrix3d::Identity(), shake), Eigen::Vector3d::Zero());
  EXPECT_NEAR(Pitch(first.rotation), -std::atan2(3.0, std::hypot(-2.0, kG + 1.0)), 1e-12);
}

// A constant world acceleration a = 2 m/s^2 forward during the alignment, the robot level: without
// the velocity aid the aligned pitch is -atan(a / g) (gravity and acceleration are
// indistinguishable); with the aid v_k = a k T it is 0 (to round-off).
TEST(MahonyFilter, VelocityAidRemovesAConstantAccelerationFromTheAlignment) {
  const Eigen::Vector3d a(2.0, 0.0, 0.0);
  for (const bool aided : {false, true}) {
    MahonyFilter f("att");
    AidedRig rig(f, aided);
    ImuSample y;
    for (int k = 0; k <= 50; ++k) y = rig.Step(Accelerating(Eigen::Matrix3d::Identity(), a), a * k * kT);
    EXPECT_NEAR(Pitch(y.rotation), aided ? 0.0 : -std::atan2(2.0, kG), 1e-9) << (aided ? "aided" : "not aided");
    EXPECT_NEAR(Roll(y.rotation), 0.0, 1e-12);
  }
}

// A lateral sway a_y = A sin(w t) with the period of the window (W = 0.4 s, w = 2 pi / W), level
// robot, k_I = 0. The published filter (N = 1) is the first-order lag d' = -k_P (d - a_y / g): a
// roll error of amplitude (A / g) k_P / sqrt(k_P^2 + w^2); the window's mean over whole periods
// is g e_z, so its error stays at round-off.
TEST(MahonyFilter, GaitCycleWindowCancelsAPeriodicSway) {
  const double amplitude = 1.5, w = 2.0 * std::numbers::pi / 0.4;
  for (const bool windowed : {false, true}) {
    MahonyFilterConfig c = PerSample();
    c.ki = 0.0;
    if (windowed) c.window_s = 0.4;
    MahonyFilter f("att", c);
    AidedRig rig(f, false);
    double peak = 0.0;
    for (int k = 0; k < 3000; ++k) {  // 6 s; the peak over the last 2 s (the lag's transient is gone)
      const ImuSample y = rig.Step(Accelerating(Eigen::Matrix3d::Identity(), Eigen::Vector3d(0, amplitude * std::sin(w * k * kT), 0)),
                                   Eigen::Vector3d::Zero());
      if (k >= 2000) peak = std::max(peak, std::abs(Roll(y.rotation)));
    }
    const double lag = amplitude / kG * c.kp / std::hypot(c.kp, w);
    if (windowed) {
      EXPECT_LT(peak, 1e-6) << "windowed";
    } else {
      EXPECT_NEAR(peak, lag, 0.02 * lag) << "published";
    }
    test::Report(windowed ? "roll error amplitude, window 0.4 s (rad)" : "roll error amplitude, published (rad)", peak);
  }
}

// A constant forward acceleration of 1 m/s^2 for 6 s after the alignment, level robot, k_I = 0:
// without the aid the pitch error tends to atan(a / g); with it (v = a t) it stays below the one
// sample's misalignment of v and f at the onset, (a / g) / N.
TEST(MahonyFilter, VelocityAidKeepsTheWindowLevelUnderAConstantAcceleration) {
  const double a = 1.0;
  for (const bool aided : {false, true}) {
    MahonyFilterConfig c;
    c.ki = 0.0;
    MahonyFilter f("att", c);
    AidedRig rig(f, aided);
    double v = 0.0, peak = 0.0, last = 0.0;
    for (int k = 0; k < 3050; ++k) {
      const double ak = k >= 50 ? a : 0.0;
      const ImuSample y = rig.Step(Accelerating(Eigen::Matrix3d::Identity(), Eigen::Vector3d(ak, 0, 0)), Eigen::Vector3d(v, 0, 0));
      v += ak * kT;
      peak = std::max(peak, std::abs(Pitch(y.rotation)));
      last = Pitch(y.rotation);
    }
    if (aided) {
      EXPECT_LT(peak, 1.5 * (a / kG) / 200.0) << "aided";
    } else {
      EXPECT_NEAR(last, -std::atan2(a, kG), 0.05 * std::atan2(a, kG)) << "not aided";
    }
  }
}

TEST(MahonyFilter, LostSamplesHoldTheAttitudeAndAreCounted) {
  MahonyFilter f("att");
  Harness h(f);
  const Eigen::Vector3d w(0, 0, 0.5);
  for (int k = 0; k < 100; ++k) h.Step(AtRest(Eigen::Matrix3d::Identity(), w));
  ImuSample lost;
  lost.specific_force.setConstant(std::numeric_limits<double>::quiet_NaN());
  lost.angular_rate.setConstant(std::numeric_limits<double>::quiet_NaN());
  lost.rotation.setConstant(std::numeric_limits<double>::quiet_NaN());
  const ImuSample before = h.Step(lost);
  ImuSample y = before;
  for (int k = 0; k < 9; ++k) y = h.Step(lost);
  EXPECT_TRUE(y.rotation.allFinite());
  EXPECT_EQ(y.rotation, before.rotation);  // held
  EXPECT_FALSE(y.specific_force.allFinite());  // passed through for the estimators to flag
  EstimatorHealth health;
  f.output_info(2).calc(h.context(), &health);
  EXPECT_EQ(health.bad_samples, 10);
  EXPECT_FALSE(health.valid);
  h.Step(AtRest(Eigen::Matrix3d::Identity(), w));
  f.output_info(2).calc(h.context(), &health);
  EXPECT_TRUE(health.valid);
}

TEST(MahonyFilter, RejectsBadParametersNamingThem) {
  MahonyFilterConfig c;
  c.kp = -1;
  ExpectInputError([&] { MahonyFilter("att", c); }, {"att", "kp"});
  c = {};
  c.accel_gate = 0;
  ExpectInputError([&] { MahonyFilter("att", c); }, {"accel_gate"});
  c = {};
  c.period_s = 0;
  ExpectInputError([&] { MahonyFilter("att", c); }, {"period"});
  c = {};
  c.window_s = -0.1;
  ExpectInputError([&] { MahonyFilter("att", c); }, {"window_s"});
  c = {};
  c.align_window_s = -1;
  ExpectInputError([&] { MahonyFilter("att", c); }, {"align_window_s"});
}

}  // namespace
}  // namespace braver
