#include "systems/controllers/command_rate_limiter.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "systems/framework/diagram_builder.h"
#include "systems/framework/input_error.h"
#include "systems/framework/simulator.h"
#include "tests/controllers/controller_test_util.h"

namespace braver {
namespace {

using Eigen::Vector3d;
using test::kPeriod;
using test::ValueSource;

struct Harness {
  Vector3d command = Vector3d::Zero();
  std::unique_ptr<Diagram> diagram;
  std::unique_ptr<Simulator> sim;
  CommandRateLimiter* limiter = nullptr;

  explicit Harness(const CommandLimitConfig& c, const Vector3d& u0) : command(u0) {
    DiagramBuilder b("d");
    auto& cs = b.Add<ValueSource<Vector3d>>("command", &command);
    limiter = &b.Add<CommandRateLimiter>("limit", c, kPeriod);
    b.Connect(cs.y(), limiter->in());
    diagram = b.Build();
    sim = std::make_unique<Simulator>(*diagram);
    sim->Initialize();
  }
  Vector3d Out() const { return sim->context().Get(limiter->out()); }
  // The outputs of n ticks.
  std::vector<Vector3d> Run(int n) {
    std::vector<Vector3d> y{Out()};
    for (int k = 0; k < n; ++k) {
      sim->AdvanceTo(sim->time() + kPeriod);
      y.push_back(Out());
    }
    return y;
  }
};

TEST(CommandRateLimiter, CommandsWithinTheLimitPassBitForBit) {
  Harness h({0.3, 0.3}, Vector3d(0.25, -0.1, 0.7));
  for (const Vector3d& y : h.Run(200)) EXPECT_EQ(y, Vector3d(0.25, -0.1, 0.7));
  // A ramp at 0.2 m/s^2 (below a = 0.3) is passed exactly too.
  for (int k = 0; k < 300; ++k) {
    h.command.x() = 0.25 + 0.2 * kPeriod * (k + 1);
    h.sim->AdvanceTo(h.sim->time() + kPeriod);
    EXPECT_EQ(h.Out().x(), h.command.x()) << "tick " << k;
  }
}

// A step to 0.8 m/s from standing: at most step_max at once, then a ramp of slope a, reaching
// 0.8 after (0.8 - 0.3) / 0.3 = 1.67 s; the yaw rate is never limited.
TEST(CommandRateLimiter, StepFromStandingRampsAtTheAccelerationLimit) {
  const CommandLimitConfig c{0.3, 0.3};
  Harness h(c, Vector3d(0.8, -0.5, 2.0));
  const std::vector<Vector3d> y = h.Run(1000);
  EXPECT_LE(std::abs(y.front().x()), c.step_max + 1e-12);
  EXPECT_LE(std::abs(y.front().y()), c.step_max + 1e-12);
  int reached = -1;
  for (size_t k = 1; k < y.size(); ++k) {
    EXPECT_LE(std::abs(y[k].x() - y[k - 1].x()), c.accel * kPeriod + 1e-12) << "tick " << k;
    EXPECT_LE(std::abs(y[k].y() - y[k - 1].y()), c.accel * kPeriod + 1e-12) << "tick " << k;
    EXPECT_EQ(y[k].z(), 2.0);
    if (reached < 0 && y[k].x() == 0.8) reached = static_cast<int>(k);
  }
  ASSERT_GT(reached, 0) << "the limited command never reached 0.8 m/s";
  EXPECT_NEAR(reached * kPeriod, (0.8 - 0.3) / 0.3, 2 * kPeriod);
  EXPECT_DOUBLE_EQ(y.back().y(), -0.5);  // 0.2 m/s beyond step_max: reached at 0.67 s
}

TEST(CommandRateLimiter, RejectsBadParameters) {
  using ::testing::HasSubstr;
  try {
    CommandRateLimiter("l", {0.0, 0.3}, kPeriod);
    FAIL() << "no error for accel 0";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("command_accel"));
  }
  try {
    CommandRateLimiter("l", {0.3, NAN}, kPeriod);
    FAIL() << "no error for step_max NaN";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("command_step_max"));
  }
}

}  // namespace
}  // namespace braver
