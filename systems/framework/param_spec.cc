#include "systems/framework/param_spec.h"

#include <cmath>
#include <sstream>

#include "systems/framework/input_error.h"

namespace braver {
namespace {

std::string Number(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  std::ostringstream s;
  s << v;
  return s.str();
}

}  // namespace

std::string ParamSpec::Range() const {
  std::string r = (min_exclusive || std::isinf(min) ? "(" : "[") + Number(min) + ", " + Number(max) + (std::isinf(max) ? ")" : "]");
  return unit.empty() ? r : r + " " + unit;
}

void ParamSpec::Check(double value, const std::string& owner) const {
  const bool below = min_exclusive ? !(value > min) : !(value >= min);
  if (std::isfinite(value) && !below && value <= max) return;
  throw InputError(owner + ": parameter '" + name + "' = " + Number(value) + (unit.empty() ? "" : " " + unit) +
                   " is out of range " + Range() + ": " + doc);
}

double ParamSpec::Parse(const std::string& text, const std::string& owner) const {
  double v = 0.0;
  std::size_t used = 0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size()) {
    throw InputError(owner + ": parameter '" + name + "' must be a number" + (unit.empty() ? "" : " in " + unit) +
                     ", got '" + text + "': " + doc);
  }
  Check(v, owner);
  return v;
}

std::string ParamSpec::Describe() const {
  return name + " (" + (unit.empty() ? "" : unit + ", ") + "default " + Number(default_value) + ", range " + Range() + "): " + doc;
}

std::string DescribeParams(const std::vector<ParamSpec>& params, const std::string& indent) {
  std::string s;
  for (const auto& p : params) s += indent + p.Describe() + "\n";
  return s;
}

}  // namespace braver
