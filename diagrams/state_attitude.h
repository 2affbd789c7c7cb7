#pragma once
// StateAttitude: the attitude and angular velocity of a RobotState, what the controller
// receives, for the log.
//   input  state     RobotState
//   output attitude  Vector<6>  roll, pitch, yaw (ZYX Euler angles of the torso quaternion, rad),
//                               angular velocity (rad/s, world)
#include <Eigen/Core>
#include <string>

#include "systems/controllers/controller_types.h"
#include "systems/framework/context.h"
#include "systems/framework/system.h"

namespace braver {

class StateAttitude final : public System {
 public:
  StateAttitude(std::string name, double period_s);
  std::string kind() const override { return "StateAttitude"; }
  InputPort<RobotState> state() const { return in_; }
  OutputPort<Eigen::Matrix<double, 6, 1>> attitude() const { return out_; }

 private:
  void Calc(const Context& c, Eigen::Matrix<double, 6, 1>* out) const;
  InputPort<RobotState> in_;
  OutputPort<Eigen::Matrix<double, 6, 1>> out_;
};

}  // namespace braver
