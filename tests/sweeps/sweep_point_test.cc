// SweepPoint: the key is the exact arguments; the id its 64-bit FNV-1a hash.
#include "sweeps/sweep_point.h"

#include <gtest/gtest.h>

namespace braver {
namespace {

TEST(SweepPoint, IdIsTheFnv1aHashOfTheKey) {
  SweepPoint p;
  p.args = {"a"};
  p.Seal();
  EXPECT_EQ(p.key, "a\x1f");
  // FNV-1a 64 of the two bytes 'a', 0x1f, worked by hand from the offset basis and prime.
  unsigned long long h = 1469598103934665603ull;
  for (unsigned char c : std::string("a\x1f")) h = (h ^ c) * 1099511628211ull;
  char want[17];
  std::snprintf(want, sizeof want, "%016llx", h);
  EXPECT_EQ(p.id, want);
  SweepPoint q = p;
  q.args = {"a", ""};  // an empty argument is a different point
  q.Seal();
  EXPECT_NE(q.id, p.id);
  q.args = {"a"};
  q.config = {{"k", "1"}};
  q.Seal();
  EXPECT_NE(q.id, p.id);
}

TEST(SweepPoint, AxisNumbersAreShortAndRounded) {
  EXPECT_EQ(AxisNumber(0.1 + 0.2), "0.3");
  EXPECT_EQ(AxisNumber(20.0), "20");
  EXPECT_EQ(AxisNumber(-0.0), "0");
  EXPECT_EQ(AxisNumber(1e-5), "1e-05");
}

}  // namespace
}  // namespace braver
