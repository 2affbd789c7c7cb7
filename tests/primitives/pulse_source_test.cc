#include "systems/primitives/pulse_source.h"

#include <gtest/gtest.h>

#include <cmath>

#include "systems/framework/diagram_builder.h"
#include "systems/framework/simulator.h"
#include "tests/block_test_util.h"

namespace braver {
namespace {

using V2 = Eigen::Vector2d;

// Amplitude on [start, start + duration): 0.1 s from 0.25 s is 200 ticks of 0.5 ms, and the
// sampled impulse is amplitude * duration exactly.
TEST(PulseSource, OnDuringItsHalfOpenInterval) {
  const V2 a(40.0, -10.0);
  DiagramBuilder b;
  auto& s = b.Add<PulseSource<2>>("push", a, 0.25, 0.1);
  auto diagram = b.Build();
  Simulator sim(*diagram);
  V2 impulse = V2::Zero();
  for (long tick = 0; tick <= 1000; ++tick) {
    sim.AdvanceTo(tick * 0.5e-3);
    const bool on = tick >= 500 && tick < 700;
    const V2 y = sim.context().Get(s.y());
    EXPECT_EQ(y, on ? a : V2::Zero()) << "tick " << tick;
    impulse += y * 0.5e-3;
  }
  EXPECT_NEAR(impulse[0], 40.0 * 0.1, 1e-12);
  EXPECT_NEAR(impulse[1], -10.0 * 0.1, 1e-12);
}

TEST(PulseSource, RejectsBadParameters) {
  test::ExpectInputError([] { PulseSource<2>("p", V2(1, 1), 0.0, 0.0); },
                         {"PulseSource<2> 'p'", "'duration_s'"});
  test::ExpectInputError([] { PulseSource<2>("p", V2(1, 1), 0.0, -1.0); }, {"'p'", "'duration_s'"});
  test::ExpectInputError([] { PulseSource<2>("p", V2(1, 1), NAN, 1.0); }, {"'p'", "'start_s'"});
  test::ExpectInputError([] { PulseSource<2>("p", V2(NAN, 1), 0.0, 1.0); }, {"'p'", "'amplitude'"});
  test::ExpectInputError([] { PulseSource<2>("p", V2(1, 1), 0.0, 1.0, -1.0); },
                         {"'p'", "'period'"});
}

}  // namespace
}  // namespace braver
