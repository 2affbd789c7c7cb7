// Proves that stepping a built diagram allocates nothing on the heap: malloc and its relatives
// (so operator new and Eigen too) are counted around AdvanceTo (tests/allocation_counter.h).
#include <gtest/gtest.h>

#include "tests/allocation_counter.h"

#include <atomic>
#include <cstdlib>
#include <new>

#include "systems/framework/diagram_builder.h"
#include "systems/framework/log_sink.h"
#include "systems/framework/simulator.h"
#include "tests/framework/test_blocks.h"


namespace braver {
namespace {

TEST(SimulatorAllocation, TwentyBlockDiagramTicksWithoutHeapAllocation) {
  test::ExpectCounterSeesEveryAllocator();  // the counter sees malloc & co., new and Eigen
  using V12 = Eigen::Matrix<double, 12, 1>;
  DiagramBuilder b("twenty");
  auto& clock = b.Add<test::Clock>("clock");  // 1 block
  auto* s = &b.Add<test::Scale>("s0", 1.001);  // 8 scalar blocks, every base step
  b.Connect(clock.y, s->u);
  for (int i = 1; i < 8; ++i) {
    auto& n = b.Add<test::Scale>("s" + std::to_string(i), 0.999);
    b.Connect(s->y, n.u);
    s = &n;
  }
  auto& acc = b.Add<test::Accumulate>("acc", 2e-3);  // 1 stateful block at 500 Hz
  b.Connect(s->y, acc.u);
  auto& vsrc = b.Add<test::VectorClock<12>>("vclock");  // 1 vector source
  auto* v = &b.Add<test::Pass<V12>>("v0", 2e-3);  // 7 vector blocks at 500 Hz
  b.Connect(vsrc.y, v->u);
  for (int i = 1; i < 7; ++i) {
    auto& n = b.Add<test::Pass<V12>>("v" + std::to_string(i), 2e-3);
    b.Connect(v->y, n.u);
    v = &n;
  }
  auto& rec = b.Add<test::Recorder>("rec", 2e-3, 100000);  // 1 recorder
  b.Connect(acc.y, rec.u);
  auto& log = b.Add<LogSink>("log", 2e-3, 60.0);  // 1 log sink: 20 blocks
  b.Connect(acc.y, log.AddChannel<double>("acc", {"acc"}, {"m"}));
  b.Connect(v->y, log.AddChannel<V12>("v", {"v0", "v1", "v2", "v3", "v4", "v5", "v6", "v7", "v8", "v9", "v10", "v11"}));
  auto d = b.Build();
  ASSERT_EQ(d->schedule().leaves.size(), 20u);

  Simulator sim(*d);
  sim.AddStopCondition("finite", [&](const DiagramContext& c) -> std::optional<std::string> {
    if (!std::isfinite(c.Get(acc.y))) return "acc is not finite";
    return std::nullopt;
  });
  sim.Initialize();
  const long before = test::AllocationCount();
  const SimResult r = sim.AdvanceTo(10000 * 0.5e-3);  // 10,000 ticks
  const long after = test::AllocationCount();
  EXPECT_EQ(r.ticks, 10000);
  EXPECT_FALSE(r.stopped);
  EXPECT_EQ(after - before, 0) << "heap allocations during AdvanceTo";
  EXPECT_EQ(log.num_rows(sim.context().Of(log)), 2500);
  // The counter does count: making a context allocates.
  const long c0 = test::AllocationCount();
  { Simulator other(*d); }
  EXPECT_GT(test::AllocationCount(), c0);
}

}  // namespace
}  // namespace braver
