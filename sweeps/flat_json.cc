#include "sweeps/flat_json.h"

#include <yaml-cpp/yaml.h>

#include <fstream>

namespace braver {
namespace {

void Flatten(const YAML::Node& n, const std::string& name, std::vector<std::pair<std::string, std::string>>* out) {
  if (n.IsMap()) {
    for (const auto& kv : n) Flatten(kv.second, name.empty() ? kv.first.Scalar() : name + "." + kv.first.Scalar(), out);
  } else if (n.IsSequence()) {
    for (size_t i = 0; i < n.size(); ++i) Flatten(n[i], name + "_" + std::to_string(i), out);
  } else {
    out->emplace_back(name, n.IsNull() ? "" : n.Scalar());
  }
}

}  // namespace

std::vector<std::pair<std::string, std::string>> ReadFlatJson(const std::string& path) {
  std::vector<std::pair<std::string, std::string>> out;
  std::ifstream f(path);
  if (!f) return out;
  try {
    const YAML::Node n = YAML::Load(f);
    if (n.IsMap()) Flatten(n, "", &out);
  } catch (const YAML::Exception&) {
    out.clear();
  }
  return out;
}

}  // namespace braver
