#include "reports/metrics.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "sweeps/point_outcome.h"  // JsonString
#include "systems/framework/input_error.h"

namespace braver {

double Metrics::Get(const std::string& key) const {
  auto it = numbers_.find(key);
  if (it == numbers_.end()) throw InputError("metrics " + source_ + " have no figure '" + key + "': rerun the part that writes it");
  return it->second;
}

double Metrics::GetOr(const std::string& key, double fallback) const {
  auto it = numbers_.find(key);
  return it == numbers_.end() ? fallback : it->second;
}

std::string Metrics::Text(const std::string& key) const {
  auto it = texts_.find(key);
  return it == texts_.end() ? std::string() : it->second;
}

void Metrics::WriteJson(const std::string& path) const {
  std::ofstream f(path);
  if (!f) throw InputError("cannot write '" + path + "': check that its folder exists and is writable");
  f << "{";
  bool first = true;
  char num[64];
  for (const auto& [k, v] : numbers_) {
    if (std::isfinite(v)) std::snprintf(num, sizeof num, "%.17g", v);
    else std::snprintf(num, sizeof num, "null");
    f << (first ? "\n  " : ",\n  ") << JsonString(k) << ": " << num;
    first = false;
  }
  for (const auto& [k, v] : texts_) {
    f << (first ? "\n  " : ",\n  ") << JsonString(k) << ": " << JsonString(v);
    first = false;
  }
  f << "\n}\n";
}

Metrics Metrics::ReadJson(const std::string& path) {
  Metrics m;
  m.source_ = "'" + path + "'";
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw InputError("metrics file '" + path + "' cannot be read: the part that writes it did not run or failed");
  } catch (const YAML::Exception& e) {
    throw InputError("metrics file '" + path + "' is not valid JSON: " + e.what());
  }
  if (!root.IsMap()) throw InputError("metrics file '" + path + "' is not a JSON object");
  for (const auto& kv : root) {
    const std::string key = kv.first.as<std::string>();
    if (kv.second.IsNull()) {
      m.numbers_[key] = std::nan("");
      continue;
    }
    if (!kv.second.IsScalar()) throw InputError("metrics file '" + path + "': '" + key + "' is not a number or a text");
    const std::string text = kv.second.Scalar();
    // The writer quotes texts; yaml-cpp keeps the tag "!" for quoted scalars.
    if (kv.second.Tag() == "!") {
      m.texts_[key] = text;
      continue;
    }
    try {
      m.numbers_[key] = kv.second.as<double>();
    } catch (const YAML::Exception&) {
      m.texts_[key] = text;
    }
  }
  return m;
}

}  // namespace braver
