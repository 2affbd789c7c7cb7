// JointEncoders: exact pass-through, quantization, noise statistics and seeds, errors, registry.
#include "systems/sensors/joint_encoders.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <set>
#include <vector>

#include "systems/framework/block_registry.h"
#include "systems/sensors/register_sensor_blocks.h"
#include "tests/block_test_util.h"

namespace braver {
namespace {

using test::ExpectInputError;
using test::Report;
using Harness = test::Harness<RobotState, JointSample>;
using V6 = Eigen::Matrix<double, 6, 1>;

RobotState RandomState(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  RobotState s;
  for (int i = 0; i < 13; ++i) s.q[i] = u(rng);
  for (int i = 0; i < 12; ++i) s.v[i] = 10.0 * u(rng);
  return s;
}

TEST(JointEncoders, WithoutNoiseOrQuantizationPassTheStateThroughExactly) {
  JointEncoders enc("encoders");
  Harness h(enc);
  std::mt19937_64 rng(1);
  for (int k = 0; k < 1000; ++k) {
    const RobotState s = RandomState(rng);
    const JointSample j = h.Step(s);
    ASSERT_EQ(j.q, V6(s.q.tail<6>())) << k;
    ASSERT_EQ(j.qd, V6(s.v.tail<6>())) << k;
  }
}

// Outputs are integer multiples of 2 pi / counts, within half a step of the truth; a slow sweep
// of one joint visits consecutive levels exactly one step apart; rates are not quantized.
TEST(JointEncoders, QuantizationStepsAreTwoPiOverCounts) {
  for (long counts : {16L, 4096L, 1L << 19}) {
    JointEncodersConfig c;
    c.counts_per_revolution = counts;
    JointEncoders enc("encoders", c);
    const double step = 2 * std::numbers::pi / counts;
    EXPECT_DOUBLE_EQ(enc.step(), step);
    Harness h(enc);
    std::mt19937_64 rng(counts);
    for (int k = 0; k < 1000; ++k) {
      const RobotState s = RandomState(rng);
      const JointSample j = h.Step(s);
      for (int i = 0; i < 6; ++i) {
        const double levels = j.q[i] / step;
        ASSERT_NEAR(levels, std::round(levels), 1e-6) << counts << " joint " << i;
        ASSERT_LE(std::abs(j.q[i] - s.q[7 + i]), step / 2 * (1 + 1e-9)) << counts << " joint " << i;
      }
      ASSERT_EQ(j.qd, V6(s.v.tail<6>()));
    }
    // Sweep joint 2 over 10 steps in 1000 samples.
    RobotState s;
    std::set<double> levels;
    double last = std::numeric_limits<double>::quiet_NaN();
    for (int k = 0; k <= 1000; ++k) {
      s.q[9] = 0.3 + 10.0 * step * k / 1000.0;
      const double q = h.Step(s).q[2];
      if (!std::isnan(last) && q != last) {
        EXPECT_NEAR(q - last, step, step * 1e-9) << counts;
      }
      last = q;
      levels.insert(q);
    }
    EXPECT_GE(levels.size(), 10u);
    EXPECT_LE(levels.size(), 11u);
  }
}

TEST(JointEncoders, NoiseHasTheRequestedStatistics) {
  JointEncodersConfig c;
  c.position_noise_stddev << 1e-3, 2e-3, 5e-3, 1e-2, 2e-2, 5e-2;
  c.velocity_noise_stddev << 0.1, 0.2, 0.5, 1.0, 2.0, 5.0;
  c.seed = 99;
  JointEncoders enc("encoders", c);
  Harness h(enc);
  RobotState s;
  s.q.tail<6>() << 0.1, -0.7, 1.3, -0.1, -0.7, 1.3;
  s.v.tail<6>() << 1, 2, 3, 4, 5, 6;
  const int n = 100000;
  Eigen::Matrix<double, 12, 1> sum = Eigen::Matrix<double, 12, 1>::Zero(), sq = sum, truth, sigma;
  truth << s.q.tail<6>(), s.v.tail<6>();
  sigma << c.position_noise_stddev, c.velocity_noise_stddev;
  for (int k = 0; k < n; ++k) {
    const JointSample j = h.Step(s);
    Eigen::Matrix<double, 12, 1> d;
    d << j.q, j.qd;
    d -= truth;
    sum += d;
    sq += d.cwiseProduct(d);
  }
  double worst = 0.0;
  for (int i = 0; i < 12; ++i) {
    EXPECT_NEAR(sum[i] / n, 0.0, 5.0 * sigma[i] / std::sqrt(n)) << i;
    const double sd = std::sqrt(sq[i] / n);
    EXPECT_NEAR(sd / sigma[i], 1.0, 0.02) << i;
    worst = std::max(worst, std::abs(sd / sigma[i] - 1.0));
  }
  Report("worst relative stddev error over 1e5 samples", worst);
}

std::vector<JointSample> NoisyRun(std::uint64_t seed, long counts) {
  JointEncodersConfig c;
  c.position_noise_stddev.setConstant(0.01);
  c.velocity_noise_stddev.setConstant(0.5);
  c.counts_per_revolution = counts;
  c.seed = seed;
  JointEncoders enc("encoders", c);
  Harness h(enc);
  std::vector<JointSample> out;
  for (int k = 0; k < 300; ++k) out.push_back(h.Step(RobotState{}));
  return out;
}

TEST(JointEncoders, SameSeedSameSamplesDifferentSeedDiffers) {
  const auto a = NoisyRun(5, 0), b = NoisyRun(5, 0), c = NoisyRun(6, 0);
  int equal = 0;
  for (size_t k = 0; k < a.size(); ++k) {
    ASSERT_EQ(a[k].q, b[k].q);
    ASSERT_EQ(a[k].qd, b[k].qd);
    for (int i = 0; i < 6; ++i) equal += (a[k].q[i] == c[k].q[i]) + (a[k].qd[i] == c[k].qd[i]);
  }
  EXPECT_EQ(equal, 0);
  // With quantization the noisy position is still on the lattice.
  const double step = 2 * std::numbers::pi / 2048;
  for (const auto& j : NoisyRun(5, 2048))
    for (int i = 0; i < 6; ++i) ASSERT_NEAR(j.q[i] / step, std::round(j.q[i] / step), 1e-6);
}

TEST(JointEncoders, NonFiniteInputPropagates) {
  JointEncodersConfig c;
  c.counts_per_revolution = 1000;
  JointEncoders enc("encoders", c);
  Harness h(enc);
  RobotState s;
  s.q[8] = std::numeric_limits<double>::quiet_NaN();
  s.v[11] = std::numeric_limits<double>::infinity();
  JointSample j;
  EXPECT_NO_THROW(j = h.Step(s));
  EXPECT_TRUE(std::isnan(j.q[1]));
  EXPECT_TRUE(std::isinf(j.qd[5]));
}

TEST(JointEncoders, BadParametersNameTheParameter) {
  JointEncodersConfig c;
  c.counts_per_revolution = -5;
  ExpectInputError([&] { JointEncoders("enc", c); }, {"JointEncoders 'enc'", "counts_per_revolution", "-5"});
  c = JointEncodersConfig();
  c.velocity_noise_stddev[3] = -0.1;
  ExpectInputError([&] { JointEncoders("enc", c); }, {"velocity_noise_stddev", ">= 0"});
}

TEST(JointEncoders, RegistryMakesItFromParameters) {
  BlockRegistry r;
  RegisterSensorBlocks(r);
  ASSERT_TRUE(r.Has("JointEncoders"));
  auto block = r.Make("JointEncoders", "enc",
                      Params(YAML::Load("{counts_per_revolution: 8192, position_noise_stddev: 0.001, seed: 4}"), "spec.yaml:7"));
  const auto& enc = dynamic_cast<const JointEncoders&>(*block);
  EXPECT_EQ(enc.config().counts_per_revolution, 8192);
  EXPECT_EQ(enc.config().position_noise_stddev, V6::Constant(0.001));
  EXPECT_EQ(enc.config().seed, 4u);
  EXPECT_EQ(enc.period(), 2e-3);
  ExpectInputError([&] { r.Make("JointEncoders", "enc", Params(YAML::Load("{velocity_noise_stddev: [1, 2]}"), "spec.yaml:8")); },
                   {"velocity_noise_stddev", "6"});
  ExpectInputError([&] { r.Make("JointEncoders", "enc", Params(YAML::Load("{counts_per_revolution: -1}"), "spec.yaml:9")); },
                   {"spec.yaml:9", "counts_per_revolution"});
}

}  // namespace
}  // namespace braver
