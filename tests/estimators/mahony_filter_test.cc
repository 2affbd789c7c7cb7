// MahonyFilter against closed forms: pure gyro integration is the exponential map, a tilt
// error decays as (1 - k_P T)^k, a gyro bias leaves the steady tilt b / k_P without the integral
// term and none with it (b^ -> b), the accelerometer initialization, lost samples, and errors.
#include "systems/estimators/mahony_filter.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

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

TEST(MahonyFilter, InitializesRollAndPitchFromTheAccelerometerWithZeroYaw) {
  const Eigen::Matrix3d truth = (Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(-0.2, Eigen::Vector3d::UnitY()) *
                                 Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX())).toRotationMatrix();
  const Eigen::Matrix3d expected = (Eigen::AngleAxisd(-0.2, Eigen::Vector3d::UnitY()) * Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX())).toRotationMatrix();
  MahonyFilter f("att");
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
  MahonyFilterConfig c;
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
  MahonyFilterConfig c;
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
}

// Free fall (f = 0) and then noise-sized readings are no attitude: the filter stays level until
// |f| is near g.
TEST(MahonyFilter, DoesNotInitializeFromANearZeroSpecificForce) {
  MahonyFilter f("att");
  Harness h(f);
  ImuSample falling;
  falling.specific_force << 1e-3, 2e-3, -1e-3;  // atan2 of these would be a 2 rad roll
  for (int k = 0; k < 10; ++k) h.Step(falling);
  const Eigen::Matrix3d rolled = Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitX()).toRotationMatrix();
  EXPECT_TRUE(h.Step(AtRest(rolled)).rotation.isIdentity(0.0));
  EXPECT_NEAR(Roll(h.Step(AtRest(rolled)).rotation), 0.1, 1e-12);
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
}

}  // namespace
}  // namespace braver
