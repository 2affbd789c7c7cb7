#include "systems/controllers/command_rate_limiter.h"

#include <algorithm>
#include <cmath>

#include "systems/framework/input_error.h"

namespace braver {

CommandRateLimiter::CommandRateLimiter(std::string name, const CommandLimitConfig& c, double period_s)
    : System(std::move(name)), c_(c), period_(period_s) {
  if (!(c.accel > 0.0 && std::isfinite(c.accel))) {
    throw InputError("command limit: command_accel must be a finite number > 0 (m/s^2), got " + std::to_string(c.accel));
  }
  if (!(c.step_max >= 0.0 && std::isfinite(c.step_max))) {
    throw InputError("command limit: command_step_max must be a finite number >= 0 (m/s), got " + std::to_string(c.step_max));
  }
  DeclarePeriod(period_s);
  in_ = DeclareInput<Eigen::Vector3d>("in", "m/s", Eigen::Vector3d::Zero());  // unconnected: stand still
  out_ = DeclareOutput<Eigen::Vector3d>("out", "m/s", &CommandRateLimiter::Calc, {in_.index});
  memory_ = DeclareState<Memory>("memory", Memory{});
}

void CommandRateLimiter::Calc(const Context& ctx, Eigen::Vector3d* out) const {
  const Eigen::Vector3d& u = ctx.input(in_);
  const Memory& m = ctx.state(memory_);
  *out = u;
  for (int i = 0; i < 2; ++i) {
    const double lo = m.started ? m.last[i] - c_.accel * period_ : -c_.step_max;
    const double hi = m.started ? m.last[i] + c_.accel * period_ : c_.step_max;
    (*out)[i] = std::clamp(u[i], lo, hi);
  }
}

void CommandRateLimiter::Update(Context& ctx) const {
  Memory& m = ctx.mutable_state(memory_);
  m.last = ctx.output(out_);
  m.started = true;
}

}  // namespace braver
