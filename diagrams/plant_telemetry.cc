#include "diagrams/plant_telemetry.h"

#include "diagrams/walk_telemetry.h"  // RollPitchYaw

namespace braver {

PlantTelemetry::PlantTelemetry(std::string name, double period_s) : System(std::move(name)) {
  DeclarePeriod(period_s);
  state_ = DeclareInput<RobotState>("state");
  contact_ = DeclareInput<ContactTruth>("contact");
  base_ = DeclareOutput<Eigen::Matrix<double, 9, 1>>("base", "m, rad, m/s", &PlantTelemetry::CalcBase, {state_.index});
  joints_ = DeclareOutput<Eigen::Matrix<double, 12, 1>>("joints", "rad, rad/s", &PlantTelemetry::CalcJoints, {state_.index});
  grf_ = DeclareOutput<Eigen::Matrix<double, 6, 1>>("grf", "N", &PlantTelemetry::CalcGrf, {contact_.index});
}

void PlantTelemetry::CalcBase(const Context& c, Eigen::Matrix<double, 9, 1>* out) const {
  const RobotState& s = c.input(state_);
  out->head<3>() = s.q.head<3>();
  out->segment<3>(3) = RollPitchYaw(s.q[3], s.q[4], s.q[5], s.q[6]);
  out->tail<3>() = s.v.segment<3>(3);
}

void PlantTelemetry::CalcJoints(const Context& c, Eigen::Matrix<double, 12, 1>* out) const {
  const RobotState& s = c.input(state_);
  out->head<6>() = s.q.tail<6>();
  out->tail<6>() = s.v.tail<6>();
}

}  // namespace braver
