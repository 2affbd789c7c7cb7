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

// Stepping one 2 ms sample per call: by default each call computes its first tick's outputs
// again (201 evaluations for 100 samples: Initialize, then 2 per call); with reuse, once per
// sample (101), and the accumulated result equals the one of a single call over the stretch.
TEST(Simulator, ReuseOutputsEvaluatesEachSampleOnce) {
  for (bool reuse : {false, true}) {
    DiagramBuilder b("top");
    auto& clock = b.Add<test::CountingClock>("clock", 2e-3);
    auto& acc = b.Add<test::Accumulate>("acc", 2e-3);
    b.Connect(clock.y, acc.u);
    auto d = b.Build();
    Simulator one(*d), pieces(*d);
    one.AdvanceTo(0.2);
    const long single = clock.evaluations;
    EXPECT_EQ(single, 1 + 100 + 1) << "Initialize, 100 samples, the final time";
    pieces.set_reuse_outputs(reuse);
    EXPECT_EQ(pieces.reuse_outputs(), reuse);
    for (int k = 1; k <= 100; ++k) pieces.AdvanceTo(2e-3 * k);
    EXPECT_EQ(clock.evaluations - single, reuse ? 1 + 100 : 1 + 2 * 100) << "reuse " << reuse;
    EXPECT_EQ(pieces.context().Get(acc.y), one.context().Get(acc.y));
    EXPECT_EQ(pieces.context().Get(clock.y), 0.2);
  }
}

// The default keeps the contract that an input fixed between calls takes effect at the tick
// where the next call starts (the update there sees it through the feedthrough block); with
// reuse that tick keeps the outputs computed before the change: set_reuse_outputs(true) is the
// caller's promise not to write between calls.
TEST(Simulator, InputFixedBetweenCallsTakesEffectAtOnceUnlessReused) {
  for (bool reuse : {false, true}) {
    DiagramBuilder b("top");
    auto& pass = b.Add<test::Scale>("pass", 1.0);
    auto& acc = b.Add<test::Accumulate>("acc", 0.5e-3);
    b.Connect(pass.y, acc.u);
    b.ExportInput(pass.u, "u");
    auto d = b.Build();
    Simulator sim(*d);
    sim.set_reuse_outputs(reuse);
    double& u = *static_cast<double*>(sim.context().FixExportedInput(0).raw());
    u = 1.0;
    sim.AdvanceTo(1e-3);  // ticks 0, 1 add 1 each
    u = 10.0;
    sim.AdvanceTo(2e-3);  // ticks 2, 3 add 10 each (reuse: tick 2 still adds 1)
    EXPECT_EQ(sim.context().Get(acc.y), reuse ? 13.0 : 22.0) << "reuse " << reuse;
  }
}

}  // namespace
}  // namespace braver
