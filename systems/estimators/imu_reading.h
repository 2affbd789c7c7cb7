#pragma once
// ImuReading: one IMU reading as the estimators take it (the IMU sits at the torso origin; IMU
// frame = torso frame). The fields are those of systems/sensors' ImuSample, so an adapter block
// from ImuSample is a plain copy.
//   specific_force  f (m/s^2, IMU frame): what the accelerometer measures, R' (a - g_world); at
//                   rest and level f = (0, 0, +9.81), in free fall f = 0
//   angular_rate    omega_b (rad/s, IMU frame): the gyro, R' omega_world
//   rotation        R (IMU frame to world): the attitude the IMU reports
// Logged (LogTraits) as 15 numbers: f x y z, omega_b x y z, R row-major.
#include <Eigen/Core>

#include "systems/framework/log_traits.h"

namespace braver {

struct ImuReading {
  static constexpr const char* kTypeName = "ImuReading";
  Eigen::Vector3d specific_force = Eigen::Vector3d(0.0, 0.0, 9.81);  // m/s^2, IMU frame
  Eigen::Vector3d angular_rate = Eigen::Vector3d::Zero();            // rad/s, IMU frame
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();            // IMU frame to world
};

template <>
struct LogTraits<ImuReading> {
  static constexpr int kSize = 15;
  static void Write(const ImuReading& s, double* out) {
    for (int i = 0; i < 3; ++i) {
      out[i] = s.specific_force[i];
      out[3 + i] = s.angular_rate[i];
      for (int j = 0; j < 3; ++j) out[6 + 3 * i + j] = s.rotation(i, j);
    }
  }
};

}  // namespace braver
