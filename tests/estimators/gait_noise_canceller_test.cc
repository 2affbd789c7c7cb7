// GaitNoiseCanceller against closed forms: a pattern that repeats every gait cycle is removed
// exactly (odd bin count) or up to the detrend's closed-form residue (even bin count), a constant
// and a slow sine pass with the short moving average's own gain, the smoothing is per axis, and
// a one-off spike is not echoed once the table's innovations are clipped, and bad parameters,
// NaN inputs and a gait of another cycle are handled.
#include "systems/estimators/gait_noise_canceller.h"

#include <gtest/gtest.h>

#include <cmath>
#include <deque>
#include <random>

#include "tests/block_test_util.h"

namespace braver {
namespace {

using V3 = Eigen::Vector3d;
constexpr double kDt = 2e-3;

// Drives the block directly: Step(u, gait) computes y_k, then runs Update.
class Driver {
 public:
  explicit Driver(const GaitNoiseCanceller& block) : block_(block), ctx_(block, &time_) {
    ctx_.set_input_source(0, &u_);
    ctx_.set_input_source(1, &gait_);
    block_.Initialize(ctx_);
  }
  V3 Step(const V3& u, const GaitState& gait) {
    u_ = u;
    gait_ = gait;
    V3 y;
    block_.output_info(0).calc(ctx_, &y);
    block_.Update(ctx_);
    time_ += kDt;
    return y;
  }

