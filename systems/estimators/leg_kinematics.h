#pragma once
// LegKinematics: where the feet of a floating-base biped (6 joints, 2 foot spheres) are relative
// to its torso origin, and how they move with the joints: the leg odometry of the base state
// estimator, without the dynamics a full RobotModel update computes (M, h, CoM, centroidal terms).
//
// Given the torso rotation R (torso to world) and the joint angles theta (rad, q order), by the
// forward kinematics of the URDF chain (the same arithmetic as RobotModel with the torso origin
// at 0), in world axes:
//   r_i     foot-sphere centre i relative to the torso origin, m
//   J_i     d r_i / d theta (3 x 6): the column of a joint on foot i's chain is
//           a_j x (r_i - o_j) (revolute; a_j its axis, o_j its origin) or a_j (prismatic),
//           0 for the other joints
// so that the foot-centre velocity relative to the torso origin is omega x r_i + J_i theta_dot
// (omega: the torso's angular velocity, world), which is RobotModel's J_i v at v = (omega, 0,
// theta_dot). Allocation-free; no mutable state (one object serves every Context).
#include <Eigen/Core>

#include "systems/model/urdf_model.h"

namespace braver {

class LegKinematics {
 public:
  static constexpr int kJoints = 6;
  static constexpr int kFeet = 2;
  using Vector6 = Eigen::Matrix<double, kJoints, 1>;
  using Matrix3x6 = Eigen::Matrix<double, 3, kJoints>;

  struct Feet {
    Eigen::Vector3d r[kFeet];  // m, world axes, relative to the torso origin
    Matrix3x6 jacobian[kFeet];  // m/rad (m/m for a prismatic joint), world axes
  };

  // Throws InputError unless the model has 6 moving joints and 2 feet.
  explicit LegKinematics(const UrdfModel& urdf);

  void Compute(const Eigen::Matrix3d& rotation, const Vector6& theta, Feet* out) const;

 private:
  static constexpr int kBodies = kJoints + 1;
  struct Body {
    int parent = -1;
    bool prismatic = false;
    Eigen::Matrix3d parent_rotation;     // of the joint frame in the parent body frame
    Eigen::Vector3d parent_translation;  // m, in the parent body frame
    Eigen::Vector3d axis;                // unit, joint frame
  };
  Body bodies_[kBodies];
  int foot_body_[kFeet];
  Eigen::Vector3d foot_center_[kFeet];  // m, in the foot's body frame
};

}  // namespace braver
