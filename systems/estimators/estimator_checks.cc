#include "systems/estimators/estimator_checks.h"

#include <algorithm>

#include <Eigen/Geometry>

#include "systems/model/urdf_model.h"

namespace braver {

namespace {

// 0 when every entry of m is finite, NaN otherwise (NaN * 0 and inf * 0 are NaN): one vectorized
// pass without branches, where allFinite() tests entry by entry.
template <class Derived>
double ZeroIfFinite(const Eigen::MatrixBase<Derived>& m) {
  return (m.array() * 0.0).sum();
}

}  // namespace

bool ModelIsFinite(const RobotModel* m) {
  if (m == nullptr) return false;
  double zero = ZeroIfFinite(m->q()) + ZeroIfFinite(m->v()) + ZeroIfFinite(m->mass_matrix()) +
                ZeroIfFinite(m->bias_forces()) + ZeroIfFinite(m->com_position()) + ZeroIfFinite(m->com_velocity()) +
                ZeroIfFinite(m->centroidal_inertia()) + ZeroIfFinite(m->centroidal_momentum()) +
                ZeroIfFinite(m->torso_position()) + ZeroIfFinite(m->torso_rotation());
  for (int i = 0; i < m->num_feet(); ++i) zero += ZeroIfFinite(m->foot_position(i)) + ZeroIfFinite(m->foot_jacobian(i));
  return zero == 0.0;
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

Eigen::Matrix3d LegJacobianTranspose(const RobotModel& model, int leg, bool at_contact_point) {
  Eigen::Matrix3d jac = model.foot_jacobian(leg).block<3, 3>(0, 6 + 3 * leg);
  if (!at_contact_point) return jac.transpose();
  const UrdfModel& urdf = model.urdf();
  const std::vector<UrdfBody>& bodies = urdf.bodies();
  const FootSphere& foot = urdf.feet()[leg];
  // The chain from the foot's body up to the root (no allocation: a fixed array).
  constexpr int kMaxDepth = 16;
  int chain[kMaxDepth];
  int depth = 0;
  for (int b = foot.body; b > 0 && depth < kMaxDepth; b = bodies[b].parent) chain[depth++] = b;
  const Eigen::VectorXd& q = model.q();
  const Eigen::Vector3d down(0.0, 0.0, -foot.radius);
  // Walking down the chain: rot is the frame of joint b (its parent body's frame times the
  // joint's fixed rotation), whose axis in world is rot times the axis (the joint's own rotation
  // leaves its axis unchanged); the body frame then turns by q about it.
  Eigen::Matrix3d rot = model.torso_rotation();
  for (int k = depth - 1; k >= 0; --k) {
    const int b = chain[k];
    const UrdfJoint& j = bodies[b].joint;
    rot = rot * j.parent_to_child.linear();
    if (j.type != UrdfJointType::kRevolute && j.type != UrdfJointType::kContinuous) continue;
    const int col = b - 1;  // moving joint b - 1: q[7 + col], v[6 + col]
    const int c = col - 3 * leg;  // column within the leg's block
    if (c >= 0 && c < 3) jac.col(c) += (rot * j.axis).cross(down);
    if (k > 0) rot = rot * Eigen::AngleAxisd(q[7 + col], j.axis).toRotationMatrix();
  }
  return jac.transpose();
}

}  // namespace braver
