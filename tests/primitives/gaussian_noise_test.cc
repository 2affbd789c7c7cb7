#include "systems/primitives/gaussian_noise.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "systems/framework/diagram_builder.h"
#include "systems/framework/simulator.h"
#include "systems/primitives/constant.h"
#include "systems/primitives/sine_source.h"
#include "tests/block_test_util.h"

namespace braver {
namespace {

using V1 = Eigen::Matrix<double, 1, 1>;
using V3 = Eigen::Vector3d;

// `ticks` samples of y - u from GaussianNoise<3>(stddev, seed) on a sine input (both blocks at
// `period`), all through one Simulator; a fresh diagram and Context per call.
std::vector<V3> NoiseRun(const V3& stddev, std::uint64_t seed, long ticks, double period = 0.0) {
  DiagramBuilder b;
  auto& src =
      b.Add<SineSource<3>>("src", V3(1, 2, 3), V3(1, 5, 9), V3::Zero(), V3(0, 1, -1), period);
  auto& noise = b.Add<GaussianNoise<3>>("noise", stddev, seed, period);
  b.Connect(src.y(), noise.u());
  auto diagram = b.Build();
  Simulator sim(*diagram);
  std::vector<V3> n;
  n.reserve(ticks);
  for (long k = 0; k < ticks; ++k) {
    sim.AdvanceTo(k * diagram->base_step());
    n.push_back(sim.context().Get(noise.y()) - sim.context().Get(src.y()));
  }
  return n;
}

TEST(GaussianNoise, SameSeedSameSequence) {
  const auto a = NoiseRun(V3(0.1, 1.0, 3.0), 42, 2000);
  const auto b = NoiseRun(V3(0.1, 1.0, 3.0), 42, 2000);
  ASSERT_EQ(a.size(), b.size());
  for (size_t k = 0; k < a.size(); ++k) ASSERT_EQ(a[k], b[k]) << "sample " << k;
}

TEST(GaussianNoise, DifferentSeedDifferentSequence) {
  const auto a = NoiseRun(V3::Ones(), 1, 1000);
  const auto b = NoiseRun(V3::Ones(), 2, 1000);
  int equal = 0;
  for (size_t k = 0; k < a.size(); ++k)
    for (int i = 0; i < 3; ++i) equal += a[k][i] == b[k][i];
  EXPECT_EQ(equal, 0);
}

TEST(GaussianNoise, FreshContextAndInitializeRepeat) {
  DiagramBuilder b;
  auto& zero = b.Add<Constant<1>>("zero", V1::Zero());
  auto& noise = b.Add<GaussianNoise<1>>("noise", 1.0, 7);
  b.Connect(zero.y(), noise.u());
  auto diagram = b.Build();
  auto run = [&](Simulator& sim) {
    std::vector<double> v;
    for (int k = 0; k < 100; ++k) {
      sim.AdvanceTo(k * diagram->base_step());
      v.push_back(sim.context().Get(noise.y())[0]);
    }
    return v;
  };
  Simulator one(*diagram), two(*diagram);
  const auto first = run(one);
  EXPECT_EQ(run(two), first);  // a second Context of the same diagram
  one.Initialize();
  EXPECT_EQ(run(one), first);  // Initialize reseeds
}

// Held between samples at its own period; a new sample at each.
TEST(GaussianNoise, DrawsOncePerSample) {
  const auto n = NoiseRun(V3::Ones(), 3, 400, 0.002);
  for (size_t k = 0; k < n.size(); ++k) {
    if (k % 4 != 0) {
      EXPECT_EQ(n[k], n[k - k % 4]) << "tick " << k;  // held, like u (same period)
    } else if (k > 0) {
      EXPECT_NE(n[k][0], n[k - 4][0]);
    }
  }
}

// 10^5 samples per component: mean within 5 sigma / sqrt(n) of 0, standard deviation within
// 5 sigma / sqrt(2n) of sigma, and no correlation between components or successive samples
// beyond 5 / sqrt(n). A component with stddev 0 is exactly u.
TEST(GaussianNoise, SampleStatistics) {
  const long n = 100'000;
  const V3 sigma(0.5, 2.0, 0.0);
  const auto x = NoiseRun(sigma, 12345, n);
  V3 mean = V3::Zero();
  for (const V3& v : x) mean += v;
  mean /= n;
  V3 var = V3::Zero();
  double cov01 = 0.0, lag0 = 0.0;
  for (long k = 0; k < n; ++k) {
    const V3 d = x[k] - mean;
    var += d.cwiseAbs2();
    cov01 += d[0] * d[1];
    if (k > 0) lag0 += d[0] * (x[k - 1][0] - mean[0]);
  }
  var /= (n - 1);
  const V3 stddev = var.cwiseSqrt();
  const double corr01 = cov01 / (n - 1) / (stddev[0] * stddev[1]);
  const double autocorr = lag0 / (n - 1) / var[0];
  for (int i = 0; i < 2; ++i) {
    test::Report("noise mean error / sigma, component " + std::to_string(i),
                 std::abs(mean[i]) / sigma[i]);
    test::Report("noise stddev relative error, component " + std::to_string(i),
                 std::abs(stddev[i] - sigma[i]) / sigma[i]);
    EXPECT_LT(std::abs(mean[i]), 5.0 * sigma[i] / std::sqrt(double(n)));
    EXPECT_LT(std::abs(stddev[i] - sigma[i]), 5.0 * sigma[i] / std::sqrt(2.0 * n));
  }
  test::Report("noise correlation between components 0 and 1", corr01);
  test::Report("noise lag-1 autocorrelation, component 0", autocorr);
  EXPECT_LT(std::abs(corr01), 5.0 / std::sqrt(double(n)));
  EXPECT_LT(std::abs(autocorr), 5.0 / std::sqrt(double(n)));
  EXPECT_EQ(mean[2], 0.0);
  EXPECT_EQ(stddev[2], 0.0);
}

TEST(GaussianNoise, RejectsBadParameters) {
  test::ExpectInputError([] { GaussianNoise<3>("n", V3(1, -0.1, 1), 0); },
                         {"GaussianNoise<3> 'n'", "'stddev'"});
  test::ExpectInputError([] { GaussianNoise<3>("n", V3(1, NAN, 1), 0); }, {"'n'", "'stddev'"});
  test::ExpectInputError([] { GaussianNoise<1>("n", 1.0, 0, -1.0); }, {"'n'", "'period'"});
}

}  // namespace
}  // namespace braver
