#include "systems/estimators/leg_kinematics.h"

#include <string>

#include <Eigen/Geometry>

#include "systems/framework/input_error.h"

namespace braver {

LegKinematics::LegKinematics(const UrdfModel& urdf) {
  if (urdf.num_joints() != kJoints || static_cast<int>(urdf.feet().size()) != kFeet)
    throw InputError("leg kinematics of '" + urdf.source() + "': needs a biped with 6 joints and 2 feet; the model has " +
                     std::to_string(urdf.num_joints()) + " joints and " + std::to_string(urdf.feet().size()) + " feet");
  for (int b = 1; b < kBodies; ++b) {
    const UrdfBody& body = urdf.bodies()[b];
    Body& k = bodies_[b];
    k.parent = body.parent;
    k.prismatic = body.joint.type == UrdfJointType::kPrismatic;
    k.parent_rotation = body.joint.parent_to_child.linear();
    k.parent_translation = body.joint.parent_to_child.translation();
    k.axis = body.joint.axis;
  }
  for (int i = 0; i < kFeet; ++i) {
    foot_body_[i] = urdf.feet()[i].body;
    foot_center_[i] = urdf.feet()[i].center;
  }
}

void LegKinematics::Compute(const Eigen::Matrix3d& rotation, const Vector6& theta, Feet* out) const {
  Eigen::Matrix3d rot[kBodies];
  Eigen::Vector3d pos[kBodies], ang[kBodies], lin[kBodies];  // pose; motion subspace (angular; linear)
  rot[0] = rotation;
  pos[0].setZero();
  for (int b = 1; b < kBodies; ++b) {
    const Body& k = bodies_[b];
    const int p = k.parent;
    const double q = theta[b - 1];
    const Eigen::Matrix3d r_joint = rot[p] * k.parent_rotation;
    const Eigen::Vector3d p_joint = pos[p] + rot[p] * k.parent_translation;
    const Eigen::Vector3d a = r_joint * k.axis;
    if (k.prismatic) {
      rot[b] = r_joint;
      pos[b] = p_joint + a * q;
      ang[b].setZero();
      lin[b] = a;
    } else {
      rot[b] = r_joint * Eigen::AngleAxisd(q, k.axis).toRotationMatrix();
      pos[b] = p_joint;
      ang[b] = a;
      lin[b] = p_joint.cross(a);
    }
  }
  for (int i = 0; i < kFeet; ++i) {
    const int b = foot_body_[i];
    const Eigen::Vector3d r = pos[b] + rot[b] * foot_center_[i];
    out->r[i] = r;
    out->jacobian[i].setZero();
    for (int k = b; k >= 1; k = bodies_[k].parent) out->jacobian[i].col(k - 1) = lin[k] + ang[k].cross(r);
  }
}

}  // namespace braver
