#pragma once
// RandomState (tests): a random state of a robot model: torso anywhere within 1 m, any
// orientation, joints within their limits (clamped to +-3 rad), velocities of a few rad/s and m/s.
#include <Eigen/Core>
#include <algorithm>
#include <random>

#include "systems/model/robot_model.h"

namespace braver::test {

inline void RandomState(const RobotModel& model, std::mt19937* gen, Eigen::VectorXd* q, Eigen::VectorXd* v) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::normal_distribution<double> n(0.0, 2.0);
  *q = Eigen::VectorXd::Zero(model.nq());
  *v = Eigen::VectorXd::Zero(model.nv());
  for (int i = 0; i < 3; ++i) (*q)[i] = u(*gen);
  Eigen::Vector4d quat(n(*gen), n(*gen), n(*gen), n(*gen));
  q->segment<4>(3) = quat.normalized();
  for (int i = 0; i < model.num_joints(); ++i) {
    const double lo = std::max(model.lower_limits()[i], -3.0);
    const double hi = std::min(model.upper_limits()[i], 3.0);
    (*q)[7 + i] = lo + (hi - lo) * 0.5 * (1.0 + u(*gen));
  }
  for (int i = 0; i < model.nv(); ++i) (*v)[i] = n(*gen);
}

}  // namespace braver::test
