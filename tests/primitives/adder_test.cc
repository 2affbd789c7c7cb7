#include "systems/primitives/adder.h"

#include <gtest/gtest.h>

#include "systems/framework/diagram_builder.h"
#include "systems/framework/simulator.h"
#include "systems/primitives/constant.h"
#include "tests/block_test_util.h"

namespace braver {
namespace {

using V2 = Eigen::Vector2d;

TEST(Adder, SignedSumOfItsInputs) {
  DiagramBuilder b;
  auto& a = b.Add<Constant<2>>("a", V2(1.0, 2.0));
  auto& c = b.Add<Constant<2>>("c", V2(10.0, 20.0));
  auto& d = b.Add<Constant<2>>("d", V2(100.0, 200.0));
  auto& sum = b.Add<Adder<2>>("sum", 3, std::vector<double>{1.0, -1.0, 1.0});
  auto& plain = b.Add<Adder<2>>("plain", 2);
  b.Connect(a.y(), sum.u(0));
  b.Connect(c.y(), sum.u(1));
  b.Connect(d.y(), sum.u(2));
  b.Connect("a.y", "plain.u0");
  b.Connect("d.y", "plain.u1");
  auto diagram = b.Build();
  Simulator sim(*diagram);
  sim.AdvanceTo(0.0);
  EXPECT_EQ(sim.context().Get(sum.y()), V2(91.0, 182.0));
  EXPECT_EQ(sim.context().Get(plain.y()), V2(101.0, 202.0));
  EXPECT_EQ(sum.output_info(0).feedthrough, (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(sum.InputNames(), "u0, u1, u2");
}

TEST(Adder, UnconnectedTermIsABuildError) {
  DiagramBuilder b;
  auto& a = b.Add<Constant<2>>("a", V2(1.0, 2.0));
  auto& sum = b.Add<Adder<2>>("sum", 2);
  b.Connect(a.y(), sum.u(0));
  test::ExpectInputError([&] { b.Build(); }, {"sum.u1"});
}

TEST(Adder, RejectsBadParameters) {
  test::ExpectInputError([] { Adder<2>("sum", 0); }, {"Adder<2> 'sum'", "'num_inputs'"});
  test::ExpectInputError([] { Adder<2>("sum", 2, {1.0}); },
                         {"'sum'", "'signs'", "one entry per input"});
  test::ExpectInputError([] { Adder<2>("sum", 2, {1.0, 2.0}); }, {"'sum'", "'signs'", "+1 and -1"});
  test::ExpectInputError([] { Adder<2>("sum", 2, {}, -1.0); }, {"'sum'", "'period'"});
}

}  // namespace
}  // namespace braver
