// FitSine and BestLag against signals whose answers are known in closed form.
#include "reports/signal_metrics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace braver {
namespace {

std::vector<double> Times(double dt, double end) {
  std::vector<double> t;
  for (int k = 0; k * dt <= end + 1e-12; ++k) t.push_back(k * dt);
  return t;
}

TEST(FitSine, RecoversAmplitudeOffsetAndTheNoiseItDoesNotExplain) {
  const auto t = Times(0.002, 12.0);
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(0.0, 0.3);
  std::vector<double> y;
  for (double s : t) y.push_back(2.5 * std::sin(M_PI * s + 0.4) + 0.7 + noise(rng));
  const SineFit fit = FitSine(t, y, 2.0, 2.0);
  EXPECT_NEAR(fit.amplitude, 2.5, 0.02);   // 5000 samples: the estimate's std is ~0.3 sqrt(2/5000) = 0.006
  EXPECT_NEAR(fit.offset, 0.7, 0.02);
  EXPECT_NEAR(fit.residual_rms, 0.3, 0.01);
}

TEST(FitSine, ADelayedSineKeepsItsAmplitudeAndAFlatLineHasNone) {
  const auto t = Times(0.002, 10.0);
  std::vector<double> y, flat(t.size(), 1.0);
  for (double s : t) y.push_back(1.5 * std::sin(M_PI * (s - 0.2)));
  EXPECT_NEAR(FitSine(t, y, 2.0, 0.0).amplitude, 1.5, 1e-9);
  EXPECT_NEAR(FitSine(t, y, 2.0, 0.0).residual_rms, 0.0, 1e-9);
  EXPECT_NEAR(FitSine(t, flat, 2.0, 0.0).amplitude, 0.0, 1e-9);
  EXPECT_THROW(FitSine(t, y, 0.0, 0.0), std::invalid_argument);
}

TEST(BestLag, FindsTheDelayOfADelayedCopy) {
  const auto t = Times(0.002, 12.0);
  std::vector<double> x, y;
  for (double s : t) {
    x.push_back(std::sin(M_PI * s) + 0.3 * std::sin(5.1 * s));
    y.push_back(std::sin(M_PI * (s - 0.2)) + 0.3 * std::sin(5.1 * (s - 0.2)));
  }
  const Lag lag = BestLag(t, x, y, 2.0, 0.6);
  EXPECT_NEAR(lag.delay_s, 0.2, 0.002 + 1e-9);
  EXPECT_GT(lag.correlation, 0.9999);
  // An unrelated signal correlates weakly at every delay.
  std::vector<double> z;
  std::mt19937_64 rng(3);
  std::normal_distribution<double> n(0.0, 1.0);
  for (size_t k = 0; k < t.size(); ++k) z.push_back(n(rng));
  EXPECT_LT(BestLag(t, x, z, 2.0, 0.6).correlation, 0.1);
}

}  // namespace
}  // namespace braver
