#include "systems/controllers/start_sway.h"

#include <cmath>
#include <string>
#include <utility>

#include "systems/framework/input_error.h"

namespace braver {

StartSway::StartSway(const StartSwayConfig& c) : config_(c) {
  for (const auto& [name, v] : {std::pair{"sway_shift", c.shift}, {"sway_speed", c.speed}, {"sway_s", c.duration_s},
                                {"kp_sway", c.kp}, {"kd_sway", c.kd}}) {
    if (!(std::isfinite(v) && v >= 0.0)) {
      throw InputError(std::string("start sway: ") + name + " = " + std::to_string(v) + " must be a finite number >= 0");
    }
  }
  if (enabled() && !(c.duration_s > 0.0)) {
    throw InputError("start sway: sway_s must be > 0 when sway_shift or sway_speed is set (or set both to 0: no sway)");
  }
}

Eigen::Vector3d StartSway::Profile(double r) const {
  const double D = config_.duration_s, d = config_.shift, v = config_.speed;
  if (!enabled() || r >= D) return Eigen::Vector3d::Zero();
  const double s = r <= 0.0 ? 1.0 : 1.0 - r / D;
  return Eigen::Vector3d(d * (3 * s * s - 2 * s * s * s) + v * D * (s * s * s - s * s),
                         (d * (6 * s - 6 * s * s) + v * D * (3 * s * s - 2 * s)) / D,
                         r <= 0.0 ? 0.0 : (d * (6 - 12 * s) + v * D * (6 * s - 2)) / (D * D));
}

double StartSway::Command(double r, double e, double e_dot, double k) const {
  const Eigen::Vector3d p = k * Profile(r);
  return p[2] + config_.kp * (p[0] - e) + config_.kd * (p[1] - e_dot);
}

}  // namespace braver
