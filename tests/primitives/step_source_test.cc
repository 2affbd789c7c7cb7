#include "systems/primitives/step_source.h"

#include <gtest/gtest.h>

#include <cmath>

#include "systems/framework/diagram_builder.h"
#include "systems/framework/simulator.h"
#include "tests/block_test_util.h"

namespace braver {
namespace {

using V3 = Eigen::Vector3d;

TEST(StepSource, ZeroBeforeStartAmplitudeFromStart) {
  const V3 a(1.0, -2.0, 0.5);
  DiagramBuilder b;
  auto& s = b.Add<StepSource<3>>("s", a, 0.3);  // 0.3 s = tick 600 exactly
  auto diagram = b.Build();
  Simulator sim(*diagram);
  for (long tick = 0; tick <= 1000; ++tick) {
    sim.AdvanceTo(tick * 0.5e-3);
    EXPECT_EQ(sim.context().Get(s.y()), tick < 600 ? V3::Zero() : a) << "tick " << tick;
  }
}

TEST(StepSource, EdgeGivenAsASumOfRoundedTimes) {
  StepSource<1> s("s", Eigen::Matrix<double, 1, 1>(1.0), 0.1 + 0.2);  // 0.30000000000000004
  EXPECT_EQ(s.ValueAt(600 * 0.5e-3)[0], 1.0);
  EXPECT_EQ(s.ValueAt(599 * 0.5e-3)[0], 0.0);
}

TEST(StepSource, RejectsBadParameters) {
  test::ExpectInputError([] { StepSource<3>("s", V3(1, NAN, 1), 0.0); },
                         {"StepSource<3> 's'", "'amplitude'"});
  test::ExpectInputError([] { StepSource<3>("s", V3::Ones(), NAN); }, {"'s'", "'start_s'"});
  test::ExpectInputError([] { StepSource<3>("s", V3::Ones(), 0.0, -2.0); }, {"'s'", "'period'"});
}

}  // namespace
}  // namespace braver
