#include "systems/framework/params.h"

#include <cmath>

#include "systems/framework/input_error.h"

namespace braver {

Params::Params(YAML::Node node, std::string where, std::set<std::string> reserved)
    : node_(std::move(node)), where_(std::move(where)), reserved_(std::move(reserved)) {}

void Params::Fail(const std::string& key, const std::string& message) const {
  throw InputError(where_ + ": parameter '" + key + "' " + message);
}

YAML::Node Params::Find(const std::string& key) const {
  used_.insert(key);
  if (!node_ || !node_.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
  const YAML::Node& map = node_;  // const access: no insertion of missing keys
  return map[key];
}

bool Params::Has(const std::string& key) const {
  used_.insert(key);
  if (!node_ || !node_.IsMap()) return false;
  const YAML::Node& map = node_;
  return static_cast<bool>(map[key]);
}

static double ToDouble(const Params& p, const std::string& key, const YAML::Node& n) {
  if (!n.IsScalar()) p.Fail(key, "must be a number");
  try {
    const double v = n.as<double>();
    if (!std::isfinite(v)) p.Fail(key, "must be finite, got '" + n.Scalar() + "'");
    return v;
  } catch (const YAML::Exception&) {
    p.Fail(key, "must be a number, got '" + n.Scalar() + "'");
  }
}

double Params::GetDouble(const std::string& key) const {
  YAML::Node n = Find(key);
  if (!n) Fail(key, "is required (a number)");
  return ToDouble(*this, key, n);
}

double Params::GetDouble(const std::string& key, double fallback) const {
  YAML::Node n = Find(key);
  return n ? ToDouble(*this, key, n) : fallback;
}

int Params::GetInt(const std::string& key) const {
  YAML::Node n = Find(key);
  if (!n) Fail(key, "is required (an integer)");
  const double v = ToDouble(*this, key, n);
  if (v != std::floor(v) || std::abs(v) > 1e9) Fail(key, "must be an integer, got '" + n.Scalar() + "'");
  return static_cast<int>(v);
}

int Params::GetInt(const std::string& key, int fallback) const {
  return Has(key) ? GetInt(key) : fallback;
}

bool Params::GetBool(const std::string& key, bool fallback) const {
  YAML::Node n = Find(key);
  if (!n) return fallback;
  try {
    return n.as<bool>();
  } catch (const YAML::Exception&) {
    Fail(key, "must be true or false, got '" + (n.IsScalar() ? n.Scalar() : std::string("a list or map")) + "'");
  }
}

std::string Params::GetString(const std::string& key) const {
  YAML::Node n = Find(key);
  if (!n) Fail(key, "is required (a string)");
  if (!n.IsScalar()) Fail(key, "must be a string");
  return n.Scalar();
}

std::string Params::GetString(const std::string& key, const std::string& fallback) const {
  return Has(key) ? GetString(key) : fallback;
}

Eigen::VectorXd Params::GetVector(const std::string& key, int size) const {
  YAML::Node n = Find(key);
  if (!n) Fail(key, "is required (a number or a list of " + std::to_string(size) + " numbers)");
  Eigen::VectorXd v(size);
  if (n.IsScalar()) {
    v.setConstant(ToDouble(*this, key, n));
    return v;
  }
  if (!n.IsSequence() || static_cast<int>(n.size()) != size) {
    Fail(key, "must be a number or a list of " + std::to_string(size) + " numbers");
  }
  for (int i = 0; i < size; ++i) v[i] = ToDouble(*this, key, n[i]);
  return v;
}

Eigen::VectorXd Params::GetVector(const std::string& key, int size, double fallback) const {
  if (Has(key)) return GetVector(key, size);
  return Eigen::VectorXd::Constant(size, fallback);
}

void Params::CheckAllUsed() const {
  if (!node_ || !node_.IsMap()) return;
  std::string unknown, known;
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const std::string k = it->first.Scalar();
    if (!used_.count(k) && !reserved_.count(k)) unknown += (unknown.empty() ? "'" : ", '") + k + "'";
  }
  if (unknown.empty()) return;
  for (const auto& k : used_) known += (known.empty() ? "" : ", ") + k;
  throw InputError(where_ + ": unknown parameter " + unknown + "; this block takes: " +
                   (known.empty() ? "(no parameters)" : known));
}

}  // namespace braver
