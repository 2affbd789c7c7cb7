#pragma once
// ImuSample: one reading of the IMU at the torso origin (shared/braver.md), the value of
// ImuModel's `sample` port. IMU frame = torso frame (x forward, y left, z up on the robot).
//   specific_force  f (m/s^2, IMU frame): what the accelerometer measures, R' (a - g); at rest
//                   and level f = (0, 0, +9.81)
//   angular_rate    omega_b (rad/s, IMU frame): what the gyro measures, R' omega_world
//   rotation        R (IMU/torso frame to world): the orientation the IMU's attitude filter
//                   reports (the paper's estimator uses it to rotate f and omega into world)
// Logged (LogTraits) as 10 numbers: f x y z, omega x y z, orientation quaternion w x y z.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "systems/framework/log_traits.h"

namespace braver {

struct ImuSample {
  static constexpr const char* kTypeName = "ImuSample";
  Eigen::Vector3d specific_force = Eigen::Vector3d::Zero();  // m/s^2, IMU frame
  Eigen::Vector3d angular_rate = Eigen::Vector3d::Zero();    // rad/s, IMU frame
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();    // IMU frame to world
};

// The log columns of an ImuSample channel named `prefix`: prefix_fx fy fz, prefix_wx wy wz,
// prefix_qw qx qy qz (w >= 0), and their units.
inline const char* const kImuLogSuffixes[10] = {"fx", "fy", "fz", "wx", "wy", "wz", "qw", "qx", "qy", "qz"};
inline const char* const kImuLogUnits[10] = {"m/s^2", "m/s^2", "m/s^2", "rad/s", "rad/s", "rad/s", "", "", "", ""};

template <>
struct LogTraits<ImuSample> {
  static constexpr int kSize = 10;
  static void Write(const ImuSample& s, double* out) {
    for (int i = 0; i < 3; ++i) {
      out[i] = s.specific_force[i];
      out[3 + i] = s.angular_rate[i];
    }
    Eigen::Quaterniond q(s.rotation);
    if (q.w() < 0.0) q.coeffs() = -q.coeffs();  // the hemisphere w >= 0, for continuous logs
    out[6] = q.w();
    out[7] = q.x();
    out[8] = q.y();
    out[9] = q.z();
  }
};

}  // namespace braver
