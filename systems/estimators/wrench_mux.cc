#include "systems/estimators/wrench_mux.h"

#include "systems/primitives/parameter_checks.h"

namespace braver {

WrenchMux::WrenchMux(std::string name, double period_s) : System(std::move(name)) {
  CheckPeriod(*this, period_s, false);
  DeclarePeriod(period_s);
  force_ = DeclareInput<Eigen::Vector3d>("force", "N");
  torque_ = DeclareInput<Eigen::Vector3d>("torque", "N m");
  wrench_ = DeclareOutput<Vector6>("wrench", "N, N m", &WrenchMux::CalcWrench, AllInputs(*this));
}

void WrenchMux::CalcWrench(const Context& ctx, Vector6* out) const {
  out->head<3>() = ctx.input(force_);
  out->tail<3>() = ctx.input(torque_);
}

}  // namespace braver
