#include "diagrams/controller_config_file.h"

#include <yaml-cpp/yaml.h>

#include <fstream>
#include <sstream>

#include "systems/framework/input_error.h"
#include "systems/framework/params.h"

namespace braver {
namespace {

template <int N>
void Vec(const Params& p, const std::string& key, Eigen::Matrix<double, N, 1>* v) {
  if (p.Has(key)) *v = p.GetVector(key, N);
}
void Num(const Params& p, const std::string& key, double* v) { *v = p.GetDouble(key, *v); }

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
  Params top(root, source, {"gait", "foot_placement", "trunk", "tasks", "torque_qp", "joint_feedback"});
  Num(top, "period_s", &c->period_s);
  Num(top, "swing_height", &c->swing_height);
  Num(top, "kinwbc_max_step", &c->kinwbc_max_step);
  top.CheckAllUsed();

  Params g = Section(root, "gait", source);
  Num(g, "cycle_s", &c->gait.cycle_s);
  Num(g, "duty", &c->gait.duty);
  Num(g, "start_s", &c->gait.start_s);
  g.CheckAllUsed();

  Params f = Section(root, "foot_placement", source);
  auto& fp = c->foot_placement;
  for (auto [k, v] : {std::pair{"k_v", &fp.k_v}, {"k_i", &fp.k_i}, {"max_integral", &fp.max_integral}, {"lateral_offset", &fp.lateral_offset}, {"min_width", &fp.min_width},
                      {"max_width", &fp.max_width}, {"max_step", &fp.max_step}, {"freeze_after", &fp.freeze_after},
                      {"foot_radius", &fp.foot_radius}, {"touchdown_z", &fp.touchdown_z}}) {
    Num(f, k, v);
  }
  f.CheckAllUsed();

  Params t = Section(root, "trunk", source);
  auto& tr = c->trunk;
  Num(t, "com_height", &tr.com_height);
  Vec(t, "kp_com", &tr.kp_com);
  Vec(t, "kd_com", &tr.kd_com);
  Vec(t, "kp_rot", &tr.kp_rot);
  Vec(t, "kd_rot", &tr.kd_rot);
  Vec(t, "q1", &tr.q1);
  for (auto [k, v] : {std::pair{"q2", &tr.q2}, {"mu", &tr.mu}, {"fz_min", &tr.fz_min}, {"fz_max", &tr.fz_max}, {"ramp", &tr.ramp}}) {
    Num(t, k, v);
  }
  t.CheckAllUsed();

  Params k = Section(root, "tasks", source);
  auto& tk = c->tasks;
  Vec(k, "kp_rot", &tk.kp_rot);
  Vec(k, "kd_rot", &tk.kd_rot);
  Vec(k, "kp_com", &tk.kp_com);
  Vec(k, "kd_com", &tk.kd_com);
  Vec(k, "kp_swing", &tk.kp_swing);
  Vec(k, "kd_swing", &tk.kd_swing);
  Num(k, "damping", &tk.damping);
  k.CheckAllUsed();

  Params q = Section(root, "torque_qp", source);
  auto& tq = c->torque_qp;
  Vec(q, "w1", &tq.w1);
  Vec(q, "w2", &tq.w2);
  for (auto [key, v] : {std::pair{"w_force", &tq.w_force}, {"w_eps", &tq.w_eps}, {"w_eta", &tq.w_eta}, {"mu", &tq.mu}, {"fz_max", &tq.fz_max}}) {
    Num(q, key, v);
  }
  q.CheckAllUsed();

  Params j = Section(root, "joint_feedback", source);
  auto& jf = c->joint_feedback;
  Vec(j, "kp_stance", &jf.kp_stance);
  Vec(j, "kd_stance", &jf.kd_stance);
  Vec(j, "kp_swing", &jf.kp_swing);
  Vec(j, "kd_swing", &jf.kd_swing);
  j.CheckAllUsed();
}

void LoadControllerConfig(const std::string& path, ControllerConfig* c) {
  std::ifstream f(path);
  if (!f) throw InputError("cannot read the controller configuration '" + path + "': no such file or not readable");
  std::stringstream s;
  s << f.rdbuf();
  LoadControllerConfigText(s.str(), path, c);
}

std::string DefaultControllerConfigPath() { return std::string(BRAVER_SOURCE_DIR) + "/diagrams/config/controller.yaml"; }

}  // namespace braver
