#include "systems/primitives/gain.h"

#include <gtest/gtest.h>

#include <cmath>

#include "systems/framework/diagram_builder.h"
#include "systems/framework/simulator.h"
#include "systems/primitives/constant.h"
#include "tests/block_test_util.h"

namespace braver {
namespace {

using V3 = Eigen::Vector3d;

TEST(Gain, ScalarAndPerComponent) {
  DiagramBuilder b;
  auto& c = b.Add<Constant<3>>("c", V3(1.0, -2.0, 4.0));
  auto& scalar = b.Add<Gain<3>>("scalar", 2.5);
  auto& each = b.Add<Gain<3>>("each", V3(1.0, 0.5, -2.0));
  b.Connect(c.y(), scalar.u());
  b.Connect(c.y(), each.u());
  auto diagram = b.Build();
  Simulator sim(*diagram);
  sim.AdvanceTo(0.01);
  EXPECT_EQ(sim.context().Get(scalar.y()), V3(2.5, -5.0, 10.0));
  EXPECT_EQ(sim.context().Get(each.y()), V3(1.0, -1.0, -8.0));
  EXPECT_EQ(scalar.output_info(0).feedthrough, std::vector<int>{0});
}

TEST(Gain, RejectsBadParameters) {
  test::ExpectInputError([] { Gain<3>("g", V3(1.0, NAN, 0.0)); }, {"Gain<3> 'g'", "'k'", "nan"});
  test::ExpectInputError([] { Gain<1>("g", 1.0, -1.0); }, {"'g'", "'period'"});
}

}  // namespace
}  // namespace braver
