// The paper's Table I comparison (Sec. IV-C) as a function: repeated noisy walks, MSE per
// observer and its variance over the runs.
#include "diagrams/observer_comparison.h"

#include <gtest/gtest.h>

#include <cstdio>

#include "systems/framework/input_error.h"

namespace braver {
namespace {

ObserverComparisonOptions Short() {
  ObserverComparisonOptions o;
  o.runs = 2;
  o.duration_s = 6.0;
  o.observers = {"proposed", "gm:50", "gm:5"};
  return o;
}

// With eq. 32's gyro noise the proposed estimator has the lowest mean MSE (the paper's claim),
// the runs differ (their seeds do) and the variance is that of the per-run MSEs.
TEST(ObserverComparison, ProposedHasTheLowestMseUnderGyroNoise) {
  const ObserverComparison c = CompareObservers(Short());
  ASSERT_EQ(c.scores.size(), 3u);
  EXPECT_EQ(c.truth_column, "tau_ext_true_x");
  EXPECT_EQ(c.falls, 0);
  for (const auto& s : c.scores) {
    ASSERT_EQ(s.mse.size(), 2u) << s.name;
    const double mean = 0.5 * (s.mse[0] + s.mse[1]);
    EXPECT_DOUBLE_EQ(s.mse_mean, mean);
    EXPECT_NEAR(s.mse_var, 0.25 * (s.mse[0] - s.mse[1]) * (s.mse[0] - s.mse[1]), 1e-12 * mean * mean);
    EXPECT_NE(s.mse[0], s.mse[1]) << s.name;
    std::printf("%s: MSE %.4f (N m)^2, Var %.6f\n", s.name.c_str(), s.mse_mean, s.mse_var);
  }
  EXPECT_EQ(c.scores[0].name, "proposed");
  EXPECT_LT(c.scores[0].mse_mean, c.scores[1].mse_mean);
  EXPECT_LT(c.scores[0].mse_mean, c.scores[2].mse_mean);
}

TEST(ObserverComparison, SameSeedsGiveTheSameTable) {
  ObserverComparisonOptions o = Short();
  o.runs = 1;
  o.duration_s = 3.0;
  const ObserverComparison a = CompareObservers(o), b = CompareObservers(o);
  for (size_t i = 0; i < a.scores.size(); ++i) EXPECT_EQ(a.scores[i].mse, b.scores[i].mse);
}

TEST(ObserverComparison, TheChannelFollowsTheDisturbance) {
  ObserverComparisonOptions o = Short();
  o.runs = 1;
  o.duration_s = 3.0;
  o.disturbance = "force:y:sine:amp=10:period=2";
  const ObserverComparison c = CompareObservers(o);
  EXPECT_EQ(c.estimate_pattern, "f_ext_%s_y");
  EXPECT_EQ(c.unit, "N");
}

TEST(ObserverComparison, BadInputsAreNamed) {
  ObserverComparisonOptions o = Short();
  o.runs = 0;
  EXPECT_THROW(CompareObservers(o), InputError);
  o = Short();
  o.disturbance = "torque:q:sine:amp=1:period=2";
  EXPECT_THROW(CompareObservers(o), InputError);
  o = Short();
  o.observers = {"proposed", "gm:fast"};
  EXPECT_THROW(CompareObservers(o), InputError);
}

}  // namespace
}  // namespace braver
