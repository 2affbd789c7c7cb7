// RealtimePacer: samples start no earlier than their absolute deadlines, the simulation is the
// same as unpaced, a sample that overruns is counted as a miss, and the percentiles are the
// nearest-rank ones.
#include "systems/framework/realtime_pacer.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "systems/framework/diagram_builder.h"
#include "systems/framework/input_error.h"
#include "tests/allocation_counter.h"
#include "tests/framework/test_blocks.h"

namespace braver {
namespace {

// Sleeps `stall_ms` in the Update of the sample at `stall_at` s (a stand-in for an overrun).
class Staller final : public System {
 public:
  Staller(std::string name, double stall_at, int stall_ms) : System(std::move(name)), at_(stall_at), ms_(stall_ms) {
    DeclarePeriod(2e-3);
    x = DeclareState<double>("x", 0.0);
  }
  void Update(Context& c) const override {
    if (std::abs(c.time() - at_) < 1e-9) std::this_thread::sleep_for(std::chrono::milliseconds(ms_));
  }
  StateIndex<double> x;

 private:
  double at_;
  int ms_;
};

struct Rig {
  explicit Rig(double stall_at = -1.0) {
    DiagramBuilder b("paced");
    auto& clock = b.Add<test::Clock>("clock", 2e-3);
    auto& acc = b.Add<test::Accumulate>("acc", 2e-3);
    b.Add<Staller>("staller", stall_at, 12);
    b.Connect(clock.y, acc.u);
    y = acc.y;
    diagram = b.Build();
  }
  std::unique_ptr<Diagram> diagram;
  OutputPort<double> y;
};

TEST(RealtimePacer, SamplesWaitForTheirDeadlinesAndSimulateAsUnpaced) {
  Rig paced_rig, free_rig;
  Simulator paced(*paced_rig.diagram), free(*free_rig.diagram);
  RealtimePacer pacer(paced, RealtimeOptions{}, 0.2);
  const auto t0 = std::chrono::steady_clock::now();
  const SimResult r = pacer.AdvanceTo(0.2);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  free.AdvanceTo(0.2);
  EXPECT_NEAR(r.time, 0.2, 1e-12);
  // 100 samples of 2 ms, the last starting at its deadline 0.198 s after the first.
  EXPECT_GE(wall, 0.198);
  EXPECT_EQ(paced.context().Get(paced_rig.y), free.context().Get(free_rig.y));  // sum of k T, k < 100
  EXPECT_DOUBLE_EQ(paced.context().Get(paced_rig.y), 2e-3 * 99 * 100 / 2);
  const RealtimeStats s = pacer.stats();
  EXPECT_EQ(s.samples, 100);
  EXPECT_GE(s.latency_us.median, 0.0);  // never before the deadline
  EXPECT_LE(s.latency_us.median, s.latency_us.p99);
  EXPECT_LE(s.latency_us.p99, s.latency_us.max);
  EXPECT_EQ(s.scheduler, "SCHED_OTHER");
  EXPECT_EQ(s.setup, "");
}

// A 12 ms stall inside one 2 ms sample: that sample misses its deadline, and the next ones,
// started late, are still all run (none skipped).
// One sample per Simulator::AdvanceTo: the pacer promises not to touch the context between
// its samples, so each sample is evaluated once (Initialize, 25 samples, none twice), and the
// caller's setting is restored afterwards.
TEST(RealtimePacer, EachSampleIsEvaluatedOnce) {
  DiagramBuilder b("paced");
  auto& clock = b.Add<test::CountingClock>("clock", 2e-3);
  auto& acc = b.Add<test::Accumulate>("acc", 2e-3);
  b.Connect(clock.y, acc.u);
  auto d = b.Build();
  Simulator sim(*d);
  RealtimePacer pacer(sim, RealtimeOptions{}, 0.05);
  pacer.AdvanceTo(0.05);
  EXPECT_EQ(clock.evaluations, 1 + 25);
  EXPECT_FALSE(sim.reuse_outputs());
  EXPECT_DOUBLE_EQ(sim.context().Get(acc.y), 2e-3 * 24 * 25 / 2);
}

TEST(RealtimePacer, AnOverrunIsAMissAndNoSampleIsSkipped) {
  Rig rig(0.05);
  Simulator sim(*rig.diagram);
  RealtimePacer pacer(sim, RealtimeOptions{}, 0.1);
  pacer.AdvanceTo(0.1);
  const RealtimeStats s = pacer.stats();
  EXPECT_EQ(s.samples, 50);
  EXPECT_GE(s.misses, 1);
  EXPECT_GE(s.compute_us.max, 12000.0);
  EXPECT_GE(s.latency_us.max, 12000.0 - 2000.0);  // the sample after the stall started >= 10 ms late
  EXPECT_DOUBLE_EQ(sim.context().Get(rig.y), 2e-3 * 49 * 50 / 2);
}

// The paced loop allocates nothing (buffers sized by the constructor).
TEST(RealtimePacer, ThePacedLoopAllocatesNothing) {
  test::ExpectCounterSeesEveryAllocator();
  Rig rig;
  Simulator sim(*rig.diagram);
  sim.Initialize();
  RealtimePacer pacer(sim, RealtimeOptions{}, 0.05);
  const long before = test::AllocationCount();
  pacer.AdvanceTo(0.05);
  EXPECT_EQ(test::AllocationCount() - before, 0);
  EXPECT_EQ(pacer.stats().samples, 25);
}

// SCHED_FIFO is either granted or refused with a note naming it; the run happens either way.
TEST(RealtimePacer, RealtimePriorityIsGrantedOrExplained) {
  Rig rig;
  Simulator sim(*rig.diagram);
  RealtimeOptions o;
  o.rt_priority = 10;
  RealtimePacer pacer(sim, o, 0.02);
  pacer.AdvanceTo(0.02);
  const RealtimeStats s = pacer.stats();
  EXPECT_EQ(s.samples, 10);
  if (s.scheduler == "SCHED_FIFO priority 10") {
    EXPECT_THAT(s.setup, ::testing::Not(::testing::HasSubstr("SCHED_FIFO")));
  } else {
    EXPECT_EQ(s.scheduler, "SCHED_OTHER");
    EXPECT_THAT(s.setup, ::testing::HasSubstr("SCHED_FIFO priority 10 refused"));
  }
  EXPECT_TRUE(s.memory_locked || s.setup.find("mlockall refused") != std::string::npos);
  EXPECT_EQ(sched_getscheduler(0), SCHED_OTHER);  // restored
}

TEST(RealtimePacer, BadOptionsAreNamed) {
  Rig rig;
  Simulator sim(*rig.diagram);
  RealtimeOptions o;
  o.rt_priority = 120;
  EXPECT_THROW(RealtimePacer(sim, o, 1.0), InputError);
  o.rt_priority = 0;
  o.period_s = 1.3e-3;
  try {
    RealtimePacer(sim, o, 1.0);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("not a multiple of the base step"));
  }
}

// Nearest rank: of 1..1000, the median is 500, p99 990, p99.9 999, max 1000.
TEST(RealtimePacer, PercentilesAreNearestRank) {
  std::vector<double> v;
  for (int i = 1000; i >= 1; --i) v.push_back(i);
  const Percentiles p = ComputePercentiles(v);
  EXPECT_EQ(p.median, 500);
  EXPECT_EQ(p.p99, 990);
  EXPECT_EQ(p.p999, 999);
  EXPECT_EQ(p.max, 1000);
  std::vector<double> one{7.0};
  EXPECT_EQ(ComputePercentiles(one).p999, 7.0);
  std::vector<double> none;
  EXPECT_EQ(ComputePercentiles(none).max, 0.0);
}

}  // namespace
}  // namespace braver
