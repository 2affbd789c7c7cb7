#pragma once
// JointReading: one reading of the six joint encoders as the estimators take it (the fields of
// systems/sensors' JointSample, so an adapter is a plain copy).
//   q   joint angles (rad), q order (left abad, hip, knee, right abad, hip, knee)
//   qd  joint rates (rad/s), same order
// Logged (LogTraits) as 12 numbers: q then qd.
#include <Eigen/Core>

#include "systems/framework/log_traits.h"

namespace braver {

struct JointReading {
  static constexpr const char* kTypeName = "JointReading";
  Eigen::Matrix<double, 6, 1> q = Eigen::Matrix<double, 6, 1>::Zero();   // rad
  Eigen::Matrix<double, 6, 1> qd = Eigen::Matrix<double, 6, 1>::Zero();  // rad/s
};

template <>
struct LogTraits<JointReading> {
  static constexpr int kSize = 12;
  static void Write(const JointReading& s, double* out) {
    for (int i = 0; i < 6; ++i) {
      out[i] = s.q[i];
      out[6 + i] = s.qd[i];
    }
  }
};

}  // namespace braver
