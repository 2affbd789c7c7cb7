// The walking controller's 500 Hz tick allocates nothing on the heap: global operator new is
// replaced and counted while the controller runs on recorded walking states (after a warm-up
// that sizes everything).
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "diagrams/state_replay.h"
#include "diagrams/walk_loop.h"
#include "systems/framework/diagram_builder.h"
#include "systems/framework/simulator.h"

namespace {
std::atomic<long> g_allocations{0};
}

void* operator new(std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void* operator new(std::size_t n, std::align_val_t a) {
  ++g_allocations;
  const std::size_t al = static_cast<std::size_t>(a);
  if (void* p = std::aligned_alloc(al, (n + al - 1) / al * al)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }

namespace braver {
namespace {

TEST(ControllerAllocation, ControllerTickOnRecordedWalkingStatesAllocatesNothing) {
  WalkOptions o;
  const std::vector<RobotState> states = RecordWalkStates(o, 4.0);
  const RobotModel model(UrdfModel::BraverUrdfPath());
  DiagramBuilder b("replay");
  auto& replay = b.Add<StateReplay>("replay", states, 2e-3);
  auto& controller = b.Add(BuildWalkingController(model, ControllerConfig{}, "dense"));
  b.Connect(replay.state(), controller.GetInput<RobotState>("state"));
  auto d = b.Build();
  Simulator sim(*d);
  sim.AdvanceTo(1.0);  // warm-up: every contact set's QP solved at least once
  const long before = g_allocations.load();
  sim.AdvanceTo(4.0);  // 1500 controller ticks through both single and double supports
  EXPECT_EQ(g_allocations.load() - before, 0) << "heap allocations in 1500 controller ticks";
  const auto tau = sim.context().Get(controller.GetOutput<Eigen::Matrix<double, 6, 1>>("tau"));
  EXPECT_TRUE(tau.allFinite());
  EXPECT_GT(tau.norm(), 0.1);
}

}  // namespace
}  // namespace braver
