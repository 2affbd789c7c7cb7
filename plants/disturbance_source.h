#pragma once
// DisturbanceSource: the external wrench of a list of DisturbanceSpecs (the --disturbance
// grammar of plants/disturbance_spec.h) as a block: y(t) = sum of the specs' wrenches at t,
// [force (N); torque (N m)], world frame, to be applied at the torso CoM by the plant.
//
// Ports: output wrench Vector<6> (reads only time).
#include <string>
#include <vector>

#include "plants/disturbance_spec.h"
#include "systems/framework/context.h"
#include "systems/framework/system.h"

namespace braver {

class DisturbanceSource final : public System {
 public:
  DisturbanceSource(std::string name, std::vector<DisturbanceSpec> specs, double period_s);
  std::string kind() const override { return "DisturbanceSource"; }
  OutputPort<Eigen::Matrix<double, 6, 1>> wrench() const { return wrench_; }
  const std::vector<DisturbanceSpec>& specs() const { return specs_; }

 private:
  void CalcWrench(const Context& ctx, Eigen::Matrix<double, 6, 1>* out) const {
    *out = DisturbanceSpec::Wrench(specs_, ctx.time());
  }
  std::vector<DisturbanceSpec> specs_;
  OutputPort<Eigen::Matrix<double, 6, 1>> wrench_;
};

}  // namespace braver
