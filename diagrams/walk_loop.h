#pragma once
// The closed loop of the paper's Fig. 2: the BRAVER plant, the walking controller (gait
// scheduler, foot placement, swing trajectory, trunk planner, whole-body planner, KinWBC, torque
// QP, joint feedback) as a nested diagram, the disturbance source, and the log.
//
// The controller reads the plant's true state (state estimation and the disturbance
// estimators plug into its `state` and `external_wrench` inputs; W_ext is zero here).
#include <memory>
#include <string>
#include <vector>

#include "plants/braver_plant.h"
#include "plants/disturbance_spec.h"
#include "systems/controllers/controller_config.h"
#include "systems/framework/diagram.h"
#include "systems/framework/log_sink.h"

namespace braver {

struct WalkOptions {
  PlantConfig plant;            // initial_joint_positions empty: BraverNominalStance()
  ControllerConfig controller;
  std::vector<DisturbanceSpec> disturbances;
  double speed = 0.05;          // m/s, commanded forward speed (world x)
  double lateral_speed = 0.0;   // m/s
  double duration_s = 30.0;     // the log holds this long a run
  std::string qp_solver = "dense";  // dense | ipopt
  double log_period_s = 2e-3;
};

struct WalkLoop {
  std::unique_ptr<Diagram> diagram;
  const BraverPlant* plant = nullptr;  // owned by the diagram
  const LogSink* log = nullptr;
  const System* controller = nullptr;  // the nested controller diagram
  std::unique_ptr<RobotModel> model;   // a model of the robot for the caller (joint names, limits)
  OutputPort<Eigen::Matrix<double, 6, 1>> tau;  // the controller's torques (N m)
  OutputPort<JointCommand> command;             // tau^cmd and the QP failure counts
};

// The controller alone as a diagram "controller" with inputs state (RobotState),
// external_wrench (Vector<6>, W_ext, default 0), command (Vector<3>: vx, vy m/s, yaw rate
// rad/s; default 0) and outputs tau (Vector<6>), joint_command (JointCommand), body (BodyReference),
// gait (GaitState). The diagram keeps its own copy of `model`. qp_solver: dense | ipopt.
std::unique_ptr<Diagram> BuildWalkingController(const RobotModel& model, const ControllerConfig& config,
                                                const std::string& qp_solver);

WalkLoop BuildWalkLoop(const WalkOptions& options);

}  // namespace braver
