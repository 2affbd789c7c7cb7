#include "systems/primitives/sine_source.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "systems/framework/diagram_builder.h"
#include "systems/framework/simulator.h"
#include "tests/block_test_util.h"

namespace braver {
namespace {

using V2 = Eigen::Vector2d;

TEST(SineSource, MatchesItsFormulaAtEveryTick) {
  DiagramBuilder b;
  auto& s = b.Add<SineSource<2>>("s", V2(2.0, 0.5), V2(3.0, 0.25), V2(0.1, -1.0), V2(1.0, -4.0));
  auto diagram = b.Build();
  Simulator sim(*diagram);
  double max_err = 0.0;
  for (long tick = 0; tick <= 4000; ++tick) {
    const double t = tick * 0.5e-3;
    sim.AdvanceTo(t);
    const V2 y = sim.context().Get(s.y());
    const double pi = std::numbers::pi;
    max_err = std::max(max_err, std::abs(y[0] - (1.0 + 2.0 * std::sin(2 * pi * 3.0 * t + 0.1))));
    max_err = std::max(max_err, std::abs(y[1] - (-4.0 + 0.5 * std::sin(2 * pi * 0.25 * t - 1.0))));
  }
  EXPECT_LT(max_err, 1e-14);
  EXPECT_EQ(s.num_inputs(), 0);
  EXPECT_EQ(s.kind(), "SineSource<2>");
}

TEST(SineSource, HeldBetweenItsSamples) {
  DiagramBuilder b;
  auto& s = b.Add<SineSource<2>>("s", V2(1.0, 1.0), V2(7.0, 7.0), V2::Zero(), V2::Zero(), 0.002);
  auto diagram = b.Build();
  Simulator sim(*diagram);
  for (long tick = 0; tick <= 400; ++tick) {
    sim.AdvanceTo(tick * 0.5e-3);
    EXPECT_EQ(sim.context().Get(s.y()), s.ValueAt((tick / 4) * 0.002)) << "tick " << tick;
  }
}

TEST(SineSource, RejectsBadParameters) {
  test::ExpectInputError([] { SineSource<2>("s", V2(1, NAN), V2(1, 1)); },
                         {"SineSource<2> 's'", "'amplitude'"});
  test::ExpectInputError([] { SineSource<2>("s", V2(1, 1), V2(-1, 1)); },
                         {"'s'", "'frequency_hz'", "Hz"});
  test::ExpectInputError([] { SineSource<2>("s", V2(1, 1), V2(1, 1), V2(NAN, 0)); },
                         {"'s'", "'phase_rad'"});
  test::ExpectInputError(
      [] { SineSource<2>("s", V2(1, 1), V2(1, 1), V2::Zero(), V2(0, HUGE_VAL)); },
      {"'s'", "'offset'"});
  test::ExpectInputError([] { SineSource<2>("s", V2(1, 1), V2(1, 1), V2::Zero(), V2::Zero(), -1); },
                         {"'s'", "'period'"});
}

}  // namespace
}  // namespace braver
