#include "plants/rope.h"

#include <algorithm>

namespace braver {

Rope::Rope(double rest_length, double stiffness, double damping)
    : rest_length_(rest_length), stiffness_(stiffness), damping_(damping) {}

RopeForce Rope::Calc(const Eigen::Vector3d& a, const Eigen::Vector3d& a_dot,
                     const Eigen::Vector3d& b, const Eigen::Vector3d& b_dot) const {
  RopeForce out;
  const Eigen::Vector3d ab = b - a;
  out.length = ab.norm();
  if (out.length <= rest_length_ || out.length <= 0.0) return out;
  const Eigen::Vector3d dir = ab / out.length;
  const double length_dot = dir.dot(b_dot - a_dot);
  out.tension =
      std::max(0.0, stiffness_ * (out.length - rest_length_) + damping_ * length_dot);
  out.on_a = out.tension * dir;
  return out;
}

double Rope::PotentialEnergy(double length) const {
  const double stretch = length - rest_length_;
  return stretch > 0.0 ? 0.5 * stiffness_ * stretch * stretch : 0.0;
}

}  // namespace braver
