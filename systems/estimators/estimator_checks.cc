#include "systems/estimators/estimator_checks.h"

#include <algorithm>

#include <Eigen/Geometry>

namespace braver {

bool ModelIsFinite(const RobotModel* m) {
  if (m == nullptr) return false;
  if (!m->q().allFinite() || !m->v().allFinite() || !m->mass_matrix().allFinite() ||
      !m->bias_forces().allFinite() || !m->com_position().allFinite() ||
      !m->com_velocity().allFinite() || !m->centroidal_inertia().allFinite() ||
      !m->centroidal_momentum().allFinite() || !m->torso_position().allFinite() ||
      !m->torso_rotation().allFinite())
    return false;
  for (int i = 0; i < m->num_feet(); ++i) {
    if (!m->foot_position(i).allFinite() || !m->foot_jacobian(i).allFinite()) return false;
  }
  return true;
}

bool ImuIsFinite(const ImuReading& imu) {
  return imu.specific_force.allFinite() && imu.angular_rate.allFinite() && imu.rotation.allFinite();
}

bool JointsAreFinite(const JointReading& joints) { return joints.q.allFinite() && joints.qd.allFinite(); }

Eigen::Vector3d RotationVector(const Eigen::Matrix3d& rotation) {
  const Eigen::AngleAxisd aa(Eigen::Quaterniond(rotation).normalized());
  return aa.angle() * aa.axis();
}

double ContactTrust(const GaitState& gait, int leg, double window) {
  if (!gait.stance[leg]) return 0.0;
  if (!gait.walking || window <= 0.0) return 1.0;
  const double s = std::clamp(gait.stance_progress[leg], 0.0, 1.0);
  return std::clamp(std::min(s, 1.0 - s) / window, 0.0, 1.0);
}

Eigen::Matrix3d LegJacobianTranspose(const RobotModel& model, int leg) {
  return model.foot_jacobian(leg).block<3, 3>(0, 6 + 3 * leg).transpose();
}

}  // namespace braver
