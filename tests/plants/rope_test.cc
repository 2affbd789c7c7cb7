#include "plants/rope.h"

#include <gtest/gtest.h>

namespace braver {
namespace {

TEST(RopeTest, SlackWhenNotLongerThanRestLength) {
  const Rope rope(1.0, 2000.0, 20.0);
  const RopeForce f = rope.Calc({0, 0, 0}, {0, 0, 0}, {-0.6, 0, 0}, {-5, 0, 0});
  EXPECT_EQ(f.tension, 0.0);
  EXPECT_EQ(f.on_a, Eigen::Vector3d::Zero());
  EXPECT_DOUBLE_EQ(f.length, 0.6);
  EXPECT_EQ(rope.Calc({0, 0, 0}, Eigen::Vector3d::Zero(), {-1.0, 0, 0}, Eigen::Vector3d::Zero()).tension, 0.0);
}

TEST(RopeTest, SpringDamperTensionWhenStretched) {
  const Rope rope(1.0, 2000.0, 20.0);
  // Cart at -1.1 m moving away at 0.5 m/s.
  const RopeForce f = rope.Calc({0, 0, 0}, {0, 0, 0}, {-1.1, 0, 0}, {-0.5, 0, 0});
  EXPECT_NEAR(f.tension, 2000.0 * 0.1 + 20.0 * 0.5, 1e-9);
  EXPECT_NEAR(f.on_a.x(), -f.tension, 1e-9);  // pulls end a towards b
  EXPECT_NEAR(rope.PotentialEnergy(1.1), 0.5 * 2000.0 * 0.01, 1e-9);
}

TEST(RopeTest, NeverPushes) {
  const Rope rope(1.0, 2000.0, 20.0);
  // Stretched by 1 mm but closing at 1 m/s: the damper would push; the rope goes slack.
  const RopeForce f = rope.Calc({0, 0, 0}, {0, 0, 0}, {-1.001, 0, 0}, {1.0, 0, 0});
  EXPECT_EQ(f.tension, 0.0);
  EXPECT_EQ(f.on_a, Eigen::Vector3d::Zero());
}

}  // namespace
}  // namespace braver
