#pragma once
// WrenchMux: joins a force and a torque into one wrench, w = [f; tau], the form the trunk
// planner's W_ext input (eq. 21) takes.
//
// Ports:
//   inputs  force   Vector<3>  N
//           torque  Vector<3>  N m
//   output  wrench  Vector<6>  [force (N); torque (N m)]; direct feedthrough from both
// Parameters: period (s, >= 0; 0: every base step).
#include <string>

#include <Eigen/Core>

#include "systems/framework/context.h"
#include "systems/framework/system.h"

namespace braver {

class WrenchMux final : public System {
 public:
  using Vector6 = Eigen::Matrix<double, 6, 1>;
  explicit WrenchMux(std::string name, double period_s = 0.0);
  std::string kind() const override { return "WrenchMux"; }
  InputPort<Eigen::Vector3d> force() const { return force_; }
  InputPort<Eigen::Vector3d> torque() const { return torque_; }
  OutputPort<Vector6> wrench() const { return wrench_; }

 private:
  void CalcWrench(const Context& ctx, Vector6* out) const;
  InputPort<Eigen::Vector3d> force_, torque_;
  OutputPort<Vector6> wrench_;
};

}  // namespace braver
