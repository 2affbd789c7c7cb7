#include "plants/plant_simulation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "plants/mujoco_plant.h"
#include "systems/model/robot_model.h"
#include "plants/simbody_plant.h"
#include "systems/framework/input_error.h"

namespace braver {

std::unique_ptr<PlantSimulation> MakePlantSimulation(const PlantConfig& config) {
  if (config.engine == PlantEngine::kMujoco) return std::make_unique<MujocoPlant>(config);
  return std::make_unique<SimbodyPlant>(config);
}

Eigen::VectorXd InitialJointPositions(const UrdfModel& model, const PlantConfig& config) {
  const int n = model.num_joints();
  Eigen::VectorXd joints = config.initial_joint_positions;
  if (joints.size() == 0) {
    joints = Eigen::VectorXd::Zero(n);
    for (int i = 0; i < n; ++i) joints[i] = std::clamp(0.0, model.joint(i).lower, model.joint(i).upper);
  }
  if (joints.size() != n) {
    throw InputError("PlantConfig.initial_joint_positions has " + std::to_string(joints.size()) +
                     " entries; the model '" + model.name() + "' has " + std::to_string(n) +
                     " joints (or leave it empty).");
  }
  return joints;
}

Eigen::VectorXd StandingConfiguration(const UrdfModel& model, RobotModel* kinematics,
                                      const Eigen::VectorXd& joints, double clearance) {
  const int n = model.num_joints();
  if (joints.size() != n) {
    throw std::invalid_argument("StandingConfiguration: expected " + std::to_string(n) +
                                " joint positions, got " + std::to_string(joints.size()));
  }
  Eigen::VectorXd q = Eigen::VectorXd::Zero(7 + n);
  q[3] = 1.0;
  q.tail(n) = joints;
  kinematics->Update(q, Eigen::VectorXd::Zero(6 + n));
  double lowest = std::numeric_limits<double>::infinity();
  for (int i = 0; i < kinematics->num_feet(); ++i) {
    lowest = std::min(lowest, kinematics->foot_position(i).z() - model.feet()[i].radius);
  }
  q[2] = clearance - lowest;
  return q;
}

void ClampJointTorques(const UrdfModel& model, const Eigen::VectorXd& tau, const char* who, Eigen::VectorXd* out) {
  const int n = model.num_joints();
  if (tau.size() != n) {
    throw std::invalid_argument(std::string(who) + "::SetJointTorques: expected " + std::to_string(n) +
                                " torques, got " + std::to_string(tau.size()));
  }
  for (int i = 0; i < n; ++i) (*out)[i] = std::clamp(tau[i], -model.joint(i).effort, model.joint(i).effort);
}

double NextBoxEvent(const BoxConfig& box, double time) {
  if (!box.enabled) return std::numeric_limits<double>::infinity();
  if (time < box.start - 1e-12) return box.start;
  if (time < box.start + box.duration - 1e-12) return box.start + box.duration;
  return std::numeric_limits<double>::infinity();
}

UrdfInertial BoxInertial(const BoxConfig& config) {
  UrdfInertial box;
  const Eigen::Vector3d s = config.size;
  box.mass = config.mass;
  box.com = config.center;
  box.inertia = (box.mass / 12.0) * Eigen::Vector3d(s.y() * s.y() + s.z() * s.z(), s.x() * s.x() + s.z() * s.z(),
                                                    s.x() * s.x() + s.y() * s.y())
                                        .asDiagonal();
  return box;
}

Eigen::Vector3d CartStartPosition(const CartConfig& cart, const Eigen::Vector3d& a, const Eigen::Vector3d& x_axis) {
  Eigen::Vector3d heading(x_axis.x(), x_axis.y(), 0.0);
  heading = heading.norm() > 1e-9 ? Eigen::Vector3d(heading / heading.norm()) : Eigen::Vector3d::UnitX();
  double d = cart.initial_distance;
  if (d < 0.0) {
    const double dz = a.z() - cart.attachment_height;
    const double l0 = cart.rope_rest_length;
    d = l0 > std::abs(dz) ? std::sqrt(l0 * l0 - dz * dz) : 0.0;
  }
  return Eigen::Vector3d(a.x() - d * heading.x(), a.y() - d * heading.y(), cart.attachment_height);
}

Eigen::Matrix<double, 6, 1> BoxReaction(const UrdfInertial& box, double gravity, const Eigen::Matrix3d& r,
                                        const Eigen::Vector3d& p_box, const Eigen::Vector3d& a_box,
                                        const Eigen::Vector3d& omega, const Eigen::Vector3d& alpha,
                                        const Eigen::Vector3d& com) {
  const Eigen::Matrix3d inertia = r * box.inertia * r.transpose();
  const Eigen::Vector3d f = box.mass * (Eigen::Vector3d(0.0, 0.0, -gravity) - a_box);
  Eigen::Matrix<double, 6, 1> w;
  w.head<3>() = f;
  w.tail<3>() = -(inertia * alpha + omega.cross(inertia * omega)) + (p_box - com).cross(f);
  return w;
}

void AssembleCoordinates(const Eigen::Quaterniond& torso, PlantState* out) {
  const int n = static_cast<int>(out->joint_positions.size());
  out->q.head<3>() = out->torso_position;
  out->q[3] = torso.w();
  out->q[4] = torso.x();
  out->q[5] = torso.y();
  out->q[6] = torso.z();
  out->q.tail(n) = out->joint_positions;
  out->v.head<3>() = out->torso_angular_velocity;
  out->v.segment<3>(3) = out->torso_linear_velocity;
  out->v.tail(n) = out->joint_velocities;
}

Eigen::Matrix<double, 6, 1> ExternalWrenchAboutCom(const Eigen::Vector3d& force, const Eigen::Vector3d& torque,
                                                   const Eigen::Vector3d& link_com, const Eigen::Vector3d& rope_force,
                                                   const Eigen::Vector3d& rope_point,
                                                   const Eigen::Matrix<double, 6, 1>& box, const Eigen::Vector3d& com) {
  Eigen::Matrix<double, 6, 1> w;
  w.head<3>() = force + rope_force + box.head<3>();
  w.tail<3>() = torque + (link_com - com).cross(force) + (rope_point - com).cross(rope_force) + box.tail<3>();
  return w;
}

}  // namespace braver
