#pragma once
// StatePv: the torso position and velocity of a RobotState, for the log.
//   input  state  RobotState
//   output pv     Vector<6>  torso origin position (m, world), its velocity (m/s, world)
#include <Eigen/Core>
#include <string>

#include "systems/controllers/controller_types.h"
#include "systems/framework/context.h"
#include "systems/framework/system.h"

namespace braver {

class StatePv final : public System {
 public:
  StatePv(std::string name, double period_s);
  std::string kind() const override { return "StatePv"; }
  InputPort<RobotState> state() const { return in_; }
  OutputPort<Eigen::Matrix<double, 6, 1>> pv() const { return out_; }

 private:
  void Calc(const Context& c, Eigen::Matrix<double, 6, 1>* out) const;
  InputPort<RobotState> in_;
  OutputPort<Eigen::Matrix<double, 6, 1>> out_;
};

}  // namespace braver
