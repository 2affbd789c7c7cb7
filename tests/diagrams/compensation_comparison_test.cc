// The paper's Sec. V load experiments in simulation: the same walk four times, compensation
// off, by the GM observer, by the proposed estimator and by the low-lag one.
#include "diagrams/compensation_comparison.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "plants/disturbance_spec.h"

namespace braver {
namespace {

// Dragging the 7 kg cart (friction 0.1) at a steady 0.1 m/s: the rope's horizontal pull T_x is
// the cart's friction mu (m g - T_z), with T_z = T_x tan(theta) from the rope's slope: tied
// 0.0635 m above the torso origin (0.38 m high) and 0.15 m above the ground on the cart, 0.5 m
// long, sin(theta) = 0.295 / 0.5, so T_x = mu m g / (1 + mu tan theta) = 6.40 N backwards (within
// 10 %: the torso's height and the gait's speed ripple vary). Every variant walks, and each
// compensating estimate tracks the pull: its RMSE in x stays below half of it.
TEST(CompensationComparison, DraggingTheCartPullsWithItsFriction) {
  CompensationComparisonOptions o;
  ApplyLoadSpec("cart", &o.walk.plant);
  o.walk.speed = 0.1;
  o.walk.duration_s = 8.0;
  const auto variants = CompareCompensation(o);
  ASSERT_EQ(variants.size(), 4u);
  EXPECT_EQ(variants[0].name, "off");
  EXPECT_EQ(variants[1].name, "gm10");
  EXPECT_EQ(variants[2].name, "proposed");
  EXPECT_EQ(variants[3].name, "lowlag");
  const double sin_theta = (0.38 + 0.0635 - 0.15) / 0.5, tan_theta = sin_theta / std::sqrt(1.0 - sin_theta * sin_theta);
  const double pull = 0.1 * 7.0 * 9.81 / (1.0 + 0.1 * tan_theta);
  for (const auto& v : variants) {
    std::printf("%s: pitch RMS %.3f deg, true f_x %.2f N, estimate RMSE f_x %.2f N\n", v.name.c_str(), v.pitch_rms_deg,
                v.wrench_true_mean[0], v.estimate_rmse[0]);
    EXPECT_FALSE(v.fell) << v.name;
    EXPECT_NEAR(-v.wrench_true_mean[0], pull, 0.1 * pull) << v.name;
    EXPECT_LT(v.estimate_rmse[0], 0.5 * pull) << v.name;
    EXPECT_GT(v.pitch_rms_deg, 0.0);
  }
}

}  // namespace
}  // namespace braver
