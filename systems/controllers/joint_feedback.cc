#include "systems/controllers/joint_feedback.h"

namespace braver {

JointFeedback::JointFeedback(std::string name, const JointFeedbackConfig& c, const Vector6d& limits, double period_s)
    : System(std::move(name)), config_(c), limits_(limits) {
  if (!((limits.array() > 0.0).all())) throw InputError("joint feedback: effort limits must be > 0 N m");
  DeclarePeriod(period_s);
  command_ = DeclareInput<JointCommand>("command");
  reference_ = DeclareInput<JointReference>("reference");
  state_ = DeclareInput<RobotState>("state");
  gait_ = DeclareInput<GaitState>("gait");
  tau_ = DeclareOutput<Vector6d>("tau", "N m", &JointFeedback::CalcTau, AllInputs(*this));
  faults_ = DeclareOutput<double>("faults", "", &JointFeedback::CalcFaults, AllInputs(*this));
  memory_ = DeclareState<Memory>("memory", Memory{});
}

void JointFeedback::CalcTau(const Context& ctx, Vector6d* out) const {
  const JointCommand& cmd = ctx.input(command_);
  const JointReference& ref = ctx.input(reference_);
  const RobotState& x = ctx.input(state_);
  const GaitState& g = ctx.input(gait_);
  Vector6d kp, kd;
  for (int i = 0; i < kNumLegs; ++i) {
    kp.segment<3>(3 * i) = g.stance[i] ? config_.kp_stance : config_.kp_swing;
    kd.segment<3>(3 * i) = g.stance[i] ? config_.kd_stance : config_.kd_swing;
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
}

}  // namespace braver
