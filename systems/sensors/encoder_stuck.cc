#include "systems/sensors/encoder_stuck.h"

#include <cmath>

#include "systems/sensors/sensor_checks.h"

namespace braver {
namespace {
std::string Text(double v) { return FormatSensorValue(Eigen::VectorXd::Constant(1, v)); }
}  // namespace

EncoderStuck::EncoderStuck(std::string name, int joint, double start_s, double duration_s, double period_s)
    : System(std::move(name)), joint_(joint), start_(start_s), end_(start_s + duration_s) {
  if (joint < 0 || joint >= 6) ThrowSensorParameterError(*this, "joint", "be a joint index in [0, 6)", std::to_string(joint));
  if (!(std::isfinite(start_s) && start_s >= 0.0)) ThrowSensorParameterError(*this, "start", "be finite and >= 0 s", Text(start_s));
  if (!(std::isfinite(duration_s) && duration_s >= 0.0)) ThrowSensorParameterError(*this, "duration", "be finite and >= 0 s", Text(duration_s));
  CheckSensorPeriod(*this, period_s);
  DeclarePeriod(period_s);
  in_ = DeclareInput<JointSample>("in");
  out_ = DeclareOutput<JointSample>("out", "rad, rad/s", &EncoderStuck::Calc, {in_.index});
  held_ = DeclareState<Eigen::Vector2d>("held", Eigen::Vector2d::Constant(kUnset));
}

void EncoderStuck::Update(Context& ctx) const {
  if (Stuck(ctx.time()) && ctx.state(held_)[0] != kUnset) return;
  const JointSample& s = ctx.input(in_);
  ctx.mutable_state(held_) << s.q[joint_], s.qd[joint_];
}

void EncoderStuck::Calc(const Context& c, JointSample* out) const {
  *out = c.input(in_);
  const Eigen::Vector2d& h = c.state(held_);
  if (!Stuck(c.time()) || h[0] == kUnset) return;
  out->q[joint_] = h[0];
  out->qd[joint_] = h[1];
}

}  // namespace braver
