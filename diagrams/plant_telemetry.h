#pragma once
// PlantTelemetry: the plant's true state and contact forces as the flat vectors of the standard
// log columns (the same groups and names as WalkTelemetry, without the controller's inputs):
//   base    Vector<9>   base_x y z (m, torso origin, world), roll pitch yaw (rad, ZYX of the
//                       torso), base_vx vy vz (m/s, torso origin, world)
//   joints  Vector<12>  q_<joint> (rad), qd_<joint> (rad/s), q order
//   grf     Vector<6>   grf_left_x y z, grf_right_x y z (N, world, true force of the ground on each foot)
// Inputs: state (RobotState), contact (ContactTruth). Every output reads its input directly.
#include <string>

#include "systems/model/plant_ports.h"
#include "systems/framework/context.h"
#include "systems/framework/system.h"

namespace braver {

class PlantTelemetry final : public System {
 public:
  PlantTelemetry(std::string name, double period_s);
  std::string kind() const override { return "PlantTelemetry"; }
  InputPort<RobotState> state() const { return state_; }
  InputPort<ContactTruth> contact() const { return contact_; }
  OutputPort<Eigen::Matrix<double, 9, 1>> base() const { return base_; }
  OutputPort<Eigen::Matrix<double, 12, 1>> joints() const { return joints_; }
  OutputPort<Eigen::Matrix<double, 6, 1>> grf() const { return grf_; }

 private:
  void CalcBase(const Context& c, Eigen::Matrix<double, 9, 1>* out) const;
  void CalcJoints(const Context& c, Eigen::Matrix<double, 12, 1>* out) const;
  void CalcGrf(const Context& c, Eigen::Matrix<double, 6, 1>* out) const { *out = c.input(contact_).forces; }

  InputPort<RobotState> state_;
  InputPort<ContactTruth> contact_;
  OutputPort<Eigen::Matrix<double, 9, 1>> base_;
  OutputPort<Eigen::Matrix<double, 12, 1>> joints_;
  OutputPort<Eigen::Matrix<double, 6, 1>> grf_;
};

}  // namespace braver
