#include "systems/primitives/demux.h"

#include <gtest/gtest.h>

#include "systems/framework/diagram_builder.h"
#include "systems/framework/simulator.h"
#include "systems/primitives/constant.h"
#include "tests/block_test_util.h"

namespace braver {
namespace {

using V12 = Eigen::Matrix<double, 12, 1>;

TEST(Demux, SplitsAVectorIntoScalars) {
  V12 v;
  for (int i = 0; i < 12; ++i) v[i] = 1.5 * i - 4.0;
  DiagramBuilder b;
  auto& c = b.Add<Constant<12>>("c", v);
  auto& d = b.Add<Demux<12>>("d");
  b.Connect(c.y(), d.u());
  auto diagram = b.Build();
  Simulator sim(*diagram);
  sim.AdvanceTo(0.01);
  ASSERT_EQ(d.num_outputs(), 12);
  for (int i = 0; i < 12; ++i) {
    EXPECT_EQ(sim.context().Get(d.y(i)), v[i]);
    EXPECT_EQ(d.output_info(i).name, "y" + std::to_string(i));
    EXPECT_EQ(d.output_info(i).type_name, "double");
    EXPECT_EQ(d.output_info(i).feedthrough, std::vector<int>{0});
  }
}

TEST(Demux, RejectsBadPeriod) {
  test::ExpectInputError([] { Demux<2>("d", NAN); }, {"Demux<2> 'd'", "'period'"});
}

}  // namespace
}  // namespace braver
