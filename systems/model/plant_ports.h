#pragma once
// Port value types of the plant block (fixed sizes: a biped with 6 joints and 2 feet).
// World frame z up; SI units.
#include <Eigen/Core>

#include "systems/model/plant_state.h"

namespace braver {

// The robot state (true or estimated) as the controllers read it: q (13) = [torso position
// (m, world), torso quaternion w x y z (torso to world), 6 joint angles (rad)], v (12) = [torso
// angular velocity (rad/s, world), torso origin velocity (m/s, world), 6 joint rates (rad/s)].
struct RobotState {
  static constexpr const char* kTypeName = "RobotState";
  Eigen::Matrix<double, 13, 1> q = (Eigen::Matrix<double, 13, 1>() << 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0).finished();
  Eigen::Matrix<double, 12, 1> v = Eigen::Matrix<double, 12, 1>::Zero();
};

// What an IMU at the torso origin needs: the torso's pose and motion.
struct TorsoMotion {
  static constexpr const char* kTypeName = "TorsoMotion";
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();       // torso to world
  Eigen::Vector3d position = Eigen::Vector3d::Zero();           // m, world
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();   // rad/s, world
  Eigen::Vector3d linear_acceleration = Eigen::Vector3d::Zero();   // m/s^2, world, kinematic
  Eigen::Vector3d angular_acceleration = Eigen::Vector3d::Zero();  // rad/s^2, world
};

// True ground contact per foot (0 left, 1 right).
struct ContactTruth {
  static constexpr const char* kTypeName = "ContactTruth";
  Eigen::Matrix<double, 6, 1> forces = Eigen::Matrix<double, 6, 1>::Zero();  // N, world, on the robot
  bool in_contact[2] = {false, false};
};

// A read-only view of the plant's full PlantState (for logs and ground truth; no copy).
struct PlantStateView {
  static constexpr const char* kTypeName = "PlantStateView";
  const PlantState* state = nullptr;
};

}  // namespace braver
