#include "systems/controllers/foot_placement.h"

#include <algorithm>
#include <cmath>

namespace braver {

FootPlacement::FootPlacement(std::string name, const FootPlacementConfig& c, double period_s)
    : System(std::move(name)), config_(c), period_(period_s) {
  if (!(c.max_width > c.min_width && c.min_width >= 0.0)) {
    throw InputError("foot placement: need 0 <= min_width < max_width, got " + std::to_string(c.min_width) + ", " +
                     std::to_string(c.max_width));
  }
  if (!(c.max_step > 0.0)) throw InputError("foot placement: max_step must be > 0 m");
  DeclarePeriod(period_s);
  model_ = DeclareInput<ModelView>("model");
  gait_ = DeclareInput<GaitState>("gait");
  command_ = DeclareInput<Eigen::Vector3d>("command", "m/s", Eigen::Vector3d::Zero());
  targets_ = DeclareOutput<FootTargets>("targets", "m", &FootPlacement::CalcTargets,
                                        {model_.index, gait_.index, command_.index});
  memory_ = DeclareState<Memory>("memory", Memory{});
}

void FootPlacement::CalcTargets(const Context& ctx, FootTargets* out) const {
  const RobotModel& m = *ctx.input(model_).model;
  const GaitState& g = ctx.input(gait_);
  const Memory& mem = ctx.state(memory_);
  const Eigen::Vector3d& vd = ctx.input(command_);
  const Eigen::Vector3d c = m.com_position(), cd = m.com_velocity();
  const Eigen::Matrix3d& R = m.torso_rotation();
  const double yaw = std::atan2(R(1, 0), R(0, 0));
  const Eigen::Vector2d heading(std::cos(yaw), std::sin(yaw)), left(-std::sin(yaw), std::cos(yaw));
  *out = mem.targets;
  for (int i = 0; i < kNumLegs; ++i) {
    if (g.stance[i] || !mem.initialized) {
      // In stance the foot is where it is; it lifts off from there.
      out->liftoff[i] = m.foot_position(i);
      out->touchdown[i] = m.foot_position(i);
      continue;
    }
    if (mem.was_stance[i]) out->liftoff[i] = m.foot_position(i);  // this tick lifts off
    if (g.swing_progress[i] > config_.freeze_after && !mem.was_stance[i]) continue;  // held
    const double t_rem = (1.0 - g.swing_progress[i]) * g.swing_duration;
    const Eigen::Vector2d c_td = c.head<2>() + cd.head<2>() * t_rem;
    const Eigen::Vector2d v = cd.head<2>();
    Eigen::Vector2d step = v * (0.5 * g.stance_duration) + config_.k_v * (v - vd.head<2>()) + config_.k_i * mem.integral;
    // Heading-frame clamps: forward/back length, lateral offset outward of the CoM.
    double fwd = std::clamp(step.dot(heading), -config_.max_step, config_.max_step);
    const double side = i == 0 ? 1.0 : -1.0;
    double lat = side * config_.lateral_offset + step.dot(left);
    lat = side * std::clamp(side * lat, config_.min_width, config_.max_width);
    const Eigen::Vector2d p = c_td + fwd * heading + lat * left;
    out->touchdown[i] << p.x(), p.y(), config_.foot_radius + config_.touchdown_z;
  }
}

void FootPlacement::Update(Context& ctx) const {
  Memory& mem = ctx.mutable_state(memory_);
  CalcTargets(ctx, &mem.targets);
  const GaitState& g = ctx.input(gait_);
  for (int i = 0; i < kNumLegs; ++i) mem.was_stance[i] = g.stance[i];
  mem.initialized = true;
  if (g.walking) {
    const Eigen::Vector2d err = ctx.input(model_).model->com_velocity().head<2>() - ctx.input(command_).head<2>();
    mem.integral = (mem.integral + err * period_).cwiseMax(-config_.max_integral).cwiseMin(config_.max_integral);
  }
}

}  // namespace braver
