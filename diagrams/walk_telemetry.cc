#include "diagrams/walk_telemetry.h"

#include <algorithm>
#include <cmath>

namespace braver {

Eigen::Vector3d RollPitchYaw(double w, double x, double y, double z) {
  const double roll = std::atan2(2.0 * (w * x + y * z), 1.0 - 2.0 * (x * x + y * y));
  const double pitch = std::asin(std::clamp(2.0 * (w * y - z * x), -1.0, 1.0));
  const double yaw = std::atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z));
  return {roll, pitch, yaw};
}

WalkTelemetry::WalkTelemetry(std::string name, double period_s) : System(std::move(name)) {
  DeclarePeriod(period_s);
  state_ = DeclareInput<RobotState>("state");
  contact_ = DeclareInput<ContactTruth>("contact");
  body_ = DeclareInput<BodyReference>("body");
  gait_ = DeclareInput<GaitState>("gait");
  plant_state_ = DeclareInput<PlantStateView>("plant_state");
  feet_ = DeclareOutput<Eigen::Matrix<double, 6, 1>>("feet", "m", &WalkTelemetry::CalcFeet, {plant_state_.index});
  com_ = DeclareOutput<Eigen::Vector3d>("com", "m", &WalkTelemetry::CalcCom, {plant_state_.index});
  cart_ = DeclareOutput<Eigen::Vector4d>("cart", "m, N", &WalkTelemetry::CalcCart, {plant_state_.index});
  box_ = DeclareOutput<Eigen::Matrix<double, 1, 1>>("box", "", &WalkTelemetry::CalcBox, {plant_state_.index});
  base_ = DeclareOutput<Eigen::Matrix<double, 9, 1>>("base", "m, rad, m/s", &WalkTelemetry::CalcBase, {state_.index});
  joints_ = DeclareOutput<Eigen::Matrix<double, 12, 1>>("joints", "rad, rad/s", &WalkTelemetry::CalcJoints, {state_.index});
  grf_ = DeclareOutput<Eigen::Matrix<double, 6, 1>>("grf", "N", &WalkTelemetry::CalcGrf, {contact_.index});
  com_des_ = DeclareOutput<Eigen::Vector3d>("com_des", "m", &WalkTelemetry::CalcComDes, {body_.index});
  gait_out_ = DeclareOutput<Eigen::Vector4d>("gait_flags", "", &WalkTelemetry::CalcGait, {gait_.index});
}

void WalkTelemetry::CalcBase(const Context& c, Eigen::Matrix<double, 9, 1>* out) const {
  const RobotState& s = c.input(state_);
  out->head<3>() = s.q.head<3>();
  out->segment<3>(3) = RollPitchYaw(s.q[3], s.q[4], s.q[5], s.q[6]);
  out->tail<3>() = s.v.segment<3>(3);
}

void WalkTelemetry::CalcJoints(const Context& c, Eigen::Matrix<double, 12, 1>* out) const {
  const RobotState& s = c.input(state_);
  out->head<6>() = s.q.tail<6>();
  out->tail<6>() = s.v.tail<6>();
}

void WalkTelemetry::CalcGait(const Context& c, Eigen::Vector4d* out) const {
  const GaitState& g = c.input(gait_);
  *out << g.phase[0], g.phase[1], g.stance[0] ? 1.0 : 0.0, g.stance[1] ? 1.0 : 0.0;
}

}  // namespace braver

namespace braver {
void WalkTelemetry::CalcFeet(const Context& c, Eigen::Matrix<double, 6, 1>* out) const {
  const PlantState& p = *c.input(plant_state_).state;
  out->head<3>() = p.contact_points[0];
  out->tail<3>() = p.contact_points[1];
}
void WalkTelemetry::CalcCart(const Context& c, Eigen::Vector4d* out) const {
  const PlantState& p = *c.input(plant_state_).state;
  *out << p.cart_position, p.rope_tension;
}
}  // namespace braver
