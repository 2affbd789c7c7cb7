#include "systems/controllers/gait_scheduler.h"

#include <algorithm>
#include <cmath>

namespace braver {

GaitScheduler::GaitScheduler(std::string name, const GaitConfig& c, double period_s)
    : System(std::move(name)), config_(c) {
  if (!(c.cycle_s > 0.0)) throw InputError("gait: cycle_s must be > 0 s, got " + std::to_string(c.cycle_s));
  if (!(c.duty > 0.5 && c.duty < 1.0)) {
    throw InputError("gait: duty must be in (0.5, 1) so that a biped always has a foot down, got " + std::to_string(c.duty));
  }
  if (!(c.start_s >= 0.0)) throw InputError("gait: start_s must be >= 0 s, got " + std::to_string(c.start_s));
  if (c.first_leg != 0 && c.first_leg != 1) {
    throw InputError("gait: first_leg must be 0 (left) or 1 (right), got " + std::to_string(c.first_leg));
  }
  DeclarePeriod(period_s);
  gait_ = DeclareOutput<GaitState>("gait", "", &GaitScheduler::CalcGait, {});
}

GaitState GaitScheduler::At(double t) const {
  GaitState g;
  g.stance_duration = config_.duty * config_.cycle_s;
  g.swing_duration = (1.0 - config_.duty) * config_.cycle_s;
  g.walking = t >= config_.start_s;
  // The first leg starts its swing at t_start; the other one is half a cycle behind.
  double offset[kNumLegs] = {config_.duty - 0.5, config_.duty - 0.5};
  offset[config_.first_leg] = config_.duty;
  for (int i = 0; i < kNumLegs; ++i) {
    if (!g.walking) {
      g.phase[i] = offset[i];
      g.stance[i] = true;
      g.stance_progress[i] = 0.5;
      if (i == config_.first_leg) {
        const double left = (config_.start_s - t) / (config_.duty * config_.cycle_s);
        g.stance_progress[i] = std::clamp(1.0 - left, 0.5, 1.0);
      }
      g.swing_progress[i] = 0.0;
      continue;
    }
    double p = (t - config_.start_s) / config_.cycle_s + offset[i];
    p -= std::floor(p);
    g.phase[i] = p;
    g.stance[i] = p < config_.duty;
    g.stance_progress[i] = g.stance[i] ? p / config_.duty : 1.0;
    g.swing_progress[i] = g.stance[i] ? 0.0 : (p - config_.duty) / (1.0 - config_.duty);
  }
  return g;
}

}  // namespace braver
