#include "systems/framework/simulator.h"

#include <gtest/gtest.h>

#include "systems/framework/diagram_builder.h"
#include "tests/framework/test_blocks.h"

namespace braver {
namespace {

TEST(Simulator, TimeIsExactMultipleOfBaseStep) {
  DiagramBuilder b("top");
  auto& clock = b.Add<test::Clock>("clock");
  auto d = b.Build();
  Simulator sim(*d);
  const SimResult r = sim.AdvanceTo(10.0);
  EXPECT_EQ(r.ticks, 20000);
  EXPECT_EQ(r.time, 20000 * 0.5e-3);
  EXPECT_EQ(sim.context().Get(clock.y), r.time);
}

// A 500 Hz block fed by a 2 kHz source sees the source's sample of its own sample instant; a
// 2 kHz block fed by a 500 Hz source sees the held value (zero-order hold).
TEST(Simulator, MultiRateSeesHeldSampleOfTheRightInstant) {
  DiagramBuilder b("top");
  b.SetBaseStep(0.5e-3);
  auto& fast = b.Add<test::Clock>("fast", 0.5e-3);
  auto& slow_rec = b.Add<test::Recorder>("slow_rec", 2e-3, 100);
  auto& slow = b.Add<test::Clock>("slow", 2e-3);
  auto& fast_rec = b.Add<test::Recorder>("fast_rec", 0.5e-3, 400);
  b.Connect(fast.y, slow_rec.u);
  b.Connect(slow.y, fast_rec.u);
  auto d = b.Build();
  Simulator sim(*d);
  sim.AdvanceTo(0.1);
  const auto& s = sim.context().Of(slow_rec).state(slow_rec.seen);
  ASSERT_EQ(s.size(), 50u);
  for (size_t k = 0; k < s.size(); ++k) EXPECT_DOUBLE_EQ(s[k], 2e-3 * k) << k;
  const auto& f = sim.context().Of(fast_rec).state(fast_rec.seen);
  ASSERT_EQ(f.size(), 200u);
  for (size_t k = 0; k < f.size(); ++k) EXPECT_DOUBLE_EQ(f[k], 2e-3 * (k / 4)) << k;
}

TEST(Simulator, UpdateUsesInputsOfTheSampleInstant) {
  DiagramBuilder b("top");
  auto& clock = b.Add<test::Clock>("clock");
  auto& acc = b.Add<test::Accumulate>("acc", 1e-3);
  b.Connect(clock.y, acc.u);
  auto d = b.Build();
  Simulator sim(*d);
  sim.AdvanceTo(0.005);  // samples at 0, 1, 2, 3, 4 ms
  EXPECT_NEAR(sim.context().Get(acc.y), (0 + 1 + 2 + 3 + 4) * 1e-3, 1e-15);
}

TEST(Simulator, StopConditionEndsRunWithReason) {
  DiagramBuilder b("top");
  auto& clock = b.Add<test::Clock>("clock");
  auto d = b.Build();
  Simulator sim(*d);
  sim.AddStopCondition("timeout", [&](const DiagramContext& c) -> std::optional<std::string> {
    if (c.Get(clock.y) >= 0.25) return "clock passed 0.25 s";
    return std::nullopt;
  });
  const SimResult r = sim.AdvanceTo(1.0);
  EXPECT_TRUE(r.stopped);
  EXPECT_EQ(r.reason, "timeout: clock passed 0.25 s");
  EXPECT_DOUBLE_EQ(r.time, 0.25);
  EXPECT_TRUE(sim.AdvanceTo(2.0).stopped);  // stays stopped
}

TEST(Simulator, FreshContextsRepeatTheRun) {
  DiagramBuilder b("top");
  auto& clock = b.Add<test::Clock>("clock");
  auto& acc = b.Add<test::Accumulate>("acc", 2e-3);
  b.Connect(clock.y, acc.u);
  auto d = b.Build();
  double first = 0;
  for (int run = 0; run < 3; ++run) {
    Simulator sim(*d);
    sim.AdvanceTo(1.0);
    if (run == 0) first = sim.context().Get(acc.y);
    EXPECT_EQ(sim.context().Get(acc.y), first);
  }
}

TEST(Simulator, AdvanceInPiecesEqualsOneStretch) {
  DiagramBuilder b("top");
  auto& clock = b.Add<test::Clock>("clock");
  auto& acc = b.Add<test::Accumulate>("acc", 2e-3);
  b.Connect(clock.y, acc.u);
  auto d = b.Build();
  Simulator one(*d), pieces(*d);
  one.AdvanceTo(1.0);
  for (int i = 1; i <= 100; ++i) pieces.AdvanceTo(0.01 * i);
  EXPECT_EQ(one.context().Get(acc.y), pieces.context().Get(acc.y));
}

}  // namespace
}  // namespace braver
