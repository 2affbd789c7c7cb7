#include "systems/primitives/constant.h"

#include <gtest/gtest.h>

#include <cmath>

#include "systems/framework/diagram_builder.h"
#include "systems/framework/simulator.h"
#include "tests/block_test_util.h"

namespace braver {
namespace {

using V6 = Eigen::Matrix<double, 6, 1>;

TEST(Constant, OutputsItsValueAtAllTimes) {
  V6 v;
  v << 1, 2, 3, -4, 5.5, 0;
  DiagramBuilder b;
  auto& c = b.Add<Constant<6>>("c", v, 0.002);
  auto diagram = b.Build();
  Simulator sim(*diagram);
  for (double t : {0.0, 0.0005, 0.0025, 1.0}) {
    sim.AdvanceTo(t);
    EXPECT_EQ(sim.context().Get(c.y()), v);
  }
  EXPECT_EQ(c.num_inputs(), 0);
  EXPECT_FALSE(c.has_update());
}

TEST(Constant, RejectsBadParameters) {
  V6 v = V6::Zero();
  v[4] = NAN;
  test::ExpectInputError([&] { Constant<6>("c", v); }, {"Constant<6> 'c'", "'value'"});
  test::ExpectInputError([&] { Constant<6>("c", V6::Zero(), -1.0); }, {"'c'", "'period'"});
}

}  // namespace
}  // namespace braver
