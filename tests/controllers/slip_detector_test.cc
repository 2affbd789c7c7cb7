#include "systems/controllers/slip_detector.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "tests/controllers/controller_test_util.h"
#include "tests/controllers/model_gait_loop.h"

namespace braver {
namespace {

using Eigen::Vector3d;
using test::kPeriod;
using test::ValueSource;

constexpr int kLeft = 0, kRight = 1;

// The nominal stance translating at `vel` (no rotation, joints still): every foot moves at
// exactly `vel`, the foot velocity J_i v the detector reads.
RobotState Translating(const Vector3d& vel) {
  Vector12d v = Vector12d::Zero();
  v.segment<3>(3) = vel;
  return test::MakeState(test::NominalJoints(), Eigen::Quaterniond::Identity(), v);
}

struct Harness : test::ModelGaitLoop<SlipDetector> {
  SlipDetector* sd;

  explicit Harness(const SlipDetectorConfig& c) : ModelGaitLoop("slip", c, Translating(Vector3d::Zero())), sd(block) {
    SingleSupport(kLeft, 0.5);
  }
  // Leg `leg` in stance at `progress`, the other in swing, walking.
  void SingleSupport(int leg, double progress) {
    gait.walking = true;
    gait.stance[leg] = true;
    gait.stance_progress[leg] = progress;
    gait.stance[1 - leg] = false;
    gait.stance_progress[1 - leg] = 1.0;
    gait.swing_progress[1 - leg] = 0.5;
  }
  double Step(int n = 1) {
    sim->AdvanceTo(sim->time() + n * kPeriod);
    return Level();
  }
  double Level() const { return sim->context().Get(sd->level()); }
  // Ticks until the level first rises above 0 (-1 if not within `max_ticks`).
  int TicksToLatch(int max_ticks) {
    for (int k = 1; k <= max_ticks; ++k)
      if (Step() > 0.0) return k;
    return -1;
  }
};

SlipDetectorConfig Config() {
  SlipDetectorConfig c;
  c.speed = 0.15;
  c.vertical_speed = 0.05;
  c.persist_s = 0.009;  // 5 samples of 2 ms
  c.ramp_s = 0.1;
  c.settle = 0.2;
  c.arm_s = 2.5;
  return c;
}

// A stance foot sliding at 0.3 m/s (> speed) in single support: the level latches after
// persist_s of uninterrupted slipping (the 5th sample; it shows from the next one), then ramps
// at dt / ramp_s per sample to 1 and stays there when the foot stops.
TEST(SlipDetector, SlidingStanceFootLatchesAndRamps) {
  for (const int leg : {kLeft, kRight}) {
    Harness h(Config());
    h.SingleSupport(leg, 0.5);
    h.Step(3);
    EXPECT_EQ(h.Level(), 0.0);
    h.state = Translating(Vector3d(0.2, -0.2, 0.0));
    EXPECT_EQ(h.TicksToLatch(20), 6) << leg;
    const double l0 = h.Level();
    EXPECT_NEAR(l0, kPeriod / 0.1, 1e-12);
    EXPECT_NEAR(h.Step(10) - l0, 10 * kPeriod / 0.1, 1e-12);
    h.state = Translating(Vector3d::Zero());
    EXPECT_EQ(h.Step(100), 1.0);
    h.gait.walking = false;
    EXPECT_EQ(h.Step(), 1.0);  // latched
  }
}

// ramp_s 0: a step to 1.
TEST(SlipDetector, NoRampIsAStep) {
  SlipDetectorConfig c = Config();
  c.ramp_s = 0.0;
  Harness h(c);
  h.state = Translating(Vector3d(0.4, 0.0, 0.0));
  EXPECT_EQ(h.TicksToLatch(20), 6);
  EXPECT_EQ(h.Level(), 1.0);
}

// What is not a slip: slower than `speed`; a foot leaving the ground (|v_z| >= vertical_speed, a
// bounce after a scuff); double support; the ends of the stance (progress < settle or > 1 -
// settle); standing before the gait starts; slips shorter than persist_s, however many; after
// arm_s; the detector off (speed 0); a non-finite state.
TEST(SlipDetector, OnlyAnUninterruptedSlideInSingleSupportLatches) {
  const int ticks = 600;
  {
    Harness h(Config());
    h.state = Translating(Vector3d(0.14, 0.0, 0.0));
    EXPECT_EQ(h.TicksToLatch(ticks), -1) << "slow";
  }
  {
    Harness h(Config());
    h.state = Translating(Vector3d(0.8, 0.0, 0.06));
    EXPECT_EQ(h.TicksToLatch(ticks), -1) << "rising";
    h.state = Translating(Vector3d(0.8, 0.0, -0.06));
    EXPECT_EQ(h.TicksToLatch(ticks), -1) << "falling";
    h.state = Translating(Vector3d(0.8, 0.0, 0.04));
    EXPECT_EQ(h.TicksToLatch(ticks), 6) << "sliding on a slope";
  }
  {
    Harness h(Config());
    h.gait.stance[kRight] = true;
    h.state = Translating(Vector3d(0.8, 0.0, 0.0));
    EXPECT_EQ(h.TicksToLatch(ticks), -1) << "double support";
  }
  for (const double progress : {0.19, 0.81}) {
    Harness h(Config());
    h.SingleSupport(kLeft, progress);
    h.state = Translating(Vector3d(0.8, 0.0, 0.0));
    EXPECT_EQ(h.TicksToLatch(ticks), -1) << "progress " << progress;
  }
  {
    Harness h(Config());
    h.gait.walking = false;
    h.state = Translating(Vector3d(0.8, 0.0, 0.0));
    EXPECT_EQ(h.TicksToLatch(ticks), -1) << "standing";
  }
  {
    Harness h(Config());
    for (int k = 0; k < 50; ++k) {  // 4 samples sliding, 1 still: 200 samples of sliding in all
      h.state = Translating(Vector3d(0.8, 0.0, 0.0));
      EXPECT_EQ(h.Step(4), 0.0);
      h.state = Translating(Vector3d::Zero());
      EXPECT_EQ(h.Step(), 0.0);
    }
  }
  {
    SlipDetectorConfig c = Config();
    c.arm_s = 0.1;
    Harness h(c);
    h.Step(50);  // 0.1 s
    h.state = Translating(Vector3d(0.8, 0.0, 0.0));
    EXPECT_EQ(h.TicksToLatch(ticks), -1) << "disarmed";
  }
  {
    SlipDetectorConfig c = Config();
    c.speed = 0.0;
    Harness h(c);
    h.state = Translating(Vector3d(0.8, 0.0, 0.0));
    EXPECT_EQ(h.TicksToLatch(ticks), -1) << "off";
  }
  {
    Harness h(Config());
    h.state = Translating(Vector3d(std::nan(""), 0.0, 0.0));
    EXPECT_EQ(h.TicksToLatch(ticks), -1) << "NaN";
    EXPECT_TRUE(std::isfinite(h.Level()));
  }
}

TEST(SlipDetector, BadParametersThrow) {
  for (auto bad : {+[](SlipDetectorConfig& c) { c.speed = -0.1; }, +[](SlipDetectorConfig& c) { c.speed = std::nan(""); },
                   +[](SlipDetectorConfig& c) { c.vertical_speed = 0.0; }, +[](SlipDetectorConfig& c) { c.settle = 0.5; },
                   +[](SlipDetectorConfig& c) { c.settle = -0.1; }, +[](SlipDetectorConfig& c) { c.persist_s = -1; },
                   +[](SlipDetectorConfig& c) { c.arm_s = -1; }, +[](SlipDetectorConfig& c) { c.ramp_s = std::nan(""); }}) {
    SlipDetectorConfig c;
    bad(c);
    EXPECT_THROW(SlipDetector("s", c, kPeriod), InputError);
  }
  EXPECT_NO_THROW(SlipDetector("s", SlipDetectorConfig{}, kPeriod));
}

}  // namespace
}  // namespace braver
