#include "systems/primitives/parameter_checks.h"

#include <cmath>
#include <sstream>

#include "systems/framework/input_error.h"

namespace braver {

void ThrowParameterError(const System& block, const std::string& key, const std::string& expected,
                         const std::string& got) {
  throw InputError(block.kind() + " '" + block.name() + "': parameter '" + key + "' must " +
                   expected + ", got " + got);
}

std::string FormatValue(double v) {
  std::ostringstream os;
  os.precision(10);
  os << v;
  return os.str();
}

std::string FormatValue(const Eigen::Ref<const Eigen::VectorXd>& v) {
  if (v.size() == 1) return FormatValue(v[0]);
  std::string s = "[";
  for (Eigen::Index i = 0; i < v.size(); ++i) s += (i ? ", " : "") + FormatValue(v[i]);
  return s + "]";
}

static std::string WithUnit(const std::string& text, const std::string& unit) {
  return unit.empty() ? text : text + " " + unit;
}

void CheckFinite(const System& block, const std::string& key, double v, const std::string& unit) {
  if (!std::isfinite(v))
    ThrowParameterError(block, key, WithUnit("be a finite number", unit), FormatValue(v));
}

void CheckFinite(const System& block, const std::string& key,
                 const Eigen::Ref<const Eigen::VectorXd>& v, const std::string& unit) {
  if (!v.allFinite()) {
    ThrowParameterError(block, key, WithUnit("have finite components", unit), FormatValue(v));
  }
}

void CheckPositive(const System& block, const std::string& key, double v, const std::string& unit) {
  if (!(std::isfinite(v) && v > 0.0)) {
    ThrowParameterError(block, key, WithUnit("be a finite number > 0", unit), FormatValue(v));
  }
}

void CheckNonNegative(const System& block, const std::string& key, double v,
                      const std::string& unit) {
  if (!(std::isfinite(v) && v >= 0.0)) {
    ThrowParameterError(block, key, WithUnit("be a finite number >= 0", unit), FormatValue(v));
  }
}

void CheckNonNegative(const System& block, const std::string& key,
                      const Eigen::Ref<const Eigen::VectorXd>& v, const std::string& unit) {
  if (!(v.allFinite() && (v.array() >= 0.0).all())) {
    ThrowParameterError(block, key, WithUnit("have finite components >= 0", unit), FormatValue(v));
  }
}

void CheckPeriod(const System& block, double period_s, bool required) {
  if (required) {
    CheckPositive(block, "period", period_s, "s (the block's sample period)");
  } else {
    CheckNonNegative(block, "period", period_s, "s (0: every base step)");
  }
}

}  // namespace braver
