#pragma once
// The closed loop of the paper's Fig. 2: the BRAVER plant, the walking controller (gait
// scheduler, foot placement, swing trajectory, trunk planner, whole-body planner, KinWBC, torque
// QP, joint feedback) as a nested diagram, the disturbance source, and the log.
//
// The controller reads the plant's true state (state estimation and the disturbance
// estimators plug into its `state` and `external_wrench` inputs; W_ext is zero here).
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "plants/braver_plant.h"
#include "plants/disturbance_spec.h"
#include "systems/estimators/mahony_filter.h"
#include "systems/primitives/actuator_model.h"
#include "systems/sensors/imu_model.h"
#include "systems/sensors/joint_encoders.h"
#include "systems/controllers/controller_config.h"
#include "systems/framework/diagram.h"
#include "systems/framework/diagram_builder.h"
#include "systems/framework/log_sink.h"

namespace braver {

struct WalkOptions {
  PlantConfig plant;            // initial_joint_positions empty: BraverNominalStance()
  ControllerConfig controller;
  std::vector<DisturbanceSpec> disturbances;
  double speed = 0.05;          // m/s, commanded forward speed (world x)
  // Commanded forward speed as knots (t s, v_x m/s), linear between them and held outside
  // (PiecewiseLinearSource); empty: the constant `speed`. RunWalk's summary then measures
  // drift_x_m from the profile's path.
  std::vector<Eigen::Vector2d> speed_profile;
  double lateral_speed = 0.0;   // m/s
  // rad/s, commanded yaw rate (third entry of the controller's command): the trunk planner's
  // heading reference integrates it; the feet step in the torso's heading frame. The velocity
  // commands stay in world (speed along world x, lateral_speed along world y).
  double yaw_rate = 0.0;
  double duration_s = 30.0;     // the log holds this long a run
  std::string qp_solver = "dense";  // dense | ipopt
  double log_period_s = 2e-3;

  // Sensors and estimation (issue 5). Observers run side by side on the same signals and are
  // all logged; the one named by `estimator` feeds W_ext to the trunk planner when
  // `compensation` is on.
  bool sensors = true;               // false: the bare loop of Fig. 2 (no IMU, encoders, estimators)
  ImuConfig imu;                     // noise, bias, seed (noiseless by default)
  // Observer specs "name[:param...]" of the observer registry (systems/estimators/observer_registry.h):
  // "proposed", "lowlag", "gm:<cut-off Hz>" (e.g. gm:10), or any observer a program registered.
  std::vector<std::string> observers = {"proposed"};
  std::string estimator = "proposed";  // the observer spec whose estimate is W_ext (appended to `observers` if absent)
  bool moving_average = true;        // eq. 18 in the proposed estimator
  bool compensation = false;         // feed the chosen estimate to the trunk planner (eq. 21)
  bool estimated_state = false;      // the controller reads the base state estimator, not the truth
  // What the disturbance observers' robot model (M, h, J, CoM, momentum) is evaluated at:
  // false (default): the base state estimator's state (IMU + encoders + leg odometry), i.e. the
  // observers are proprioceptive whatever the controller reads; true: the controller's state.
  bool observers_on_controller_state = false;
  // Fault injection (README "Faults and the robustness matrix"). The plant's model error and
  // terrain are in `plant` (plant.model_error, plant.terrain); the controller's model is read
  // from `model_urdf_path` (empty: the plant's URDF file, without the plant's model error).
  std::string model_urdf_path;
  // IMU samples lost (every field NaN, ImuDropout) during [start, start + duration), s.
  double imu_nan_start_s = -1.0, imu_nan_duration_s = 0.0;
  JointEncodersConfig encoders;      // noise, quantization, seed; the period follows the controller
  // Joint `encoder_stuck_joint`'s reading held during [start, start + duration) (EncoderStuck); -1: none.
  int encoder_stuck_joint = -1;
  double encoder_stuck_start_s = 0.0, encoder_stuck_duration_s = 0.0;
  // Where the IMU's orientation comes from: "exact" (the IMU model's true R) or "mahony" (the
  // MahonyFilter on its gyro and accelerometer, after the dropout).
  std::string attitude = "exact";
  MahonyFilterConfig mahony;
  // Between the controller and the plant: delay, torque noise, torque limit (ActuatorModel; the
  // identity by default, then not in the diagram). Logged as tau_applied_<joint> when present.
  ActuatorModelConfig actuators;
  // Called on the loop's builder (named "walk") after every block is added and connected, just
  // before Build(): the caller's own blocks beside the paper's (e.g. an observer written in
  // Python, python/), connected by name ("plant.state", "proposed.wrench", ...).
  std::function<void(DiagramBuilder&)> extend;
};

struct WalkLoop {
  std::unique_ptr<Diagram> diagram;
  const BraverPlant* plant = nullptr;  // owned by the diagram
  const LogSink* log = nullptr;
  const System* controller = nullptr;  // the nested controller diagram
  std::unique_ptr<RobotModel> model;   // a model of the robot for the caller (joint names, limits)
  OutputPort<Eigen::Matrix<double, 6, 1>> tau;  // the controller's torques (N m)
  OutputPort<JointCommand> command;             // tau^cmd and the QP failure counts
  std::vector<std::string> observer_names;      // log names: proposed, gm100, gm0.1, ...
};

// The observer spec of `--estimator NAME --gm-cutoff HZ` (the older spelling of gm:HZ): "gm:HZ"
// for NAME gm, NAME itself otherwise.
std::string EstimatorSpec(const std::string& name, double gm_cutoff_hz);

// The controller alone as a diagram "controller" with inputs state (RobotState),
// external_wrench (Vector<6>, W_ext, default 0), command (Vector<3>: vx, vy m/s, yaw rate
// rad/s; default 0) and outputs tau (Vector<6>), joint_command (JointCommand), body (BodyReference),
// gait (GaitState), model (ModelView: the robot model at the state read). The diagram keeps its
// own copy of `model`. qp_solver: dense | ipopt.
std::unique_ptr<Diagram> BuildWalkingController(const RobotModel& model, const ControllerConfig& config,
                                                const std::string& qp_solver);

WalkLoop BuildWalkLoop(const WalkOptions& options);

}  // namespace braver
