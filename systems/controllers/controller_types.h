#pragma once
// Port value types of the walking controller (plain structs, fixed sizes: two legs of three
// joints, nv = 12). World frame z up; SI units. Leg/foot index 0 = left, 1 = right.
#include <Eigen/Core>

#include "systems/model/plant_ports.h"
#include "systems/common/gait_state.h"
#include "systems/common/robot_dimensions.h"
#include "systems/framework/log_traits.h"

namespace braver {

// RobotState (q, v) is defined with the plant's ports: systems/model/plant_ports.h.
// GaitState (the gait scheduler output) is in systems/common/gait_state.h.

// Foot placement output: where each swing foot lifted off and where it will touch down.
struct FootTargets {
  static constexpr const char* kTypeName = "FootTargets";
  Eigen::Vector3d liftoff[kNumLegs] = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};    // m, world
  Eigen::Vector3d touchdown[kNumLegs] = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};  // m, world
};

// Swing-foot references (foot sphere centre), per leg; meaningful for swing legs only.
struct SwingReference {
  static constexpr const char* kTypeName = "SwingReference";
  Eigen::Vector3d p[kNumLegs] = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};  // m, world
  Eigen::Vector3d v[kNumLegs] = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};  // m/s
  Eigen::Vector3d a[kNumLegs] = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};  // m/s^2
};

// Trunk references: desired CoM position and velocity, body orientation and angular velocity.
struct BodyReference {
  static constexpr const char* kTypeName = "BodyReference";
  Eigen::Vector3d com = Eigen::Vector3d::Zero();      // c^d, m, world
  Eigen::Vector3d com_vel = Eigen::Vector3d::Zero();  // c_dot^d, m/s, world
  Eigen::Vector3d com_acc = Eigen::Vector3d::Zero();  // m/s^2, world: added to the CoM task's c_ddot^d (the start's sway)
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // R^d, torso to world
  Eigen::Vector3d omega = Eigen::Vector3d::Zero();    // rad/s, world
};

// Trunk planner output: F* of eq. 22 (stance feet, world, force of the ground on the foot) and
// the CoM wrench W*_com,d = J_st,com' F* of eq. 23 ([force; torque about the CoM]).
struct ContactPlan {
  static constexpr const char* kTypeName = "ContactPlan";
  Vector6d forces = Vector6d::Zero();  // [F_left; F_right], N
  Vector6d wrench = Vector6d::Zero();  // N, N m
  Vector6d wrench_desired = Vector6d::Zero();  // W^d_com of eq. 21 before distribution
  int qp_failures = 0;                 // failed solves so far (the last good plan is kept)
};

// Torque QP output (eq. 29) and the references of eq. 31.
struct JointCommand {
  static constexpr const char* kTypeName = "JointCommand";
  Vector6d tau = Vector6d::Zero();   // N m, joints in q order
  int qp_failures = 0;               // failed torque-QP solves so far
  int trunk_qp_failures = 0;         // failed trunk-QP solves so far (from the plan)
};

struct JointReference {
  static constexpr const char* kTypeName = "JointReference";
  Vector6d q = Vector6d::Zero();    // q^d, rad
  Vector6d qd = Vector6d::Zero();   // q_dot^d, rad/s
};

}  // namespace braver
