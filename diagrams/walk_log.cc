#include "diagrams/walk_log.h"

#include "diagrams/state_attitude.h"
#include "diagrams/state_pv.h"

namespace braver {
namespace {

using V3 = Eigen::Vector3d;
using V6 = Eigen::Matrix<double, 6, 1>;

// A system name from an observer's log name ('.' is not allowed in system names).
std::string SystemName(std::string name) {
  for (char& c : name)
    if (c == '.') c = '_';
  return name;
}

std::vector<std::string> Cols(const std::string& prefix, std::initializer_list<const char*> names) {
  std::vector<std::string> v;
  for (const char* n : names) v.push_back(prefix + n);
  return v;
}

void WireTruth(LogSink& log, DiagramBuilder& b, const WalkLogSources& s) {
  const WalkTelemetry& t = *s.telemetry;
  std::vector<std::string> joint_cols, joint_units, tau_cols;
  for (const auto& n : s.joint_names) joint_cols.push_back("q_" + n), joint_units.push_back("rad");
  for (const auto& n : s.joint_names) joint_cols.push_back("qd_" + n), joint_units.push_back("rad/s");
  for (const auto& n : s.joint_names) tau_cols.push_back("tau_" + n);
  b.Connect(t.base(), log.AddChannel<Eigen::Matrix<double, 9, 1>>(
                          "base", {"base_x", "base_y", "base_z", "roll", "pitch", "yaw", "base_vx", "base_vy", "base_vz"},
                          {"m", "m", "m", "rad", "rad", "rad", "m/s", "m/s", "m/s"}));
  b.Connect(t.joints(), log.AddChannel<Eigen::Matrix<double, 12, 1>>("joints", joint_cols, joint_units));
  b.Connect(t.grf(), log.AddChannel<V6>("grf", {"grf_left_x", "grf_left_y", "grf_left_z", "grf_right_x", "grf_right_y", "grf_right_z"},
                                        {"N", "N", "N", "N", "N", "N"}));
  b.Connect(s.controller->GetOutput<V6>("tau"), log.AddChannel<V6>("tau", tau_cols, std::vector<std::string>(tau_cols.size(), "N m")));
  b.Connect(t.feet(), log.AddChannel<V6>("feet", {"foot_left_x", "foot_left_y", "foot_left_z", "foot_right_x", "foot_right_y", "foot_right_z"},
                                         {"m", "m", "m", "m", "m", "m"}));
  b.Connect(t.com_des(), log.AddChannel<V3>("com_des", {"com_des_x", "com_des_y", "com_des_z"}, {"m", "m", "m"}));
  b.Connect(t.gait_flags(), log.AddChannel<Eigen::Vector4d>("gait", {"phase_left", "phase_right", "contact_left", "contact_right"}));
  b.Connect(t.com(), log.AddChannel<V3>("com", {"com_x", "com_y", "com_z"}, {"m", "m", "m"}));
  if (s.cart) b.Connect(t.cart(), log.AddChannel<Eigen::Vector4d>("cart", {"cart_x", "cart_y", "cart_z", "rope_tension"}, {"m", "m", "m", "N"}));
  if (s.box) b.Connect(t.box(), log.AddChannel<Eigen::Matrix<double, 1, 1>>("box", {"box_attached"}));
  b.Connect(s.disturbance->wrench(), log.AddChannel<V6>("disturbance", {"dist_fx", "dist_fy", "dist_fz", "dist_tx", "dist_ty", "dist_tz"},
                                                        {"N", "N", "N", "N m", "N m", "N m"}));
}

// Estimates against the truth.
void WireEstimates(LogSink& log, DiagramBuilder& b, const WalkLogSources& s) {
  b.Connect(s.plant->external_wrench(), log.AddChannel<V6>("ext_true", {"f_ext_true_x", "f_ext_true_y", "f_ext_true_z", "tau_ext_true_x",
                                                                       "tau_ext_true_y", "tau_ext_true_z"},
                                                           {"N", "N", "N", "N m", "N m", "N m"}));
  for (const auto& [name, e, health] : s.observers) {
    b.Connect(e->GetOutput<V3>("f_ext"), log.AddChannel<V3>("f_" + SystemName(name), Cols("f_ext_" + name + "_", {"x", "y", "z"}), {"N", "N", "N"}));
    b.Connect(e->GetOutput<V3>("tau_ext"), log.AddChannel<V3>("tau_" + SystemName(name), Cols("tau_ext_" + name + "_", {"x", "y", "z"}), {"N m", "N m", "N m"}));
    b.Connect(e->GetOutput<EstimatorHealth>(health),
              log.AddChannel<EstimatorHealth>("health_" + SystemName(name), Cols(name + "_", {"valid", "bad_samples", "singular"})));
    if (name == s.observers.front().name && e->FindOutput("forces") >= 0) {
      b.Connect(e->GetOutput<V6>("forces"), log.AddChannel<V6>("grf_est", Cols("grf_est_", {"left_x", "left_y", "left_z", "right_x", "right_y", "right_z"}),
                                                                {"N", "N", "N", "N", "N", "N"}));
    }
  }
  auto& pv = b.Add<StatePv>("state_estimate", s.period_s);
  b.Connect(s.base->state(), pv.state());
  b.Connect(pv.pv(), log.AddChannel<V6>("base_est", Cols("base_est_", {"x", "y", "z", "vx", "vy", "vz"}), {"m", "m", "m", "m/s", "m/s", "m/s"}));
  auto& att = b.Add<StateAttitude>("state_estimate_attitude", s.period_s);
  b.Connect(s.base->state(), att.state());
  b.Connect(att.attitude(), log.AddChannel<V6>("base_est_attitude", Cols("base_est_", {"roll", "pitch", "yaw", "wx", "wy", "wz"}),
                                         {"rad", "rad", "rad", "rad/s", "rad/s", "rad/s"}));
}

}  // namespace

void WireWalkLog(DiagramBuilder& b, LogSink& log, const WalkLogSources& s) {
  WireTruth(log, b, s);
  if (s.base) WireEstimates(log, b, s);
}

}  // namespace braver
