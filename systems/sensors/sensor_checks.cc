#include "systems/sensors/sensor_checks.h"

#include <cmath>
#include <sstream>

#include "systems/framework/input_error.h"

namespace braver {

void ThrowSensorParameterError(const System& block, const std::string& key,
                               const std::string& expected, const std::string& got) {
  throw InputError(block.kind() + " '" + block.name() + "': parameter '" + key + "' must " +
                   expected + ", got " + got);
}

std::string FormatSensorValue(const Eigen::Ref<const Eigen::VectorXd>& v) {
  std::ostringstream os;
  os.precision(10);
  if (v.size() == 1) {
    os << v[0];
    return os.str();
  }
  os << "[";
  for (Eigen::Index i = 0; i < v.size(); ++i) os << (i ? ", " : "") << v[i];
  os << "]";
  return os.str();
}

void CheckSensorVector(const System& block, const std::string& key,
                       const Eigen::Ref<const Eigen::VectorXd>& v, bool non_negative,
                       const std::string& unit) {
  bool ok = v.allFinite();
  if (ok && non_negative) ok = (v.array() >= 0.0).all();
  if (!ok) {
    ThrowSensorParameterError(block, key,
                              std::string("have finite components") + (non_negative ? " >= 0" : "") +
                                  (unit.empty() ? "" : " " + unit),
                              FormatSensorValue(v));
  }
}

void CheckSensorPeriod(const System& block, double period_s) {
  if (!(std::isfinite(period_s) && period_s >= 0.0)) {
    ThrowSensorParameterError(block, "period", "be a finite number >= 0 s (0: every base step)",
                              FormatSensorValue(Eigen::VectorXd::Constant(1, period_s)));
  }
}

}  // namespace braver
