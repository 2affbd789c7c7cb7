#pragma once
// A test harness for the controllers' gait-aware blocks (GroundEstimator, SlipDetector): the block
// under test in a diagram of its own, reading the robot model of a test-owned RobotState (through
// RobotModelBlock) and a test-owned GaitState, both changeable between ticks (500 Hz).
#include <memory>
#include <string>

#include "systems/controllers/robot_model_block.h"
#include "systems/framework/diagram_builder.h"
#include "systems/framework/simulator.h"
#include "tests/controllers/controller_test_util.h"

namespace braver::test {

template <class Block>
struct ModelGaitLoop {
  RobotState state;
  GaitState gait;  // both legs standing until the test says otherwise
  std::unique_ptr<Diagram> diagram;
  std::unique_ptr<Simulator> sim;
  Block* block = nullptr;

  template <class Config>
  ModelGaitLoop(const std::string& name, const Config& config, const RobotState& initial) : state(initial) {
    DiagramBuilder b("d");
    auto& xs = b.Add<ValueSource<RobotState>>("state", &state);
    auto& gs = b.Add<ValueSource<GaitState>>("gait", &gait);
    auto& rm = b.Add<RobotModelBlock>("model", Prototype(), kPeriod);
    block = &b.Add<Block>(name, config, kPeriod);
    b.Connect(xs.y(), rm.state());
    b.Connect(rm.model(), block->model());
    b.Connect(gs.y(), block->gait());
    diagram = b.Build();
    sim = std::make_unique<Simulator>(*diagram);
    sim->Initialize();
  }
  ModelGaitLoop(const ModelGaitLoop&) = delete;  // the sources point into this object
  ModelGaitLoop& operator=(const ModelGaitLoop&) = delete;
};

}  // namespace braver::test
