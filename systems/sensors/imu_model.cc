#include "systems/sensors/imu_model.h"

#include <cmath>

#include "systems/sensors/sensor_checks.h"

namespace braver {

ImuModel::ImuModel(std::string name, const ImuConfig& config) : System(std::move(name)), config_(config) {
  CheckSensorPeriod(*this, config_.period_s);
  CheckSensorVector(*this, "gyro_noise_stddev", config_.gyro_noise_stddev, true, "rad/s");
  CheckSensorVector(*this, "accel_noise_stddev", config_.accel_noise_stddev, true, "m/s^2");
  CheckSensorVector(*this, "gyro_bias", config_.gyro_bias, false, "rad/s");
  CheckSensorVector(*this, "accel_bias", config_.accel_bias, false, "m/s^2");
  CheckSensorVector(*this, "gravity", Eigen::VectorXd::Constant(1, config_.gravity), true, "m/s^2");
  DeclarePeriod(config_.period_s);
  torso_ = DeclareInput<TorsoMotion>("torso");
  sample_ = DeclareOutput<ImuSample>("sample", "m/s^2, rad/s", &ImuModel::CalcSample, {torso_.index});
  noise_ = DeclareState<Noise>("noise", [this] { return FirstDraw(); });
}

ImuModel::Noise ImuModel::FirstDraw() const {
  Noise n{NormalSampler(config_.seed)};
  Draw(&n);
  return n;
}

void ImuModel::Draw(Noise* n) const {
  for (int i = 0; i < 3; ++i) n->gyro[i] = config_.gyro_noise_stddev[i] * n->stream.Next();
  for (int i = 0; i < 3; ++i) n->accel[i] = config_.accel_noise_stddev[i] * n->stream.Next();
}

void ImuModel::CalcSample(const Context& ctx, ImuSample* out) const {
  const TorsoMotion& m = ctx.input(torso_);
  const Noise& n = ctx.state(noise_);
  const Eigen::Vector3d a_minus_g = m.linear_acceleration + Eigen::Vector3d(0.0, 0.0, config_.gravity);
  out->specific_force.noalias() = m.rotation.transpose() * a_minus_g;
  out->specific_force += config_.accel_bias + n.accel;
  out->angular_rate.noalias() = m.rotation.transpose() * m.angular_velocity;
  out->angular_rate += config_.gyro_bias + n.gyro;
  out->rotation = m.rotation;
}

}  // namespace braver
