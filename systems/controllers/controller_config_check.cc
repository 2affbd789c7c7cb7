#include "systems/controllers/controller_config_check.h"

#include <cmath>
#include <functional>
#include <sstream>
#include <string>

#include "systems/controllers/kin_wbc.h"
#include "systems/controllers/swing_trajectory.h"
#include "systems/controllers/whole_body_planner.h"
#include "systems/framework/input_error.h"

namespace braver {
namespace {

std::string Str(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

// "section: key must be <what>, got <the first offending entry>".
template <typename Vec>
void Require(const std::string& key, const Vec& v, const std::function<bool(double)>& ok, const std::string& what) {
  for (int i = 0; i < static_cast<int>(v.size()); ++i) {
    if (!ok(v[i])) {
      throw InputError(key + " must be " + what + ", got " + Str(v[i]) +
                       (v.size() > 1 ? " (entry " + std::to_string(i) + ")" : std::string()));
    }
  }
}
void Require(const std::string& key, double v, const std::function<bool(double)>& ok, const std::string& what) {
  Require(key, Eigen::Matrix<double, 1, 1>(v), ok, what);
}

// Runs a block constructor; its InputError gets `prefix` in front.
void Construct(const std::string& prefix, const std::function<void()>& make) {
  try {
    make();
  } catch (const InputError& e) {
    throw InputError(prefix + e.what());
  }
}

}  // namespace

void CheckControllerConfig(const ControllerConfig& c, double base_step_s) {
  const auto nonneg = [](double x) { return x >= 0.0; };
  const auto pos = [](double x) { return x > 0.0; };
  Require("period_s", c.period_s, [](double x) { return x > 0.0 && x <= 0.1; }, "in (0, 0.1] s (0.002 for 500 Hz)");
  const double ratio = c.period_s / base_step_s;
  if (std::abs(ratio - std::round(ratio)) > 1e-6) {
    throw InputError("period_s must be an integer multiple of the " + Str(base_step_s * 1e3) + " ms base step, got " + Str(c.period_s));
  }
  const double T = c.period_s;
  Construct("section 'gait': ", [&] { GaitScheduler("gait", c.gait, T); });
  Construct("section 'foot_placement': ", [&] { FootPlacement("foot_placement", c.foot_placement, T); });
  Construct("section 'ground': ", [&] { GroundEstimator("ground", c.ground, T); });
  Construct("section 'slip': ", [&] { SlipDetector("slip", c.slip, T); });
  Construct("section 'trunk': ", [&] { TrunkPlanner("trunk", c.trunk, T); });
  Construct("swing_height: ", [&] { SwingTrajectory("swing", c.swing_height, T); });
  Construct("", [&] { CommandRateLimiter("command_limit", c.command_limit, T); });
  Construct("section 'swing_lead': ", [&] { SwingTrajectory("swing", 0.05, T, c.swing_lead); });
  Construct("kinwbc_max_step: ", [&] { KinWbc("kinwbc", c.tasks, c.kinwbc_max_step, T); });
  const TrunkPlannerConfig& tr = c.trunk;
  for (const auto& [k, v] : {std::pair{"kp_com", &tr.kp_com}, {"kd_com", &tr.kd_com}, {"kp_rot", &tr.kp_rot}, {"kd_rot", &tr.kd_rot}})
    Require(std::string("trunk: ") + k, *v, nonneg, ">= 0");
  Require("trunk: q1", tr.q1, nonneg, ">= 0");
  const TaskGains& g = c.tasks;
  for (const auto& [k, v] : {std::pair{"kp_rot", &g.kp_rot}, {"kd_rot", &g.kd_rot}, {"kp_com", &g.kp_com}, {"kd_com", &g.kd_com},
                             {"kp_swing", &g.kp_swing}, {"kd_swing", &g.kd_swing}})
    Require(std::string("tasks: ") + k, *v, nonneg, ">= 0");
  Require("tasks: damping", g.damping, pos, "> 0");
  Construct("tasks: ", [&] { CheckSwingSchedule(g); });
  const TorqueQpConfig& q = c.torque_qp;
  Require("torque_qp: w1", q.w1, pos, "> 0");
  Require("torque_qp: w2", q.w2, pos, "> 0");
  for (const auto& [k, v] : {std::pair{"w_force", q.w_force}, {"w_eps", q.w_eps}, {"w_eta", q.w_eta}, {"mu", q.mu}, {"fz_max", q.fz_max}})
    Require(std::string("torque_qp: ") + k, v, pos, "> 0");
  const JointFeedbackConfig& j = c.joint_feedback;
  for (const auto& [k, v] : {std::pair{"kp_stance", &j.kp_stance}, {"kd_stance", &j.kd_stance}, {"kp_swing", &j.kp_swing}, {"kd_swing", &j.kd_swing}})
    Require(std::string("joint_feedback: ") + k, *v, nonneg, ">= 0");
}

}  // namespace braver
