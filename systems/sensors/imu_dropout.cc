#include "systems/sensors/imu_dropout.h"

#include <cmath>
#include <limits>

#include "systems/sensors/sensor_checks.h"

namespace braver {

ImuDropout::ImuDropout(std::string name, double start_s, double duration_s, double period_s)
    : System(std::move(name)), start_(start_s), end_(start_s + duration_s) {
  if (!(std::isfinite(start_s) && start_s >= 0.0)) ThrowSensorParameterError(*this, "start", "be finite and >= 0 s", FormatSensorValue(Eigen::VectorXd::Constant(1, start_s)));
  if (!(std::isfinite(duration_s) && duration_s >= 0.0)) ThrowSensorParameterError(*this, "duration", "be finite and >= 0 s", FormatSensorValue(Eigen::VectorXd::Constant(1, duration_s)));
  CheckSensorPeriod(*this, period_s);
  DeclarePeriod(period_s);
  in_ = DeclareInput<ImuSample>("in");
  out_ = DeclareOutput<ImuSample>("out", "m/s^2, rad/s", &ImuDropout::Calc, {in_.index});
}

void ImuDropout::Calc(const Context& c, ImuSample* out) const {
  *out = c.input(in_);
  if (!Lost(c.time())) return;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  out->specific_force.setConstant(nan);
  out->angular_rate.setConstant(nan);
  out->rotation.setConstant(nan);
}

}  // namespace braver
