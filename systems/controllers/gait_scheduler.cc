#include "systems/controllers/gait_scheduler.h"

#include <algorithm>
#include <cmath>

namespace braver {

GaitScheduler::GaitScheduler(std::string name, const GaitConfig& c, double period_s)
    : System(std::move(name)), config_(c), period_(period_s) {
  if (!(c.cycle_s > 0.0)) throw InputError("gait: cycle_s must be > 0 s, got " + std::to_string(c.cycle_s));
  if (!(c.duty > 0.5 && c.duty < 1.0)) {
    throw InputError("gait: duty must be in (0.5, 1) so that a biped always has a foot down, got " + std::to_string(c.duty));
  }
  if (!(c.start_s >= 0.0)) throw InputError("gait: start_s must be >= 0 s, got " + std::to_string(c.start_s));
  if (c.first_leg != 0 && c.first_leg != 1) {
    throw InputError("gait: first_leg must be 0 (left) or 1 (right), got " + std::to_string(c.first_leg));
  }
  if (!(c.load_force >= 0.0 && std::isfinite(c.load_force))) {
    throw InputError("gait: load_force must be >= 0 N (0 turns the load-sensed start off), got " + std::to_string(c.load_force));
  }
  if (!(c.load_start_s >= 0.0 && std::isfinite(c.load_start_s))) {
    throw InputError("gait: load_start_s must be a finite time >= 0 s (at or after start_s: no early start), got " +
                     std::to_string(c.load_start_s));
  }
  DeclarePeriod(period_s);
  load_ = DeclareInput<Eigen::Matrix<double, 6, 1>>("load", "N, N m", Eigen::Matrix<double, 6, 1>::Zero());
  model_ = DeclareInput<ModelView>("model", "", ModelView{});
  gait_ = DeclareOutput<GaitState>("gait", "", &GaitScheduler::CalcGait, {});
  start_ = DeclareState<Start>("start", Start{c.start_s, c.first_leg, false});
}

void GaitScheduler::CalcGait(const Context& ctx, GaitState* out) const {
  const Start& s = ctx.state(start_);
  *out = At(ctx.time(), s.t_start, s.first_leg);
  if (!out->walking) out->lateral_load = s.lateral;
}

void GaitScheduler::Update(Context& ctx) const {
  const double t = ctx.time();
  Start& s = ctx.mutable_state(start_);
  if (t >= s.t_start) return;
  const Eigen::Vector2d f = ctx.input(load_).head<2>();
  if (!f.allFinite()) {
    s.lateral = 0.0;
    return;
  }
  const RobotModel* m = ctx.input(model_).model;
  double yaw = 0.0;
  if (m != nullptr) yaw = std::atan2(m->torso_rotation()(1, 0), m->torso_rotation()(0, 0));
  const double forward = f.x() * std::cos(yaw) + f.y() * std::sin(yaw), lateral = -f.x() * std::sin(yaw) + f.y() * std::cos(yaw);
  s.lateral = lateral;
  // Only while standing on the time-only schedule: a start moves once, and only earlier.
  if (config_.load_force <= 0.0 || s.sensed) return;
  const double t_start = std::max(config_.load_start_s, t + period_);
  if (!(forward > config_.load_force) || t_start >= config_.start_s) return;
  s = Start{t_start, lateral > config_.load_force ? 1 : 0, true, lateral};
}

GaitState GaitScheduler::At(double t, double t_start, int first_leg) const {
  GaitState g;
  g.stance_duration = config_.duty * config_.cycle_s;
  g.swing_duration = (1.0 - config_.duty) * config_.cycle_s;
  g.walking = t >= t_start;
  g.start_in = g.walking ? 0.0 : t_start - t;
  g.first_leg = first_leg;
  // The first leg starts its swing at t_start; the other one is half a cycle behind.
  double offset[kNumLegs] = {config_.duty - 0.5, config_.duty - 0.5};
  offset[first_leg] = config_.duty;
  for (int i = 0; i < kNumLegs; ++i) {
    if (!g.walking) {
      g.phase[i] = offset[i];
      g.stance[i] = true;
      g.stance_progress[i] = 0.5;
      if (i == first_leg) {
        const double left = (t_start - t) / (config_.duty * config_.cycle_s);
        g.stance_progress[i] = std::clamp(1.0 - left, 0.5, 1.0);
      }
      g.swing_progress[i] = 0.0;
      continue;
    }
    double p = (t - t_start) / config_.cycle_s + offset[i];
    p -= std::floor(p);
    g.phase[i] = p;
    g.stance[i] = p < config_.duty;
    g.stance_progress[i] = g.stance[i] ? p / config_.duty : 1.0;
    g.swing_progress[i] = g.stance[i] ? 0.0 : (p - config_.duty) / (1.0 - config_.duty);
  }
  return g;
}

}  // namespace braver
