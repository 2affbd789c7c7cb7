#pragma once
// RobotModel: the controller's contact-free rigid-body model of the robot, from the same URDF as
// the plant (UrdfModel: fixed joints merged, joints in tree order).
//
// Coordinates (the project's convention)
//   q (7 + n) = [torso position (m, world), torso quaternion w x y z (torso to world),
//                n joint positions (rad or m)]
//   v (6 + n) = [torso angular velocity (rad/s, world), linear velocity of the torso origin
//                (m/s, world), n joint rates]
//   Equations of motion: M(q) v_dot + h(q, v) = S' tau + sum_i J_i' f_i + ..., with
//   h = C(q, v) v + g(q) (gravity 9.81 m/s^2 along world -z unless told otherwise).
//
// Quantities after Update(q, v), all in the world frame:
//   mass_matrix()              M (nv x nv), kg, kg m, kg m^2
//   bias_forces()              h = C v + g (nv)
//   foot_position(i)           centre of foot sphere i (UrdfModel::feet() order), m
//   foot_jacobian(i)           J_i (3 x nv): foot-centre velocity = J_i v
//   foot_jacobian_dot_v(i)     J_i_dot v (3): foot-centre acceleration = J_i v_dot + J_i_dot v
//   com_position(), com_velocity(), com_jacobian() (3 x nv): c_dot = J_com v
//   centroidal_inertia()       locked inertia of the whole robot about its CoM (3 x 3), kg m^2
//   centroidal_momentum()      [angular momentum about the CoM (N m s); linear momentum (N s)]
//
// How: spatial vectors (angular; linear) in world axes, referred to the current torso origin;
// forward kinematics, the composite-rigid-body algorithm for M and recursive Newton-Euler (with
// zero acceleration) for h and the bias accelerations. Update() does not allocate: all storage
// is sized in the constructor. Not thread-safe per object (use one object per thread).
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "systems/model/urdf_model.h"

namespace braver {

class RobotModel {
 public:
  using Matrix3X = Eigen::Matrix<double, 3, Eigen::Dynamic>;
  using Vector6 = Eigen::Matrix<double, 6, 1>;

  explicit RobotModel(const UrdfModel& model, double gravity = 9.81);
  // Loads the URDF file (throws InputError).
  explicit RobotModel(const std::string& urdf_path, double gravity = 9.81);
  ~RobotModel();
  RobotModel(RobotModel&&) noexcept;
  RobotModel& operator=(RobotModel&&) noexcept;

  // Recomputes every quantity below. q must have nq() entries (the quaternion need not be
  // exactly unit: it is normalized), v nv() entries. Allocation-free.
  void Update(const Eigen::VectorXd& q, const Eigen::VectorXd& v);

  int nq() const;
  int nv() const;
  int num_joints() const;
  int num_feet() const;
  double total_mass() const;  // kg
  double gravity() const;     // m/s^2, magnitude along world -z
  const UrdfModel& urdf() const;
  const std::vector<std::string>& joint_names() const;  // q order
  const std::vector<std::string>& foot_names() const;   // links carrying the foot spheres
  const Eigen::VectorXd& effort_limits() const;         // N m or N, per joint
  const Eigen::VectorXd& velocity_limits() const;       // rad/s or m/s
  const Eigen::VectorXd& lower_limits() const;          // rad or m (-inf if none)
  const Eigen::VectorXd& upper_limits() const;          // rad or m (+inf if none)

  const Eigen::VectorXd& q() const;
  const Eigen::VectorXd& v() const;
  const Eigen::MatrixXd& mass_matrix() const;
  const Eigen::VectorXd& bias_forces() const;
  const Eigen::Vector3d& foot_position(int foot) const;
  const Matrix3X& foot_jacobian(int foot) const;
  const Eigen::Vector3d& foot_jacobian_dot_v(int foot) const;
  const Eigen::Vector3d& com_position() const;
  const Eigen::Vector3d& com_velocity() const;
  const Matrix3X& com_jacobian() const;
  const Eigen::Matrix3d& centroidal_inertia() const;
  const Vector6& centroidal_momentum() const;
  const Eigen::Vector3d& torso_position() const;  // m, world
  const Eigen::Matrix3d& torso_rotation() const;  // torso to world

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace braver
