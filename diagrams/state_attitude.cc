#include "diagrams/state_attitude.h"

#include "diagrams/walk_telemetry.h"  // RollPitchYaw

namespace braver {

StateAttitude::StateAttitude(std::string name, double period_s) : System(std::move(name)) {
  DeclarePeriod(period_s);
  in_ = DeclareInput<RobotState>("state");
  out_ = DeclareOutput<Eigen::Matrix<double, 6, 1>>("attitude", "rad, rad/s", &StateAttitude::Calc, {in_.index});
}

void StateAttitude::Calc(const Context& c, Eigen::Matrix<double, 6, 1>* out) const {
  const RobotState& x = c.input(in_);
  *out << RollPitchYaw(x.q[3], x.q[4], x.q[5], x.q[6]), x.v.head<3>();
}

}  // namespace braver
