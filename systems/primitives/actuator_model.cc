#include "systems/primitives/actuator_model.h"

#include <cmath>

#include "systems/primitives/parameter_checks.h"

namespace braver {

ActuatorModel::ActuatorModel(std::string name, const ActuatorModelConfig& config, const Vector6& effort_limits)
    : System(std::move(name)), config_(config) {
  if (config_.delay_samples < 0 || config_.delay_samples > kMaxDelay) {
    ThrowParameterError(*this, "delay_samples", "be a whole number of samples in [0, " + std::to_string(kMaxDelay) + "]",
                        std::to_string(config_.delay_samples));
  }
  CheckNonNegative(*this, "noise_stddev", config_.noise_stddev, "N m");
  if (!(config_.limit_fraction > 0.0 && config_.limit_fraction <= 1.0)) {
    ThrowParameterError(*this, "limit_fraction", "be a fraction in (0, 1] of the nominal torque limit", FormatValue(config_.limit_fraction));
  }
  if (!effort_limits.allFinite() || !(effort_limits.minCoeff() > 0.0)) {
    ThrowParameterError(*this, "effort_limits", "be finite and > 0 N m per joint", FormatValue(effort_limits));
  }
  CheckPeriod(*this, config_.period_s, true);
  limits_ = config_.limit_fraction * effort_limits;
  DeclarePeriod(config_.period_s);
  command_ = DeclareInput<Vector6>("command");
  std::vector<int> feedthrough;
  if (config_.delay_samples == 0) feedthrough.push_back(command_.index);
  tau_ = DeclareOutput<Vector6>("tau", "N m", &ActuatorModel::CalcTau, feedthrough);
  line_ = DeclareState<Line>("line", [this] { return Fresh(); });
}

ActuatorModel::Line ActuatorModel::Fresh() const {
  Line l;
  for (Vector6& u : l.past) u.setZero();  // Eigen leaves fixed-size matrices uninitialized
  l.stream = NormalSampler(config_.seed);
  Draw(&l);
  return l;
}

void ActuatorModel::Draw(Line* l) const {
  if (config_.noise_stddev == 0.0) return;
  for (int i = 0; i < 6; ++i) l->noise[i] = config_.noise_stddev * l->stream.Next();
}

void ActuatorModel::Update(Context& ctx) const {
  Line& l = ctx.mutable_state(line_);
  const int n = config_.delay_samples;
  if (n > 0) {
    l.past[l.head] = ctx.input(command_);
    l.head = (l.head + 1) % n;
  }
  Draw(&l);
}

void ActuatorModel::CalcTau(const Context& ctx, Vector6* out) const {
  const Line& l = ctx.state(line_);
  const Vector6& u = config_.delay_samples == 0 ? ctx.input(command_) : l.past[l.head];
  *out = u + l.noise;
  if (out->allFinite()) *out = out->cwiseMax(-limits_).cwiseMin(limits_);
}

}  // namespace braver
