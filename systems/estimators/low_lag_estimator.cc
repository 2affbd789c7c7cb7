#include "systems/estimators/low_lag_estimator.h"

#include <algorithm>
#include <cmath>

namespace braver {

Eigen::Vector3d LowLagSmoothing(const Eigen::Vector3d& floors, const LowLagEstimatorConfig& c) {
  const double sigma = std::max(0.0, c.kf.gyro_noise) / 1.0;  // sigma_omega / (1 rad/s)
  const double noise = c.noise_smoothing_s * std::sqrt(sigma);
  return floors.cwiseMax(noise).cwiseMin(c.gait_cycle_s);
}

LowLagStageConfigs LowLagStage(const LowLagEstimatorConfig& config) {
  LowLagStageConfigs s;
  s.force.period_s = s.torque.period_s = config.period_s;
  s.force.gait_cycle_s = s.torque.gait_cycle_s = config.gait_cycle_s;
  s.force.learning_rate = s.torque.learning_rate = config.learning_rate;
  s.force.clip = s.torque.clip = config.clip;
  s.force.smoothing_s = LowLagSmoothing(config.force_smoothing_s, config);
  s.torque.smoothing_s = LowLagSmoothing(config.torque_smoothing_s, config);
  return s;
}

std::unique_ptr<Diagram> BuildLowLagEstimator(const LowLagEstimatorConfig& config, const std::string& name) {
  DiagramBuilder b(name);
  const EstimatorFrontEnd fe = AddEstimatorFrontEnd(b, config);
  const LowLagStageConfigs stage = LowLagStage(config);
  auto& force = b.Add<GaitNoiseCanceller>("canceller_force", stage.force);
  auto& torque = b.Add<GaitNoiseCanceller>("canceller_torque", stage.torque);
  b.Connect(fe.f_ext_raw(), force.u());
  b.Connect(fe.tau_ext_raw(), torque.u());
  b.ExportInput(force.gait(), "gait");
  b.ExportInput(torque.gait(), "gait");
  ExportEstimatorOutputs(b, force.y(), torque.y(), config.period_s);
  ExportEstimatorFrontEnd(b, fe);
  return b.Build();
}

}  // namespace braver
