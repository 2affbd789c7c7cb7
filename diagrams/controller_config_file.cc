#include "diagrams/controller_config_file.h"

#include <yaml-cpp/yaml.h>

#include <fstream>
#include <functional>
#include <sstream>

#include "systems/framework/input_error.h"
#include "systems/controllers/controller_config_check.h"
#include "systems/controllers/controller_params.h"
#include "systems/framework/params.h"
#include "systems/framework/data_path.h"

namespace braver {
namespace {

Params Section(const YAML::Node& root, const std::string& key, const std::string& source) {
  const YAML::Node n = root[key];  // const: no insertion
  if (n && !n.IsMap()) throw InputError(source + ":" + std::to_string(n.Mark().line + 1) + ": '" + key + "' must be a map");
  return Params(n, source + ":" + std::to_string(n ? n.Mark().line + 1 : 1) + ", section '" + key + "'");
}

}  // namespace

void LoadControllerConfigText(const std::string& text, const std::string& source, ControllerConfig* c) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(source + ":" + std::to_string(e.mark.line + 1) + ": YAML error: " + e.msg);
  }
  if (root.IsNull()) return;
  if (!root.IsMap()) throw InputError(source + ": the controller configuration is a YAML map");
  Params top(root, source, {"gait", "foot_placement", "swing_lead", "ground", "trunk", "tasks", "torque_qp", "joint_feedback", "slip"});
  c->period_s = top.GetDouble("period_s", c->period_s);
  c->swing_height = top.GetDouble("swing_height", c->swing_height);
  c->command_limit.accel = top.GetDouble("command_accel", c->command_limit.accel);
  c->command_limit.step_max = top.GetDouble("command_step_max", c->command_limit.step_max);
  c->kinwbc_max_step = top.GetDouble("kinwbc_max_step", c->kinwbc_max_step);
  top.CheckAllUsed();

  const std::pair<const char*, std::function<void(const Params&)>> sections[] = {
      {"gait", [c](const Params& p) { ReadParams(p, &c->gait); }},
      {"foot_placement", [c](const Params& p) { ReadParams(p, &c->foot_placement); }},
      {"swing_lead", [c](const Params& p) { ReadParams(p, &c->swing_lead); }},
      {"ground", [c](const Params& p) { ReadParams(p, &c->ground); }},
      {"trunk", [c](const Params& p) { ReadParams(p, &c->trunk); }},
      {"tasks", [c](const Params& p) { ReadParams(p, &c->tasks); }},
      {"torque_qp", [c](const Params& p) { ReadParams(p, &c->torque_qp); }},
      {"joint_feedback", [c](const Params& p) { ReadParams(p, &c->joint_feedback); }},
      {"slip", [c](const Params& p) { ReadParams(p, &c->slip); }},
  };
  for (const auto& [key, read] : sections) {
    const Params p = Section(root, key, source);
    read(p);
    p.CheckAllUsed();
  }
  try {
    CheckControllerConfig(*c, kControllerBaseStepS);
  } catch (const InputError& e) {
    throw InputError(source + ": " + e.what());
  }
}

void LoadControllerConfig(const std::string& path, ControllerConfig* c) {
  std::ifstream f(path);
  if (!f) throw InputError("cannot read the controller configuration '" + path + "': no such file or not readable");
  std::stringstream s;
  s << f.rdbuf();
  LoadControllerConfigText(s.str(), path, c);
}

std::string DefaultControllerConfigPath() { return DataPath("diagrams/config/controller.yaml"); }

}  // namespace braver
