// Rmse, the one RMS error of the product (in-memory logs and logs read back alike), against
// hand-computed values: rows before t0 are left out (t0 itself is in, with 1e-9 s slack for a
// sampled time), no row that late gives 0.
#include "diagrams/estimate_error.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace braver {
namespace {

TEST(EstimateError, RmseOverTheRowsFromT0) {
  const std::vector<double> t = {0.0, 1.0, 2.0, 3.0}, est = {10.0, 1.0, 3.0, -1.0}, ref = {0.0, 1.0, 0.0, 3.0};
  EXPECT_DOUBLE_EQ(Rmse(t, est, ref), std::sqrt((100.0 + 0.0 + 9.0 + 16.0) / 4.0));
  EXPECT_DOUBLE_EQ(Rmse(t, est, ref, 2.0), std::sqrt((9.0 + 16.0) / 2.0));
  EXPECT_DOUBLE_EQ(Rmse(t, est, ref, 2.0 + 1e-10), std::sqrt((9.0 + 16.0) / 2.0));  // a sampled 2 s
  EXPECT_DOUBLE_EQ(Rmse(t, est, ref, 2.5), 4.0);
  EXPECT_EQ(Rmse(t, est, ref, 10.0), 0.0);
}

}  // namespace
}  // namespace braver
