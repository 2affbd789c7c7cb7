#include "systems/controllers/start_sway.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "systems/framework/input_error.h"

namespace braver {
namespace {

StartSwayConfig Config(double shift, double speed, double duration) {
  StartSwayConfig c;
  c.shift = shift;
  c.speed = speed;
  c.duration_s = duration;
  c.kp = 100.0;
  c.kd = 16.0;
  return c;
}

// The Hermite profile's closed-form ends: rest at 0 until D before the lift-off, (shift, speed)
// with no acceleration at and after it; the accelerations at the ends are (6 d - 2 v D) / D^2 and
// (-6 d + 4 v D) / D^2.
TEST(StartSway, ProfileStartsAtRestAndEndsAtShiftAndSpeed) {
  const double d = 0.04, v = 0.3, D = 0.25;
  const StartSway s(Config(d, v, D));
  EXPECT_EQ(s.Profile(D), Eigen::Vector3d::Zero());
  EXPECT_EQ(s.Profile(1.0), Eigen::Vector3d::Zero());
  const Eigen::Vector3d start = s.Profile(D - 1e-9), end = s.Profile(0.0);
  EXPECT_NEAR(start[0], 0.0, 1e-12);
  EXPECT_NEAR(start[1], 0.0, 1e-8);
  EXPECT_NEAR(start[2], (6 * d - 2 * v * D) / (D * D), 1e-6);
  EXPECT_NEAR(end[0], d, 1e-15);
  EXPECT_NEAR(end[1], v, 1e-15);
  EXPECT_EQ(end[2], 0.0);
  EXPECT_NEAR(s.Profile(1e-9)[2], (-6 * d + 4 * v * D) / (D * D), 1e-6);
  EXPECT_EQ(s.Profile(-0.1), end);
}

// y_dot and y_ddot are the derivatives of y in time (t = -r): central differences of the
// profile agree to O(h^2) over the whole window; and |y_ddot| stays within the larger end value
// (the acceleration is linear in time).
TEST(StartSway, VelocityAndAccelerationAreTheTimeDerivativesOfThePosition) {
  const StartSway s(Config(0.04, 0.3, 0.25));
  const double h = 1e-5, a_max = std::max(std::abs(s.Profile(0.25 - 1e-12)[2]), std::abs(s.Profile(1e-12)[2]));
  for (double r = 0.24; r > 0.01; r -= 0.01) {
    const Eigen::Vector3d p = s.Profile(r), before = s.Profile(r + h), after = s.Profile(r - h);
    EXPECT_NEAR((after[0] - before[0]) / (2 * h), p[1], 1e-8) << r;
    EXPECT_NEAR((after[1] - before[1]) / (2 * h), p[2], 1e-6) << r;
    EXPECT_LE(std::abs(p[2]), a_max + 1e-12) << r;
  }
}

// The command: the feed-forward acceleration on the profile; kp and kd act on the errors.
TEST(StartSway, CommandIsFeedForwardPlusFeedback) {
  const StartSway s(Config(0.04, 0.3, 0.25));
  const double r = 0.1;
  const Eigen::Vector3d p = s.Profile(r);
  EXPECT_DOUBLE_EQ(s.Command(r, p[0], p[1]), p[2]);
  EXPECT_NEAR(s.Command(r, p[0] - 0.01, p[1]), p[2] + 100.0 * 0.01, 1e-12);
  EXPECT_NEAR(s.Command(r, p[0], p[1] + 0.1), p[2] - 16.0 * 0.1, 1e-12);
}

// Off (shift 0 and speed 0): the profile is zero everywhere, and so is the command at rest.
TEST(StartSway, OffIsZero) {
  const StartSway s(Config(0.0, 0.0, 0.25));
  EXPECT_FALSE(s.enabled());
  for (double r : {0.3, 0.2, 0.0}) {
    EXPECT_EQ(s.Profile(r), Eigen::Vector3d::Zero());
    EXPECT_EQ(s.Command(r, 0.0, 0.0), 0.0);
  }
  EXPECT_NO_THROW(StartSway(Config(0.0, 0.0, 0.0)));
}

TEST(StartSway, BadParametersAreNamed) {
  auto message = [](const StartSwayConfig& c) {
    try {
      StartSway s(c);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message(Config(-0.01, 0.3, 0.25)).find("sway_shift"), std::string::npos);
  EXPECT_NE(message(Config(0.04, NAN, 0.25)).find("sway_speed"), std::string::npos);
  EXPECT_NE(message(Config(0.04, 0.3, 0.0)).find("sway_s must be > 0"), std::string::npos);
  StartSwayConfig c = Config(0.04, 0.3, 0.25);
  c.kp = -1.0;
  EXPECT_NE(message(c).find("kp_sway"), std::string::npos);
  c = Config(0.04, 0.3, 0.25);
  c.kd = INFINITY;
  EXPECT_NE(message(c).find("kd_sway"), std::string::npos);
}

}  // namespace
}  // namespace braver
