// ImuDropout: every field NaN exactly inside [start, start + duration), unchanged outside.
#include "systems/sensors/imu_dropout.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/block_test_util.h"

namespace braver {
namespace {

TEST(ImuDropout, SamplesInsideTheWindowAreNaNAndOthersPassUnchanged) {
  ImuDropout d("dropout", 0.1, 0.02, 2e-3);  // samples at 100, 102, ..., 118 ms: 10 lost
  test::Harness<ImuSample, ImuSample> h(d);
  ImuSample s;
  s.specific_force << 0.1, 0.2, 9.8;
  s.angular_rate << 0.01, -0.02, 0.03;
  int lost = 0;
  for (int k = 0; k < 100; ++k) {
    const ImuSample y = h.Step(s);
    const double t = k * 2e-3;
    if (t >= 0.1 - 1e-9 && t < 0.12 - 1e-9) {
      ++lost;
      EXPECT_TRUE(y.specific_force.array().isNaN().all() && y.angular_rate.array().isNaN().all() && y.rotation.array().isNaN().all()) << k;
    } else {
      EXPECT_EQ(y.specific_force, s.specific_force) << k;
      EXPECT_EQ(y.angular_rate, s.angular_rate) << k;
      EXPECT_EQ(y.rotation, s.rotation) << k;
    }
  }
  EXPECT_EQ(lost, 10);
}

TEST(ImuDropout, RejectsBadWindowsNamingThem) {
  test::ExpectInputError([] { ImuDropout("d", -1, 0.1); }, {"'d'", "start"});
  test::ExpectInputError([] { ImuDropout("d", 1, NAN); }, {"duration"});
}

}  // namespace
}  // namespace braver
