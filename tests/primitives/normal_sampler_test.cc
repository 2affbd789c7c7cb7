#include "systems/primitives/normal_sampler.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace braver {
namespace {

// The stream is ours (mt19937_64, fixed by the C++ standard, and our Box-Muller), so these
// numbers are the same with any standard library (up to the last ulp of libm's log/cos/sin).
TEST(NormalSampler, PinnedStream) {
  NormalSampler s(42);
  std::mt19937_64 e(42);
  const double u1 = (static_cast<double>(e() >> 11) + 1.0) / 9007199254740992.0;
  const double u2 = static_cast<double>(e() >> 11) / 9007199254740992.0;
  const double r = std::sqrt(-2.0 * std::log(u1));
  EXPECT_DOUBLE_EQ(s.Next(), r * std::cos(2.0 * std::numbers::pi * u2));
  EXPECT_DOUBLE_EQ(s.Next(), r * std::sin(2.0 * std::numbers::pi * u2));
  // The standard's check value for mt19937_64: the 10000th output of the default seed.
  std::mt19937_64 d;
  d.discard(9999);
  EXPECT_EQ(d(), 9981545732273789042ull);
}

TEST(NormalSampler, CopyContinuesFromTheSamePosition) {
  NormalSampler a(5);
  a.Next();
  NormalSampler b = a;  // mid-pair: the spare is copied too
  for (int i = 0; i < 5; ++i) EXPECT_EQ(a.Next(), b.Next());
}

}  // namespace
}  // namespace braver
