#pragma once
// The sizes every block family of BRAVER shares: two legs of three joints, a floating base,
// nv = 12 generalized velocities (6 base: angular then linear velocity, world; 6 joints in the
// order left abad, hip, knee, right abad, hip, knee). Fixed-size Eigen types named after them.
#include <Eigen/Core>

namespace braver {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Vector12d = Eigen::Matrix<double, 12, 1>;
using Vector13d = Eigen::Matrix<double, 13, 1>;
using Matrix12d = Eigen::Matrix<double, 12, 12>;
using Matrix3x12d = Eigen::Matrix<double, 3, 12>;

constexpr int kNumLegs = 2;      // leg/foot index 0 = left, 1 = right
constexpr int kNv = 12;          // generalized velocities: 6 base + 6 joints
constexpr int kNumJoints = 6;

}  // namespace braver
