#include "systems/estimators/mahony_filter.h"

#include <cmath>

#include <Eigen/Geometry>

#include "systems/primitives/parameter_checks.h"

namespace braver {

MahonyFilter::MahonyFilter(std::string name, const MahonyFilterConfig& config) : System(std::move(name)), config_(config) {
  CheckNonNegative(*this, "kp", config_.kp, "1/s");
  CheckNonNegative(*this, "ki", config_.ki, "1/s^2");
  if (!(config_.accel_gate > 0.0 && config_.accel_gate <= 1.0)) {
    ThrowParameterError(*this, "accel_gate", "be a fraction of g in (0, 1]", FormatValue(config_.accel_gate));
  }
  CheckPositive(*this, "gravity", config_.gravity, "m/s^2");
  CheckPeriod(*this, config_.period_s, true);
  DeclarePeriod(config_.period_s);
  in_ = DeclareInput<ImuSample>("imu");
  out_ = DeclareOutput<ImuSample>("sample", "m/s^2, rad/s", &MahonyFilter::CalcImu, {in_.index});
  bias_ = DeclareOutput<Eigen::Vector3d>("bias", "rad/s", &MahonyFilter::CalcBias, {});
  health_ = DeclareOutput<EstimatorHealth>("health", "", &MahonyFilter::CalcHealth, {});
  est_ = DeclareState<Estimate>("estimate", Estimate{});
}

Eigen::Matrix3d MahonyFilter::AttitudeFromAccel(const Eigen::Vector3d& f) {
  // R = Ry(pitch) Rx(roll) (yaw 0) with R' e_z = f / |f|:
  // f / |f| = (-sin p, sin r cos p, cos r cos p).
  const double roll = std::atan2(f.y(), f.z());
  const double pitch = std::atan2(-f.x(), std::hypot(f.y(), f.z()));
  return (Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) * Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX())).toRotationMatrix();
}

void MahonyFilter::Update(Context& ctx) const {
  const ImuSample& s = ctx.input(in_);
  Estimate& e = ctx.mutable_state(est_);
  e.valid = s.specific_force.allFinite() && s.angular_rate.allFinite() && s.specific_force.norm() > 0.0;
  if (!e.valid) {
    ++e.bad_samples;
    return;
  }
  const double T = config_.period_s, norm = s.specific_force.norm();
  const bool gravity_seen = std::abs(norm - config_.gravity) <= config_.accel_gate * config_.gravity;
  if (!e.initialized && gravity_seen) {  // never from a near-zero f (a robot dropped onto its feet)
    e.rotation = AttitudeFromAccel(s.specific_force);
    e.initialized = true;
  }
  Eigen::Vector3d err = Eigen::Vector3d::Zero();
  if (gravity_seen) {
    const Eigen::Vector3d v = e.rotation.transpose().col(2);  // R^' e_z
    err = (s.specific_force / norm).cross(v);
  }
  const Eigen::Vector3d w = s.angular_rate - e.bias + config_.kp * err;
  e.bias -= config_.ki * err * T;
  const double angle = w.norm() * T;
  if (angle > 0.0) e.rotation = e.rotation * Eigen::AngleAxisd(angle, w.normalized()).toRotationMatrix();
  // Re-orthonormalize (round-off only): the nearest rotation through the quaternion.
  e.rotation = Eigen::Quaterniond(e.rotation).normalized().toRotationMatrix();
}

void MahonyFilter::CalcImu(const Context& ctx, ImuSample* out) const {
  const ImuSample& s = ctx.input(in_);
  const Estimate& e = ctx.state(est_);
  out->specific_force = s.specific_force;
  out->angular_rate = s.angular_rate;
  out->rotation = e.rotation;
}

void MahonyFilter::CalcHealth(const Context& ctx, EstimatorHealth* out) const {
  const Estimate& e = ctx.state(est_);
  out->valid = e.valid;
  out->bad_samples = e.bad_samples;
  out->singular = 0;
}

}  // namespace braver
