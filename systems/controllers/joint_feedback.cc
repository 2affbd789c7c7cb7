#include "systems/controllers/joint_feedback.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace braver {

JointFeedback::JointFeedback(std::string name, const JointFeedbackConfig& c, const Vector6d& limits, double period_s)
    : System(std::move(name)), config_(c), limits_(limits) {
  if (!((limits.array() > 0.0).all())) throw InputError("joint feedback: effort limits must be > 0 N m");
  if (!(c.chatter_threshold >= 0.0 && std::isfinite(c.chatter_threshold))) {
    throw InputError("joint feedback: chatter_threshold must be >= 0 (rad/s)^2 (0: off), got " + std::to_string(c.chatter_threshold));
  }
  if (!(c.chatter_tau >= 0.0 && c.chatter_tau <= 10.0)) throw InputError("joint feedback: chatter_tau must be in [0, 10] s, got " + std::to_string(c.chatter_tau));
  if (!(c.chatter_arm_s >= 0.0 && c.chatter_arm_s <= 3600.0)) {
    throw InputError("joint feedback: chatter_arm_s must be in [0, 3600] s, got " + std::to_string(c.chatter_arm_s));
  }
  if (!(c.chatter_kd_stance_scale > 0.0 && c.chatter_kd_stance_scale <= 1.0)) {
    throw InputError("joint feedback: chatter_kd_stance_scale must be in (0, 1], got " + std::to_string(c.chatter_kd_stance_scale));
  }
  if (!(c.chatter_scale > 0.0 && c.chatter_scale <= 1.0)) {
    throw InputError("joint feedback: chatter_scale must be in (0, 1], got " + std::to_string(c.chatter_scale));
  }
  if (!(c.chatter_scale_2 > 0.0 && c.chatter_scale_2 <= c.chatter_scale)) {
    throw InputError("joint feedback: chatter_scale_2 must be in (0, chatter_scale], got " + std::to_string(c.chatter_scale_2));
  }
  if (!(c.chatter_persist_s >= 0.0 && c.chatter_persist_s <= 3600.0)) {
    throw InputError("joint feedback: chatter_persist_s must be in [0, 3600] s, got " + std::to_string(c.chatter_persist_s));
  }
  period_ = period_s;
  DeclarePeriod(period_s);
  command_ = DeclareInput<JointCommand>("command");
  reference_ = DeclareInput<JointReference>("reference");
  state_ = DeclareInput<RobotState>("state");
  gait_ = DeclareInput<GaitState>("gait");
  tau_ = DeclareOutput<Vector6d>("tau", "N m", &JointFeedback::CalcTau, AllInputs(*this));
  faults_ = DeclareOutput<double>("faults", "", &JointFeedback::CalcFaults, AllInputs(*this));
  chatter_ = DeclareOutput<double>("chatter", "(rad/s)^2", &JointFeedback::CalcChatter, {});
  memory_ = DeclareState<Memory>("memory", Memory{});
}

void JointFeedback::CalcTau(const Context& ctx, Vector6d* out) const {
  const JointCommand& cmd = ctx.input(command_);
  const JointReference& ref = ctx.input(reference_);
  const RobotState& x = ctx.input(state_);
  const GaitState& g = ctx.input(gait_);
  const Memory& mem = ctx.state(memory_);
  const double swing = mem.level == 0 ? 1.0 : (mem.level == 1 ? config_.chatter_scale : config_.chatter_scale_2);
  const double stance_kd = mem.level > 0 ? config_.chatter_kd_stance_scale : 1.0;
  Vector6d kp, kd;
  for (int i = 0; i < kNumLegs; ++i) {
    kp.segment<3>(3 * i) = g.stance[i] ? config_.kp_stance : Eigen::Vector3d(swing * config_.kp_swing);
    kd.segment<3>(3 * i) = g.stance[i] ? Eigen::Vector3d(stance_kd * config_.kd_stance) : Eigen::Vector3d(swing * config_.kd_swing);
  }
  const Vector6d tau = cmd.tau + kp.cwiseProduct(ref.q - x.q.tail<6>()) + kd.cwiseProduct(ref.qd - x.v.tail<6>());
  if (!tau.allFinite()) {
    *out = ctx.state(memory_).last;
    return;
  }
  *out = tau.cwiseMax(-limits_).cwiseMin(limits_);
}

void JointFeedback::CalcFaults(const Context& ctx, double* out) const {
  Vector6d tau;
  CalcTau(ctx, &tau);
  const bool fault = !(ctx.input(command_).tau.allFinite() && ctx.input(reference_).q.allFinite() &&
                       ctx.input(reference_).qd.allFinite() &&
                       ctx.input(state_).q.allFinite() && ctx.input(state_).v.allFinite());
  *out = ctx.state(memory_).faults + (fault ? 1.0 : 0.0);
}

void JointFeedback::Update(Context& ctx) const {
  Memory& m = ctx.mutable_state(memory_);
  m.last = ctx.output(tau_);
  m.faults = ctx.output(faults_);
  m.t += period_;
  const Vector6d qd = ctx.input(state_).v.tail<6>();
  if (!qd.allFinite()) return;  // a lost sample neither feeds nor resets the guard
  if (m.rates_seen == 2) {
    const Vector6d d = qd - 2.0 * m.qd1 + m.qd2;
    m.power += (d.cwiseAbs2() - m.power) * (period_ / (config_.chatter_tau + period_));
    const bool armed = config_.chatter_threshold > 0.0 && m.t <= config_.chatter_arm_s;
    // Only a swing leg's joints can latch: a touch-down impact rings in the leg entering stance.
    const GaitState& g = ctx.input(gait_);
    double swing_power = 0.0;
    for (int i = 0; i < kNumLegs; ++i) {
      if (!g.stance[i]) swing_power = std::max(swing_power, m.power.segment<3>(3 * i).maxCoeff());
    }
    if (armed && swing_power > config_.chatter_threshold) {
      m.above_s += period_;
      m.level = std::max(m.level, m.above_s > config_.chatter_persist_s ? 2 : 1);
    }
  } else {
    ++m.rates_seen;
  }
  m.qd2 = m.qd1;
  m.qd1 = qd;
}

}  // namespace braver
