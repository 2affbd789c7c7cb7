#include "systems/primitives/mux.h"

#include <gtest/gtest.h>

#include "systems/framework/diagram_builder.h"
#include "systems/framework/simulator.h"
#include "systems/primitives/demux.h"
#include "systems/primitives/sine_source.h"
#include "tests/block_test_util.h"

namespace braver {
namespace {

using V3 = Eigen::Vector3d;

// A Vector<3> split by a Demux and gathered back by a Mux in another order.
TEST(Mux, GathersScalarsIntoAVector) {
  DiagramBuilder b;
  auto& s = b.Add<SineSource<3>>("s", V3(1, 2, 3), V3(1, 2, 3), V3::Zero(), V3(10, 20, 30));
  auto& split = b.Add<Demux<3>>("split");
  auto& mux = b.Add<Mux<3>>("mux");
  b.Connect(s.y(), split.u());
  b.Connect(split.y(0), mux.u(2));
  b.Connect(split.y(1), mux.u(0));
  b.Connect(split.y(2), mux.u(1));
  auto diagram = b.Build();
  Simulator sim(*diagram);
  for (double t : {0.0, 0.1, 0.37}) {
    sim.AdvanceTo(t);
    const V3 v = s.ValueAt(t);
    EXPECT_EQ(sim.context().Get(mux.y()), V3(v[1], v[2], v[0]));
  }
  EXPECT_EQ(mux.InputNames(), "u0, u1, u2");
  EXPECT_EQ(mux.input_info(0).type_name, "double");
  EXPECT_EQ(mux.output_info(0).type_name, "Vector<3>");
  EXPECT_EQ(mux.output_info(0).feedthrough, (std::vector<int>{0, 1, 2}));
}

TEST(Mux, ConnectingAVectorToAScalarInputIsAnError) {
  DiagramBuilder b;
  b.Add<SineSource<3>>("s", V3::Ones(), V3::Ones());
  b.Add<Mux<3>>("mux");
  b.Connect("s.y", "mux.u0");
  test::ExpectInputError([&] { b.Build(); },
                         {"type mismatch", "s.y", "Vector<3>", "mux.u0", "double"});
}

TEST(Mux, RejectsBadPeriod) {
  test::ExpectInputError([] { Mux<2>("mux", -1.0); }, {"Mux<2> 'mux'", "'period'"});
}

}  // namespace
}  // namespace braver
