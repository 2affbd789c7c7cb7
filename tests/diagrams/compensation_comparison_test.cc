// The paper's Sec. V load experiments in simulation: the same walk four times, compensation
// off, by the GM observer, by the proposed estimator and by the low-lag one.
//
// The claims are asserted over several seeds of a realistic IMU noise (gyro 0.01 rad/s, the
// Kalman filter's own sigma_omega, and accelerometer 0.05 m/s^2 per axis): the controller reads
// the true state, so the noise reaches the walk only through the observers' estimates (the
// compensating wrench); the seed-to-seed spread of what compensation gives sets the margins.
#include "diagrams/compensation_comparison.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "plants/disturbance_spec.h"
#include "tests/test_time.h"

namespace braver {
namespace {

constexpr double kG = 9.81;  // m/s^2

const CompensationVariant& Find(const std::vector<CompensationVariant>& variants, const std::string& name) {
  for (const auto& v : variants)
    if (v.name == name) return v;
  ADD_FAILURE() << "no variant " << name;
  return variants.front();
}

// One comparison per seed, with the IMU noise above.
std::vector<std::vector<CompensationVariant>> OverSeeds(CompensationComparisonOptions o, const std::vector<int>& seeds) {
  std::vector<std::vector<CompensationVariant>> out;
  for (int seed : seeds) {
    o.walk.imu.gyro_noise_stddev.setConstant(0.01);
    o.walk.imu.accel_noise_stddev.setConstant(0.05);
    o.walk.imu.seed = static_cast<std::uint64_t>(seed);
    out.push_back(CompareCompensation(o));
  }
  return out;
}

void Print(const char* what, int seed, const std::vector<CompensationVariant>& variants) {
  for (const auto& v : variants)
    std::printf("%s seed %d, %s: fell %d, pitch RMS %.4f deg, roll RMS %.4f deg, true f %.2f %.2f %.2f N, estimate RMSE f %.2f %.2f %.2f N\n",
                what, seed, v.name.c_str(), v.fell, v.pitch_rms_deg, v.roll_rms_deg, v.wrench_true_mean[0],
                v.wrench_true_mean[1], v.wrench_true_mean[2], v.estimate_rmse[0], v.estimate_rmse[1], v.estimate_rmse[2]);
}

// Seeds 1-3 (sanitizers: 1-2, still a spread).
const std::vector<int> kSeeds = [] {
  std::vector<int> seeds = {1, 2, 3};
  seeds.resize(test::TestCount(3, 2));
  return seeds;
}();

// The pitch RMS falls from off to proposed at every seed by at least `floor_deg`, and by more
// than ten times the seed-to-seed spread (max - min) of the proposed walk's pitch RMS.
void ExpectPitchFalls(const char* what, const std::vector<std::vector<CompensationVariant>>& runs, double floor_deg) {
  double lo = 1e9, hi = -1e9;
  for (const auto& variants : runs) {
    lo = std::min(lo, Find(variants, "proposed").pitch_rms_deg);
    hi = std::max(hi, Find(variants, "proposed").pitch_rms_deg);
  }
  std::printf("%s: proposed pitch RMS %.4f..%.4f deg over %zu seeds (spread %.4f deg)\n", what, lo, hi, runs.size(), hi - lo);
  for (size_t s = 0; s < runs.size(); ++s) {
    const double drop = Find(runs[s], "off").pitch_rms_deg - Find(runs[s], "proposed").pitch_rms_deg;
    std::printf("%s seed %d: pitch RMS off - proposed = %.4f deg\n", what, kSeeds[s], drop);
    EXPECT_GE(drop, floor_deg) << what << " seed " << kSeeds[s];
    EXPECT_GT(drop, 10.0 * (hi - lo)) << what << " seed " << kSeeds[s];
  }
}

// Dragging the 7 kg cart (friction 0.1) at a steady 0.1 m/s: the rope's horizontal pull T_x is
// the cart's friction mu (m g - T_z), with T_z = T_x tan(theta) from the rope's slope: tied
// 0.0635 m above the torso origin (0.38 m high) and 0.15 m above the ground on the cart, 0.5 m
// long, sin(theta) = 0.295 / 0.5, so T_x = mu m g / (1 + mu tan theta) = 6.40 N backwards (within
// 10 %: the torso's height and the gait's speed ripple vary). Every variant walks, each
// compensating estimate tracks the pull (its RMSE in x below half of it), and compensating by
// the proposed estimate lowers the pitch RMS (the paper's Fig. 8 figure of merit) below that of
// the uncompensated walk.
TEST(CompensationComparison, DraggingTheCartPullsWithItsFrictionAndCompensationLowersThePitch) {
  CompensationComparisonOptions o;
  ApplyLoadSpec("cart", &o.walk.plant);
  o.walk.speed = 0.1;
  o.walk.duration_s = 8.0;  // statistics over 5 s: the measured figures below (the sanitizer pass too)
  const auto runs = OverSeeds(o, kSeeds);
  const double sin_theta = (0.38 + 0.0635 - 0.15) / 0.5, tan_theta = sin_theta / std::sqrt(1.0 - sin_theta * sin_theta);
  const double pull = 0.1 * 7.0 * kG / (1.0 + 0.1 * tan_theta);
  for (size_t s = 0; s < runs.size(); ++s) {
    const auto& variants = runs[s];
    Print("drag", kSeeds[s], variants);
    ASSERT_EQ(variants.size(), 4u);
    EXPECT_EQ(variants[0].name, "off");
    EXPECT_EQ(variants[1].name, "gm10");
    EXPECT_EQ(variants[2].name, "proposed");
    EXPECT_EQ(variants[3].name, "lowlag");
    for (const auto& v : variants) {
      EXPECT_FALSE(v.fell) << v.name;
      EXPECT_NEAR(-v.wrench_true_mean[0], pull, 0.1 * pull) << v.name;
      EXPECT_LT(v.estimate_rmse[0], 0.5 * pull) << v.name;
    }
  }
  // Measured (seeds 1-3, 8 s): off 1.0299 deg, proposed 0.8528-0.8621 deg, a fall of 0.1678-0.1771
  // deg (low-lag 0.8363-0.8382 deg); the floor is 0.6 of it.
  ExpectPitchFalls("drag", runs, 0.10);
}

// The box of Sec. V-B (2 kg on the torso for 10 s, here from 1 s to 11 s of a 12 s walk at
// 0.05 m/s, statistics from 3 s; the removal's transient is part of the claim, so the sanitizers
// walk it whole, on fewer seeds): its weight is the external force, so the true mean f_z over [3, 12) s is
// -m g (11 - 3) / (12 - 3) = -17.44 N (within 5 %: the box also moves with the torso); the proposed estimate tracks it, its removal at 11 s included; every variant walks
// (the paper's hardware robot fell without compensation, ours does not: README), and
// compensating by the proposed estimate lowers the pitch RMS below the uncompensated walk's.
TEST(CompensationComparison, CarryingTheBoxItsWeightIsEstimatedAndCompensationLowersThePitch) {
  CompensationComparisonOptions o;
  const double duration = 12.0;
  ApplyLoadSpec("box:mass=2:start=1:duration=" + std::to_string(duration - 2.0), &o.walk.plant);
  o.walk.speed = 0.05;
  o.walk.duration_s = duration;
  o.t0_s = 3.0;
  const auto runs = OverSeeds(o, kSeeds);
  const double weight_mean = -2.0 * kG * (duration - 1.0 - 3.0) / (duration - 3.0);
  for (size_t s = 0; s < runs.size(); ++s) {
    const auto& variants = runs[s];
    Print("box", kSeeds[s], variants);
    for (const auto& v : variants) {
      EXPECT_FALSE(v.fell) << v.name;
      EXPECT_NEAR(v.wrench_true_mean[2], weight_mean, 0.05 * std::abs(weight_mean)) << v.name;
    }
    const CompensationVariant& proposed = Find(variants, "proposed");
    // Measured 3.25 N over seeds 1-3 (the removal's transient and the gait's ripple): below a
    // fifth of the 19.6 N weight.
    EXPECT_LT(proposed.estimate_rmse[2], 0.2 * 2.0 * kG);
  }
  // Measured (seeds 1-3): off 0.9869 deg, proposed 0.6517-0.6552 deg, a fall of 0.3317-0.3352 deg;
  // the floor is half of it.
  ExpectPitchFalls("box", runs, 0.16);
}

}  // namespace
}  // namespace braver
