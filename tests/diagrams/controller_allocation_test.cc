// The walking controller's 500 Hz tick allocates nothing on the heap: malloc and its relatives
// (tests/allocation_counter.h) are counted while the controller runs on recorded walking states (after a warm-up
// that sizes everything).
#include <gtest/gtest.h>

#include "tests/allocation_counter.h"

#include <atomic>
#include <cstdlib>
#include <new>

#include "diagrams/state_replay.h"
#include "diagrams/walk_loop.h"
#include "systems/framework/diagram_builder.h"
#include "systems/framework/simulator.h"


namespace braver {
namespace {

TEST(ControllerAllocation, ControllerTickOnRecordedWalkingStatesAllocatesNothing) {
  test::ExpectCounterSeesEveryAllocator();  // the counter sees malloc & co., new and Eigen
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
  const long before = test::AllocationCount();
  sim.AdvanceTo(4.0);  // 1500 controller ticks through both single and double supports
  EXPECT_EQ(test::AllocationCount() - before, 0) << "heap allocations in 1500 controller ticks";
  const auto tau = sim.context().Get(controller.GetOutput<Eigen::Matrix<double, 6, 1>>("tau"));
  EXPECT_TRUE(tau.allFinite());
  EXPECT_GT(tau.norm(), 0.1);
}

}  // namespace
}  // namespace braver
