#include "systems/primitives/moving_average.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <complex>
#include <deque>
#include <numbers>

#include "systems/framework/diagram_builder.h"
#include "systems/framework/simulator.h"
#include "systems/primitives/sine_source.h"
#include "tests/block_test_util.h"

namespace braver {
namespace {

using test::ExpectInputError;
using V1 = Eigen::Matrix<double, 1, 1>;
using V3 = Eigen::Vector3d;

TEST(MovingAverage, DeclaresFeedthroughFromU) {
  MovingAverage<3> m("maf", 10, 0.002);
  EXPECT_EQ(m.output_info(0).feedthrough, std::vector<int>{0});
  EXPECT_EQ(m.kind(), "MovingAverage<3>");
  EXPECT_TRUE(m.has_update());
}

// u_k = k^2: y_k = mean of u_j, j = max(0, k-W+1) .. k (the mean of the samples so far while
// fewer than W have arrived).
TEST(MovingAverage, MeanOfTheLastWindowSamples) {
  for (int window : {1, 2, 5, 16}) {
    MovingAverage<1> m("maf", window, 0.002);
    test::Harness<V1, V1> h(m);
    for (int k = 0; k < 100; ++k) {
      const int first = std::max(0, k - window + 1);
      double sum = 0.0;
      for (int j = first; j <= k; ++j) sum += double(j) * j;
      const double expected = sum / (k - first + 1);
      EXPECT_NEAR(h.Step(V1(double(k) * k))[0], expected, 1e-12 * std::max(1.0, expected))
          << "window " << window << ", k " << k;
    }
  }
}

// The paper's use: a window of one gait cycle removes a periodic disturbance. A sinusoid of
// 2.5 Hz (the paper's stepping frequency) at 500 Hz with W = 200 samples (one cycle) averages to
// its offset once the window is full. The source runs every 0.5 ms base step, the filter every
// 2 ms.
TEST(MovingAverage, WindowOfOnePeriodGivesTheMean) {
  const double offset = 0.7, f = 2.5, dt = 0.002;
  const int window = 200;
  DiagramBuilder b;
  auto& src = b.Add<SineSource<3>>("src", V3(2.0, 5.0, 0.1), V3::Constant(f), V3(0.3, 1.0, -2.0),
                                   V3::Constant(offset));
  auto& maf = b.Add<MovingAverage<3>>("maf", window, dt);
  b.Connect(src.y(), maf.u());
  auto diagram = b.Build();
  Simulator sim(*diagram);
  double max_err = 0.0;
  for (int k = window - 1; k < 10 * window; ++k) {
    sim.AdvanceTo(k * dt);
    max_err = std::max(max_err, (sim.context().Get(maf.y()).array() - offset).abs().maxCoeff());
  }
  test::Report("moving average (window = one period) max |mean - offset|", max_err);
  EXPECT_LT(max_err, 1e-12);
}

// The price of the window on a slow signal, in closed form: for u = A sin(w t) sampled at dt,
// the filter's frequency response is H = (1/W) sum_{k<W} e^{-i w k dt} (gain 0.935, delay
// (W-1) dt / 2 = 0.199 s for W = 200 at 0.5 Hz), so once full the error y - u has RMS
// A |1 - H| / sqrt(2): 0.60 A. This is the floor of the paper's estimator on the 2 s sines of
// Sec. IV-A with N = 200 (4.23 N of a 10 N force, 1.06 N m of a 2.5 N m torque).
TEST(MovingAverage, ErrorOnASlowSineIsTheClosedFormOfItsFrequencyResponse) {
  const double A = 10.0, f = 0.5, dt = 0.002, w = 2.0 * std::numbers::pi * f;
  const int window = 200;
  std::complex<double> H = 0.0;
  for (int k = 0; k < window; ++k) H += std::polar(1.0 / window, -w * k * dt);
  const double expected = A * std::abs(1.0 - H) / std::sqrt(2.0);
  MovingAverage<1> m("maf", window, dt);
  test::Harness<V1, V1> h(m);
  double sum = 0.0;
  long n = 0;
  const long periods = 5, per = std::lround(1.0 / (f * dt));
  for (long k = 0; k < window + periods * per; ++k) {
    const double u = A * std::sin(w * k * dt), y = h.Step(V1(u))[0];
    if (k >= window) sum += (y - u) * (y - u), ++n;
  }
  const double rmse = std::sqrt(sum / n);
  test::Report("moving average W = 200 on a 10 sin(pi t): RMSE", rmse);
  EXPECT_NEAR(std::abs(H), 0.935, 5e-4);
  EXPECT_NEAR(rmse, expected, 1e-9);
  EXPECT_NEAR(rmse, 4.23, 0.01);
}

// 10^7 samples of an input with a large offset: the output stays within 1e-9 of the exactly
// re-summed mean of the last W inputs (a plain running sum drifts; see the header).
TEST(MovingAverage, NoDriftOverTenMillionSamples) {
  const int window = 250;
  const long samples = 10'000'000;
  MovingAverage<1> m("maf", window, 0.002);
  test::Harness<V1, V1> h(m);
  auto input = [](long k) {
    const double t = k * 0.002;
    return 1000.0 + 3.0 * std::sin(2.0 * std::numbers::pi * 2.37 * t) + 0.5 * std::cos(17.3 * t);
  };
  const auto start = std::chrono::steady_clock::now();
  double y = 0.0, max_err = 0.0;
  std::deque<double> naive_ring;
  double naive_sum = 0.0, naive_err = 0.0;
  for (long k = 0; k < samples; ++k) {
    const double u = input(k);
    y = h.Step(V1(u))[0];
    naive_sum += u;
    naive_ring.push_back(u);
    if (static_cast<int>(naive_ring.size()) > window) {
      naive_sum -= naive_ring.front();
      naive_ring.pop_front();
    }
    if (k % 1'000'000 == 999'999 || k == samples - 1) {  // check against an exact re-summation
      long double exact = 0.0L;
      for (long j = k - window + 1; j <= k; ++j) exact += input(j);
      exact /= window;
      max_err = std::max(max_err, static_cast<double>(std::abs(y - exact)));
      naive_err = std::max(naive_err, static_cast<double>(std::abs(naive_sum / window - exact)));
    }
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  test::Report("moving average drift after 1e7 samples", max_err);
  test::Report("plain running sum drift after 1e7 samples (for comparison)", naive_err);
  test::Report("seconds for 1e7 samples (with the reference)", seconds);
  EXPECT_LT(max_err, 1e-9);
}

TEST(MovingAverage, DisabledIsAPassThrough) {
  MovingAverage<3> m("maf", 200, 0.002, false);
  EXPECT_FALSE(m.enabled());
  EXPECT_FALSE(m.has_update());
  EXPECT_EQ(m.num_states(), 0);
  test::Harness<V3, V3> h(m);
  for (int k = 0; k < 10; ++k) {
    const V3 u(k, -2.0 * k, 0.5);
    EXPECT_EQ(h.Step(u), u);
  }
}

TEST(MovingAverage, InitializeForgetsThePast) {
  MovingAverage<1> m("maf", 4, 0.002);
  test::Harness<V1, V1> h(m);
  for (int k = 0; k < 7; ++k) h.Step(V1(100.0));
  m.Initialize(h.context());
  EXPECT_EQ(h.Step(V1(1.0))[0], 1.0);
  EXPECT_EQ(h.Step(V1(3.0))[0], 2.0);
}

TEST(MovingAverage, RejectsBadParameters) {
  for (int w : {0, -3})
    ExpectInputError([&] { MovingAverage<1>("maf", w, 0.002); }, {"'maf'", "'window'"});
  for (double p : {0.0, -1.0, std::nan("")}) {
    ExpectInputError([&] { MovingAverage<1>("maf", 10, p); },
                     {"MovingAverage<1> 'maf'", "'period'"});
  }
}

}  // namespace
}  // namespace braver
