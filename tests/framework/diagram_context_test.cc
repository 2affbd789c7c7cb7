#include "systems/framework/diagram_context.h"

#include <gtest/gtest.h>

#include "systems/framework/diagram_builder.h"
#include "systems/framework/simulator.h"
#include "tests/framework/test_blocks.h"

namespace braver {
namespace {

// A diagram input without a default cannot run until it is fixed; a fixed value feeds every
// inner input behind it and can be changed between AdvanceTo calls.
TEST(DiagramContext, FixedExportedInputFeedsEveryInnerInput) {
  DiagramBuilder b("open_loop");
  auto& s1 = b.Add<test::Scale>("s1", 2.0);
  auto& s2 = b.Add<test::Scale>("s2", -3.0);
  b.ExportInput(s1.u, "u");
  b.ExportInput(s2.u, "u");
  auto d = b.Build();
  Simulator sim(*d);
  EXPECT_THROW(sim.Initialize(), InputError);
  double& u = *static_cast<double*>(sim.context().FixExportedInput(0).raw());
  u = 1.5;
  sim.AdvanceTo(0.01);
  EXPECT_EQ(sim.context().Get(s1.y), 3.0);
  EXPECT_EQ(sim.context().Get(s2.y), -4.5);
  u = -2.0;
  sim.AdvanceTo(0.02);
  EXPECT_EQ(sim.context().Get(s1.y), -4.0);
  EXPECT_EQ(sim.context().Get(s2.y), 6.0);
}

// Fixing a connected input replaces its source for that context only.
TEST(DiagramContext, FixedLeafInputReplacesItsConnection) {
  DiagramBuilder b("top");
  auto& clock = b.Add<test::Clock>("clock");
  auto& s = b.Add<test::Scale>("s", 10.0);
  b.Connect(clock.y, s.u);
  auto d = b.Build();
  Simulator fixed(*d), free(*d);
  const int leaf = d->FindLeaf("s");
  *static_cast<double*>(fixed.context().FixInput(leaf, 0).raw()) = 0.25;
  fixed.AdvanceTo(0.5);
  free.AdvanceTo(0.5);
  EXPECT_EQ(fixed.context().Get(s.y), 2.5);
  EXPECT_EQ(free.context().Get(s.y), 10.0 * 0.5);
  EXPECT_THROW(fixed.context().FixInput(leaf, 1), InputError);
}

}  // namespace
}  // namespace braver
