#include "systems/sensors/joint_encoders.h"

#include <cmath>
#include <numbers>

#include "systems/sensors/sensor_checks.h"

namespace braver {

JointEncoders::JointEncoders(std::string name, const JointEncodersConfig& config)
    : System(std::move(name)), config_(config) {
  CheckSensorPeriod(*this, config_.period_s);
  CheckSensorVector(*this, "position_noise_stddev", config_.position_noise_stddev, true, "rad");
  CheckSensorVector(*this, "velocity_noise_stddev", config_.velocity_noise_stddev, true, "rad/s");
  if (config_.counts_per_revolution < 0) {
    ThrowSensorParameterError(*this, "counts_per_revolution", "be an integer >= 0 (0: no quantization)",
                              std::to_string(config_.counts_per_revolution));
  }
  if (config_.counts_per_revolution > 0) step_ = 2.0 * std::numbers::pi / static_cast<double>(config_.counts_per_revolution);
  DeclarePeriod(config_.period_s);
  state_ = DeclareInput<RobotState>("state");
  sample_ = DeclareOutput<JointSample>("sample", "rad, rad/s", &JointEncoders::CalcSample, {state_.index});
  noise_ = DeclareState<Noise>("noise", [this] { return FirstDraw(); });
}

JointEncoders::Noise JointEncoders::FirstDraw() const {
  Noise n{NormalSampler(config_.seed)};
  Draw(&n);
  return n;
}

void JointEncoders::Draw(Noise* n) const {
  for (int i = 0; i < 6; ++i) n->position[i] = config_.position_noise_stddev[i] * n->stream.Next();
  for (int i = 0; i < 6; ++i) n->velocity[i] = config_.velocity_noise_stddev[i] * n->stream.Next();
}

void JointEncoders::CalcSample(const Context& ctx, JointSample* out) const {
  const RobotState& s = ctx.input(state_);
  const Noise& n = ctx.state(noise_);
  out->q = s.q.tail<6>() + n.position;
  out->qd = s.v.tail<6>() + n.velocity;
  if (step_ > 0.0) {
    for (int i = 0; i < 6; ++i) out->q[i] = step_ * std::round(out->q[i] / step_);
  }
}

}  // namespace braver
