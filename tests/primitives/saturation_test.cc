#include "systems/primitives/saturation.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/block_test_util.h"

namespace braver {
namespace {

using V3 = Eigen::Vector3d;

TEST(Saturation, ClampsEachComponentToItsLimits) {
  Saturation<3> s("sat", V3(-1.0, 0.0, 2.0), V3(1.0, 0.0, 5.0));
  test::Harness<V3, V3> h(s);
  EXPECT_EQ(h.Step(V3(0.5, 3.0, 1.0)), V3(0.5, 0.0, 2.0));
  EXPECT_EQ(h.Step(V3(-7.0, -3.0, 9.0)), V3(-1.0, 0.0, 5.0));
  EXPECT_EQ(h.Step(V3(1.0, 0.0, 5.0)), V3(1.0, 0.0, 5.0));
  const V3 y = h.Step(V3(NAN, 1.0, 3.0));  // NaN passes through so stop conditions see it
  EXPECT_TRUE(std::isnan(y[0]));
  EXPECT_EQ(y.tail<2>(), Eigen::Vector2d(0.0, 3.0));
  EXPECT_EQ(s.output_info(0).feedthrough, std::vector<int>{0});
}

TEST(Saturation, ScalarLimits) {
  Saturation<3> s("sat", -2.0, 2.0);
  test::Harness<V3, V3> h(s);
  EXPECT_EQ(h.Step(V3(-3.0, 1.0, 3.0)), V3(-2.0, 1.0, 2.0));
}

TEST(Saturation, RejectsBadParameters) {
  test::ExpectInputError([] { Saturation<3>("sat", V3(0, 2, 0), V3(1, 1, 1)); },
                         {"Saturation<3> 'sat'", "'lower'", "'upper'", "component 1"});
  test::ExpectInputError([] { Saturation<3>("sat", V3(0, NAN, 0), V3(1, 1, 1)); },
                         {"'sat'", "'lower'"});
  test::ExpectInputError([] { Saturation<3>("sat", V3(0, 0, 0), V3(1, 1, NAN)); },
                         {"'sat'", "'upper'"});
  test::ExpectInputError([] { Saturation<1>("sat", 0.0, 1.0, NAN); }, {"'sat'", "'period'"});
}

}  // namespace
}  // namespace braver
