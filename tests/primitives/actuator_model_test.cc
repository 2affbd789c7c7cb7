// ActuatorModel: a delay of N samples shifts the command by exactly N samples, the limit clamps
// at f tau_max, the noise has the configured spread and repeats with its seed, feedthrough only
// without delay, and parameter errors.
#include "systems/primitives/actuator_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "tests/block_test_util.h"

namespace braver {
namespace {

using test::ExpectInputError;
using V6 = Eigen::Matrix<double, 6, 1>;
using Harness = test::Harness<V6, V6>;

const V6 kLimits = V6::Constant(40.0);

V6 Command(int k) {
  V6 u;
  for (int j = 0; j < 6; ++j) u[j] = std::sin(0.1 * k + j) * 10.0;  // distinct per sample and joint
  return u;
}

TEST(ActuatorModel, DelayOfNSamplesShiftsTheCommandByN) {
  for (int n : {0, 1, 2, 5}) {
    ActuatorModelConfig c;
    c.delay_samples = n;
    ActuatorModel a("act", c, kLimits);
    Harness h(a);
    for (int k = 0; k < 40; ++k) {
      const V6 y = h.Step(Command(k));
      if (k < n) {
        EXPECT_EQ(y, V6::Zero()) << "n " << n << " k " << k;  // nothing has arrived yet
      } else {
        EXPECT_EQ(y, Command(k - n)) << "n " << n << " k " << k;
      }
    }
    EXPECT_EQ(a.output_info(0).feedthrough.empty(), n > 0) << n;
  }
}

TEST(ActuatorModel, LimitClampsAtTheFractionOfTheNominalLimit) {
  ActuatorModelConfig c;
  c.limit_fraction = 0.6;
  ActuatorModel a("act", c, kLimits);
  Harness h(a);
  V6 u;
  u << 100, -100, 23.9, -24.1, 24.0, 0.0;
  const V6 y = h.Step(u);
  V6 expected;
  expected << 24, -24, 23.9, -24, 24, 0;
  EXPECT_LT((y - expected).norm(), 1e-12) << y.transpose();
  EXPECT_EQ(a.limits(), V6::Constant(24.0));
}

TEST(ActuatorModel, TorqueNoiseHasItsSpreadAndRepeatsWithItsSeed) {
  ActuatorModelConfig c;
  c.noise_stddev = 0.5;
  c.seed = 7;
  auto run = [&](std::uint64_t seed) {
    ActuatorModelConfig cs = c;
    cs.seed = seed;
    ActuatorModel a("act", cs, kLimits);
    Harness h(a);
    std::vector<double> v;
    for (int k = 0; k < 20000; ++k) {
      const V6 y = h.Step(V6::Constant(1.0));
      for (int j = 0; j < 6; ++j) v.push_back(y[j] - 1.0);
    }
    return v;
  };
  const auto a = run(7), b = run(7), other = run(8);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, other);
  double sum = 0, sq = 0;
  for (double x : a) {
    sum += x;
    sq += x * x;
  }
  const double n = static_cast<double>(a.size()), mean = sum / n, sd = std::sqrt(sq / n - mean * mean);
  // 120000 draws: the sample stddev is within 1 % of 0.5 (its own spread is 0.2 %), the mean
  // within 4 standard errors.
  EXPECT_NEAR(sd, 0.5, 0.005);
  EXPECT_NEAR(mean, 0.0, 4 * 0.5 / std::sqrt(n));
}

TEST(ActuatorModel, NonFiniteCommandPropagates) {
  ActuatorModel a("act", {}, kLimits);
  Harness h(a);
  V6 u = V6::Zero();
  u[2] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(std::isnan(h.Step(u)[2]));
}

TEST(ActuatorModel, RejectsBadParametersNamingThem) {
  ActuatorModelConfig c;
  c.delay_samples = ActuatorModel::kMaxDelay + 1;
  ExpectInputError([&] { ActuatorModel("act", c, kLimits); }, {"act", "delay_samples"});
  c = {};
  c.limit_fraction = 0.0;
  ExpectInputError([&] { ActuatorModel("act", c, kLimits); }, {"limit_fraction"});
  c = {};
  c.noise_stddev = -1;
  ExpectInputError([&] { ActuatorModel("act", c, kLimits); }, {"noise_stddev"});
  ExpectInputError([&] { ActuatorModel("act", {}, V6::Zero()); }, {"effort_limits"});
}

}  // namespace
}  // namespace braver
