#pragma once
// PlantState: everything SimbodyPlant reports after AdvanceTo() (the true state of the
// simulation, for sensors, logs and ground truth). World frame z up; SI units. Sizes are fixed
// when the plant is built (n joints, f feet) and never change afterwards.
#include <vector>

#include <Eigen/Core>

namespace braver {

struct PlantState {
  double time = 0.0;  // s

  // Generalized coordinates in the project's convention (see systems/model/robot_model.h):
  Eigen::VectorXd q;  // 7 + n: torso position (m, world), quaternion w x y z, joints (rad or m)
  Eigen::VectorXd v;  // 6 + n: torso angular velocity (rad/s, world), torso origin velocity
                      //        (m/s, world), joint rates (rad/s or m/s)

  // Torso (what an IMU at the torso origin needs).
  Eigen::Vector3d torso_position = Eigen::Vector3d::Zero();     // m, world
  Eigen::Matrix3d torso_rotation = Eigen::Matrix3d::Identity(); // torso frame to world
  Eigen::Vector3d torso_angular_velocity = Eigen::Vector3d::Zero();      // rad/s, world
  Eigen::Vector3d torso_linear_velocity = Eigen::Vector3d::Zero();       // m/s, world, origin
  Eigen::Vector3d torso_angular_acceleration = Eigen::Vector3d::Zero();  // rad/s^2, world
  // m/s^2, world, of the torso origin; kinematic (an accelerometer reads R' (a - g)).
  Eigen::Vector3d torso_linear_acceleration = Eigen::Vector3d::Zero();

  Eigen::VectorXd joint_positions;   // n, rad or m
  Eigen::VectorXd joint_velocities;  // n, rad/s or m/s
  Eigen::VectorXd joint_torques;     // n, N m or N: applied over the last call (after clamping)

  // Ground contact per foot (UrdfModel::feet() order).
  std::vector<Eigen::Vector3d> contact_forces;  // N, world, force of the ground on the robot
  std::vector<Eigen::Vector3d> contact_points;  // m, world, lowest point of each foot sphere
  std::vector<bool> in_contact;                 // normal force > 0

  // Whole robot (robot links only: not the box, not the cart).
  double mass = 0.0;                                // kg
  Eigen::Vector3d com_position = Eigen::Vector3d::Zero();  // m, world
  Eigen::Vector3d com_velocity = Eigen::Vector3d::Zero();  // m/s, world
  // True external wrench on the robot, every non-ground wrench except gravity on the robot's
  // own links and the gantry: commanded disturbance + rope tension + the box (weight and
  // inertial reaction while attached). [force (N); torque about the robot CoM (N m)], world.
  Eigen::Matrix<double, 6, 1> external_wrench = Eigen::Matrix<double, 6, 1>::Zero();

  // Props.
  double rope_tension = 0.0;                               // N (0 when slack or no cart)
  double rope_length = 0.0;                                // m (0 without a cart)
  Eigen::Vector3d cart_position = Eigen::Vector3d::Zero(); // m, world, rope end on the cart
  Eigen::Vector3d cart_velocity = Eigen::Vector3d::Zero(); // m/s, world
  bool box_attached = false;
};

}  // namespace braver
