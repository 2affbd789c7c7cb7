#include "systems/controllers/slip_detector.h"

#include <algorithm>
#include <cmath>

namespace braver {

SlipDetector::SlipDetector(std::string name, const SlipDetectorConfig& c, double period_s)
    : System(std::move(name)), config_(c), period_(period_s) {
  if (!(c.speed >= 0.0 && c.speed <= 10.0)) throw InputError("slip detector: speed must be in [0, 10] m/s (0: off), got " + std::to_string(c.speed));
  if (!(c.vertical_speed > 0.0 && c.vertical_speed <= 10.0)) {
    throw InputError("slip detector: vertical_speed must be in (0, 10] m/s, got " + std::to_string(c.vertical_speed));
  }
  if (!(c.settle >= 0.0 && c.settle < 0.5)) throw InputError("slip detector: settle must be in [0, 0.5), got " + std::to_string(c.settle));
  if (!(c.persist_s >= 0.0 && c.persist_s <= 10.0)) throw InputError("slip detector: persist_s must be in [0, 10] s, got " + std::to_string(c.persist_s));
  if (!(c.arm_s >= 0.0 && c.arm_s <= 3600.0)) throw InputError("slip detector: arm_s must be in [0, 3600] s, got " + std::to_string(c.arm_s));
  if (!(c.ramp_s >= 0.0 && c.ramp_s <= 10.0)) throw InputError("slip detector: ramp_s must be in [0, 10] s, got " + std::to_string(c.ramp_s));
  DeclarePeriod(period_s);
  model_ = DeclareInput<ModelView>("model");
  gait_ = DeclareInput<GaitState>("gait");
  level_ = DeclareOutput<double>("level", "", &SlipDetector::CalcLevel, {});
  memory_ = DeclareState<Memory>("memory", Memory{});
}

void SlipDetector::Update(Context& ctx) const {
  Memory& m = ctx.mutable_state(memory_);
  m.t += period_;
  if (m.latched_at >= 0.0) {
    m.level = config_.ramp_s > 0.0 ? std::min(1.0, (m.t - m.latched_at) / config_.ramp_s) : 1.0;
    return;
  }
  const GaitState& g = ctx.input(gait_);
  if (!g.walking) return;
  m.walking_s += period_;
  if (!(config_.speed > 0.0) || m.walking_s > config_.arm_s) return;
  const RobotModel& model = *ctx.input(model_).model;
  bool slipping = false;
  for (int i = 0; i < kNumLegs; ++i) {
    const double p = g.stance_progress[i];
    if (!g.stance[i] || g.stance[1 - i] || p < config_.settle || p > 1.0 - config_.settle) continue;
    const Eigen::Vector3d v = model.foot_jacobian(i) * model.v();
    // Sliding along the ground: fast horizontally, not leaving it (a foot that bounced off after a
    // scuff rises at > 0.1 m/s). A non-finite state compares false.
    slipping = slipping || (v.head<2>().norm() > config_.speed && std::abs(v.z()) < config_.vertical_speed);
  }
  if (!slipping) {
    m.slip_s = 0.0;
    return;
  }
  m.slip_s += period_;
  if (m.slip_s > config_.persist_s) m.latched_at = m.t;
}

}  // namespace braver
