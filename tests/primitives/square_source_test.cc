#include "systems/primitives/square_source.h"

#include <gtest/gtest.h>

#include <cmath>

#include "systems/framework/diagram_builder.h"
#include "systems/framework/simulator.h"
#include "tests/block_test_util.h"

namespace braver {
namespace {

using V2 = Eigen::Vector2d;

// 2.5 Hz from 0.1 s: cycles of 800 ticks of 0.5 ms, +amplitude for the first 400, -amplitude for
// the next 400; zero before the start.
TEST(SquareSource, PlusThenMinusInEachCycle) {
  const V2 a(3.0, -1.0);
  DiagramBuilder b;
  auto& s = b.Add<SquareSource<2>>("sq", a, 2.5, 0.1);
  auto diagram = b.Build();
  Simulator sim(*diagram);
  for (long tick = 0; tick <= 4000; ++tick) {
    sim.AdvanceTo(tick * 0.5e-3);
    V2 expected = V2::Zero();
    if (tick >= 200) expected = ((tick - 200) % 800) < 400 ? a : V2(-a);
    EXPECT_EQ(sim.context().Get(s.y()), expected) << "tick " << tick;
  }
}

TEST(SquareSource, RejectsBadParameters) {
  test::ExpectInputError([] { SquareSource<2>("sq", V2(1, 1), 0.0); },
                         {"SquareSource<2> 'sq'", "'frequency_hz'"});
  test::ExpectInputError([] { SquareSource<2>("sq", V2(1, 1), NAN); }, {"'sq'", "'frequency_hz'"});
  test::ExpectInputError([] { SquareSource<2>("sq", V2(1, NAN), 1.0); }, {"'sq'", "'amplitude'"});
  test::ExpectInputError([] { SquareSource<2>("sq", V2(1, 1), 1.0, HUGE_VAL); },
                         {"'sq'", "'start_s'"});
  test::ExpectInputError([] { SquareSource<2>("sq", V2(1, 1), 1.0, 0.0, -1.0); },
                         {"'sq'", "'period'"});
}

}  // namespace
}  // namespace braver