 private:
  const GaitNoiseCanceller& block_;
  double time_ = 0.0;
  V3 u_ = V3::Zero();
  GaitState gait_;
  Context ctx_;
};

// A gait of cycle T, walking, the left leg at phase k / M at sample k.
GaitState Walking(long k, int bins, double cycle) {
  GaitState g;
  g.walking = true;
  g.stance_duration = 0.55 * cycle;
  g.swing_duration = cycle - g.stance_duration;
  g.phase[0] = static_cast<double>(k % bins) / bins;
  g.phase[1] = std::fmod(g.phase[0] + 0.5, 1.0);
  return g;
}

// A seeded zero-mean random pattern, one Vector<3> per bin (amplitude ~5).
std::vector<V3> Pattern(int bins, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0.0, 5.0);
  std::vector<V3> p(bins);
  V3 mean = V3::Zero();
  for (V3& v : p) {
    v = V3(n(rng), n(rng), n(rng));
    mean += v / bins;
  }
  for (V3& v : p) v -= mean;
  return p;
}

GaitNoiseCancellerConfig Config(double cycle, double smoothing) {
  GaitNoiseCancellerConfig c;
  c.gait_cycle_s = cycle;
  c.smoothing_s.setConstant(smoothing);
  return c;
}

// With an odd number of bins M the detrend window is one cycle exactly: once every bin has been
// learnt (after L + M = 2 M samples of walking), a pattern that repeats every cycle on top of a
// constant is removed to rounding.
TEST(GaitNoiseCancellerTest, RemovesAPeriodicPatternExactlyWithAnOddBinCount) {
  const double cycle = 0.402;  // M = 201
  GaitNoiseCanceller block("c", Config(cycle, 0.0));
  ASSERT_EQ(block.bins(), 201);
  const auto p = Pattern(201, 3);
  const V3 c(1.5, -2.0, 9.81);
  Driver d(block);
  double worst = 0.0;
  for (long k = 0; k < 6 * 201; ++k) {
    const V3 y = d.Step(c + p[k % 201], Walking(k, 201, cycle));
    if (k < 2 * 201) continue;
    worst = std::max(worst, (y - c).cwiseAbs().maxCoeff());
  }
  test::Report("odd M: largest |y - constant| after learning", worst);
  EXPECT_LT(worst, 1e-9);
}

// With M even the centred window spans M + 1 samples, so bin b + M/2 counts twice in the mean:
// the table learns p_b - (p_{b + M/2}) / (M + 1) (p zero-mean), and the output keeps exactly
// y_k - c = p_{b_k + M/2} / (M + 1) (b_k the current bin): 1/201 of the pattern, in closed form.
TEST(GaitNoiseCancellerTest, EvenBinCountLeavesTheDetrendsClosedFormResidue) {
  const double cycle = 0.4;  // M = 200
  GaitNoiseCanceller block("c", Config(cycle, 0.0));
  const auto p = Pattern(200, 5);
  const V3 c(0.0, 4.0, -1.0);
  Driver d(block);
  double worst = 0.0, pattern = 0.0;
  for (long k = 0; k < 5 * 200; ++k) {
    const V3 y = d.Step(c + p[k % 200], Walking(k, 200, cycle));
    pattern = std::max(pattern, p[k % 200].cwiseAbs().maxCoeff());
    if (k < 2 * 200) continue;
    const V3 expected = c + p[(k + 100) % 200] / 201.0;
    worst = std::max(worst, (y - expected).cwiseAbs().maxCoeff());
  }
  test::Report("even M: largest deviation from the closed form", worst);
  EXPECT_LT(worst, 1e-9);
  EXPECT_GT(pattern, 5.0);  // the pattern was there to be removed
}

// A 0.5 Hz sine (five gait cycles per period) through the stage without a pattern: the output is
// the short moving average of the sine (gain and delay in closed form) plus what leaks into the
// table. The detrend's residue of a sine of frequency f over a window of L samples is
// (1 - sin(pi f L dt) / (L sin(pi f dt))) of its amplitude (0.065 for 0.5 Hz, L = 201) and the
// table averages it over cycles: the leak is below that fraction.
TEST(GaitNoiseCancellerTest, SlowSinePassesWithTheShortMovingAveragesGain) {
  const double cycle = 0.4, f = 0.5, amp = 10.0;
  GaitNoiseCanceller block("c", Config(cycle, 0.04));  // W = 20
  const int w = block.windows()[0];
  ASSERT_EQ(w, 20);
  Driver d(block);
  const double pi = std::acos(-1.0);
  const double leak = 1.0 - std::sin(pi * f * 201 * kDt) / (201 * std::sin(pi * f * kDt));
  double worst = 0.0;
  for (long k = 0; k < 10 * 500; ++k) {
    const double t = k * kDt;
    const V3 y = d.Step(V3::Constant(amp * std::sin(2 * pi * f * t)), Walking(k, 200, cycle));
    if (k < 1000) continue;
    // The mean of the last W samples of the sine, in closed form.
    const double mean = amp * std::sin(pi * f * w * kDt) / (w * std::sin(pi * f * kDt)) *
                        std::sin(2 * pi * f * (t - 0.5 * (w - 1) * kDt));
    worst = std::max(worst, std::abs(y[0] - mean));
  }
  test::Report("0.5 Hz sine: largest deviation from its W-sample moving average (N)", worst);
  test::Report("closed-form bound: detrend residue x amplitude (N)", leak * amp);
  EXPECT_LT(worst, leak * amp);
}

// Smoothing per axis, and no cancellation while standing: y is the mean of the last W_i inputs
// (fewer at the start), compared with a direct mean.
TEST(GaitNoiseCancellerTest, SmoothsEachAxisWithItsOwnWindowWhileStanding) {
  GaitNoiseCancellerConfig c = Config(0.4, 0.0);
  c.smoothing_s = V3(0.002, 0.02, 0.1);  // W = 1, 10, 50
  GaitNoiseCanceller block("c", c);
  EXPECT_EQ(block.windows(), Eigen::Vector3i(1, 10, 50));
  Driver d(block);
  std::mt19937 rng(11);
  std::normal_distribution<double> n(0.0, 1.0);
  std::deque<V3> history;
  GaitState standing;  // walking = false
  for (long k = 0; k < 3000; ++k) {
    const V3 u(n(rng), n(rng), n(rng));
    history.push_front(u);
    const V3 y = d.Step(u, standing);
    for (int i = 0; i < 3; ++i) {
      const int wi = block.windows()[i];
      double mean = 0.0;
      const int count = std::min<int>(wi, static_cast<int>(history.size()));
      for (int j = 0; j < count; ++j) mean += history[j][i] / count;
      ASSERT_NEAR(y[i], mean, 1e-12) << "axis " << i << ", sample " << k;
    }
    if (history.size() > 60) history.pop_back();
  }
}

// A gait whose cycle is not the configured one (stance + swing duration) is not learnt from and
// nothing is cancelled: y is the smoothed input.
TEST(GaitNoiseCancellerTest, AGaitOfAnotherCycleIsNotCancelled) {
  GaitNoiseCanceller block("c", Config(0.4, 0.0));
  const auto p = Pattern(180, 2);
  Driver d(block);
  for (long k = 0; k < 4 * 180; ++k) {
    const V3 u = p[k % 180];
    ASSERT_EQ(d.Step(u, Walking(k, 180, 0.36)), u) << k;
  }
}

// A NaN input: y holds the last smoothed value (W = 1: the last finite input) and no window
// containing the gap is learnt from, so the cancellation is exact again right after it.
TEST(GaitNoiseCancellerTest, NanInputHoldsTheLastSmoothedValueAndIsNotLearnt) {
  GaitNoiseCanceller block("c", Config(0.402, 0.0));
  const auto p = Pattern(201, 4);
  Driver d(block);
  for (long k = 0; k < 8 * 201; ++k) {
    const bool bad = k >= 900 && k < 910;
    const V3 u = bad ? V3::Constant(std::nan("")) : V3(p[k % 201]);
    const V3 y = d.Step(u, Walking(k, 201, 0.402));
    ASSERT_TRUE(y.allFinite()) << k;
    if (bad) {
      EXPECT_EQ(y, p[899 % 201]) << k;
    } else if (k >= 2 * 201) {
      EXPECT_LT(y.cwiseAbs().maxCoeff(), 1e-9) << k;
    }
  }
}

// A one-off spike (50 on 5 samples, after 8 cycles of an exactly periodic pattern: M = 201, no
// smoothing, mu = 0.3) passes at its full size. Unclipped (clip = 0) it enters the table at
// mu times its detrended size, mu A (1 - 5 / L) = 12.6, and is subtracted one cycle later;
// clipped (C = 3, the pattern learnt exactly so sigma = 0 and the limit is C sigma0 = 0.15) the
// table moves by at most mu C sigma0 = 0.045 per bin, and the echo (the bin's change less the
// mean's) stays within twice that.
TEST(GaitNoiseCancellerTest, AOneOffSpikeIsNotEchoedWhenClipped) {
  const double cycle = 0.402;
  const auto p = Pattern(201, 7);
  const V3 c(0.5, -1.0, 2.0);
  const double amp = 50.0, mu = 0.3;
  double echo[2], passed[2];
  for (int clipped = 0; clipped < 2; ++clipped) {
    GaitNoiseCancellerConfig config = Config(cycle, 0.0);
    config.learning_rate = mu;
    config.clip = clipped ? 3.0 : 0.0;
    GaitNoiseCanceller block("c", config);
    Driver d(block);
    echo[clipped] = 0.0;
    passed[clipped] = amp;
    for (long k = 0; k < 11 * 201; ++k) {
      const bool spike = k >= 8 * 201 + 50 && k < 8 * 201 + 55;
      const V3 y = d.Step(c + p[k % 201] + (spike ? V3::Constant(amp) : V3::Zero()), Walking(k, 201, cycle));
      if (spike) passed[clipped] = std::min(passed[clipped], (y - c).minCoeff());
      if (k >= 9 * 201) echo[clipped] = std::max(echo[clipped], (y - c).cwiseAbs().maxCoeff());
    }
  }
  test::Report("one-off spike: largest echo unclipped", echo[0]);
  test::Report("one-off spike: largest echo clipped", echo[1]);
  // Within 0.01: the table's mean moves while the spike is in the centred windows of updates.
  EXPECT_NEAR(passed[0], amp, 0.01);
  EXPECT_NEAR(passed[1], amp, 0.01);
  EXPECT_GT(echo[0], 0.8 * mu * amp * (1.0 - 5.0 / 201.0));
  EXPECT_LE(echo[1], 2.0 * mu * 3.0 * 0.05);
}

TEST(GaitNoiseCancellerTest, BadParametersAreNamed) {
  using test::ExpectInputError;
  ExpectInputError([] { GaitNoiseCanceller("c", Config(0.401, 0.04)); }, {"'c'", "gait_cycle_s", "whole number"});
  ExpectInputError([] { GaitNoiseCanceller("c", Config(0.006, 0.0)); }, {"gait_cycle_s", ">= 4"});
  ExpectInputError([] { GaitNoiseCanceller("c", Config(-0.4, 0.04)); }, {"gait_cycle_s"});
  ExpectInputError([] { GaitNoiseCanceller("c", Config(0.4, 0.5)); }, {"smoothing_s", "one gait cycle"});
  ExpectInputError([] { GaitNoiseCanceller("c", Config(0.4, -0.1)); }, {"smoothing_s"});
  for (double mu : {0.0, 1.5, std::nan("")}) {
    GaitNoiseCancellerConfig c = Config(0.4, 0.04);
    c.learning_rate = mu;
    ExpectInputError([&] { GaitNoiseCanceller("c", c); }, {"learning_rate", "(0, 1]"});
  }
  for (double clip : {-1.0, std::nan("")}) {
    GaitNoiseCancellerConfig c = Config(0.4, 0.04);
    c.clip = clip;
    ExpectInputError([&] { GaitNoiseCanceller("c", c); }, {"'c'", "clip"});
  }
  for (double floor : {0.0, std::nan("")}) {
    GaitNoiseCancellerConfig c = Config(0.4, 0.04);
    c.clip_floor = floor;
    ExpectInputError([&] { GaitNoiseCanceller("c", c); }, {"'c'", "clip_floor"});
  }
  GaitNoiseCancellerConfig c = Config(0.4, 0.04);
  c.period_s = 0.0;
  ExpectInputError([&] { GaitNoiseCanceller("c", c); }, {"period"});
}

}  // namespace
}  // namespace braver
