#include "systems/estimators/low_lag_estimator.h"

#include <algorithm>
#include <cmath>

#include "systems/estimators/gait_noise_canceller.h"

namespace braver {

Eigen::Vector3d LowLagSmoothing(const Eigen::Vector3d& floors, const LowLagEstimatorConfig& c) {
  const double noise = c.noise_smoothing_s * std::sqrt(std::max(0.0, c.kf.gyro_noise) / 1.0);
  return floors.cwiseMax(noise).cwiseMin(c.gait_cycle_s);
}

std::unique_ptr<Diagram> BuildLowLagEstimator(const LowLagEstimatorConfig& config, const std::string& name) {
  DiagramBuilder b(name);
  const EstimatorFrontEnd fe = AddEstimatorFrontEnd(b, config);
  GaitNoiseCancellerConfig cc;
  cc.period_s = config.period_s;
  cc.gait_cycle_s = config.gait_cycle_s;
  cc.learning_rate = config.learning_rate;
  cc.smoothing_s = LowLagSmoothing(config.force_smoothing_s, config);
  auto& force = b.Add<GaitNoiseCanceller>("canceller_force", cc);
  cc.smoothing_s = LowLagSmoothing(config.torque_smoothing_s, config);
  auto& torque = b.Add<GaitNoiseCanceller>("canceller_torque", cc);
  b.Connect(fe.f_ext_raw(), force.u());
  b.Connect(fe.tau_ext_raw(), torque.u());
  b.ExportInput(force.gait(), "gait");
  b.ExportInput(torque.gait(), "gait");
  ExportEstimatorOutputs(b, force.y(), torque.y(), config.period_s);
  ExportEstimatorFrontEnd(b, fe);
  return b.Build();
}

}  // namespace braver
