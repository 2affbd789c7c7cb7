#include "diagrams/state_pv.h"

namespace braver {

StatePv::StatePv(std::string name, double period_s) : System(std::move(name)) {
  DeclarePeriod(period_s);
  in_ = DeclareInput<RobotState>("state");
  out_ = DeclareOutput<Eigen::Matrix<double, 6, 1>>("pv", "m, m/s", &StatePv::Calc, {in_.index});
}

void StatePv::Calc(const Context& c, Eigen::Matrix<double, 6, 1>* out) const {
  const RobotState& x = c.input(in_);
  *out << x.q.head<3>(), x.v.segment<3>(3);
}

}  // namespace braver
