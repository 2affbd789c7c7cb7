#include "systems/estimators/mahony_filter.h"

#include <algorithm>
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
  CheckNonNegative(*this, "align_window_s", config_.align_window_s, "s");
  CheckPositive(*this, "gravity", config_.gravity, "m/s^2");
  CheckPeriod(*this, config_.period_s, true);
  DeclarePeriod(config_.period_s);
  in_ = DeclareInput<ImuSample>("imu");
  velocity_in_ = DeclareInput<RobotState>("state", "m/s", RobotState{});
  out_ = DeclareOutput<ImuSample>("sample", "m/s^2, rad/s", &MahonyFilter::CalcImu, {in_.index});
  bias_ = DeclareOutput<Eigen::Vector3d>("bias", "rad/s", &MahonyFilter::CalcBias, {});
  health_ = DeclareOutput<EstimatorHealth>("health", "", &MahonyFilter::CalcHealth, {});
  CheckNonNegative(*this, "window_s", config_.window_s, "s");
  est_ = DeclareState<Estimate>("estimate", InitialEstimate());
}

Eigen::Matrix3d MahonyFilter::Propagate(const Eigen::Matrix3d& r, const Eigen::Vector3d& phi) {
  const double angle = phi.norm();
  const Eigen::Matrix3d step = angle > 0.0 ? Eigen::AngleAxisd(angle, phi / angle).toRotationMatrix() : Eigen::Matrix3d::Identity();
  // Re-orthonormalize (round-off only): the nearest rotation through the quaternion.
  return Eigen::Quaterniond(r * step).normalized().toRotationMatrix();
}

Eigen::Matrix3d MahonyFilter::AttitudeFromAccel(const Eigen::Vector3d& f) {
  // R = Ry(pitch) Rx(roll) (yaw 0) with R' e_z = f / |f|:
  // f / |f| = (-sin p, sin r cos p, cos r cos p).
  const double roll = std::atan2(f.y(), f.z());
  const double pitch = std::atan2(-f.x(), std::hypot(f.y(), f.z()));
  return (Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) * Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX())).toRotationMatrix();
}

MahonyFilter::Estimate MahonyFilter::InitialEstimate() const {
  Estimate e;
  // The window starts full of the level reading g e_z: the aligned attitude is taken as right.
  const int n = std::max(1, static_cast<int>(std::lround(config_.window_s / config_.period_s)));
  e.window.assign(n, Eigen::Vector3d(0.0, 0.0, config_.gravity));
  e.window_sum = Eigen::Vector3d(0.0, 0.0, config_.gravity * n);
  e.window_velocity.assign(n, Eigen::Vector3d::Zero());
  return e;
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
  const int n = static_cast<int>(e.window.size());
  const Eigen::Vector3d& vin = ctx.input(velocity_in_).v.segment<3>(3);
  const Eigen::Vector3d v = vin.allFinite() ? vin : e.window_velocity[(e.window_next + n - 1) % n];
  if (!e.initialized) {
    // Coarse alignment: f_k rotated into the frame of the first sample by the integrated gyro,
    // summed; less the velocity aid's change over the window (rotated into that frame).
    if (std::abs(norm - config_.gravity) <= config_.accel_gate * config_.gravity) {
      if (e.aligned_samples == 0) {
        e.align_velocity[0] = v;
        e.align_first_s = e.align_time_s;
      }
      e.align_velocity[1] = v;
      e.align_last_s = e.align_time_s;
      e.aligned_force += e.relative * s.specific_force;
      ++e.aligned_samples;
    }
    e.relative = Propagate(e.relative, s.angular_rate * T);
    e.align_time_s += T;
    e.initialized = e.aligned_samples > 0 && e.align_time_s >= config_.align_window_s - 0.5 * T;
    // Level (the prior) during the window, the mean's roll and pitch at its end.
    e.rotation = e.relative;
    if (e.initialized) {
      // n times the mean acceleration (v_last - v_first) / (t_last - t_first), in the first frame.
      const double span = e.align_last_s - e.align_first_s;
      const Eigen::Vector3d accel_sum =
          span > 0.0 ? Eigen::Vector3d((e.align_velocity[1] - e.align_velocity[0]) * (e.aligned_samples / span)) : Eigen::Vector3d::Zero();
      // R0 solves R0 s = accel_sum + n g e_z: the fixed point of R0 = roll, pitch of s - R0' accel_sum
      // (a contraction by about |mean a| / g).
      Eigen::Matrix3d r0 = AttitudeFromAccel(e.aligned_force);
      for (int i = 0; i < 30 && accel_sum.squaredNorm() > 0.0; ++i) {
        const Eigen::Matrix3d next = AttitudeFromAccel(e.aligned_force - r0.transpose() * accel_sum);
        const bool converged = (next - r0).norm() < 1e-14;
        r0 = next;
        if (converged) break;
      }
      e.rotation = r0 * e.relative;
      for (Eigen::Vector3d& x : e.window_velocity) x = v;  // the window starts at the current velocity
    }
    return;
  }
  // The window's mean of R^_j f_j (world), O(1) per sample; re-summed at each wrap (round-off),
  // less the mean acceleration (v_k - v_(k-N)) / (N T) of the velocity aid.
  const Eigen::Vector3d fw = e.rotation * s.specific_force;
  const Eigen::Vector3d dv = v - e.window_velocity[e.window_next];
  e.window_sum += fw - e.window[e.window_next];
  e.window[e.window_next] = fw;
  e.window_velocity[e.window_next] = v;
  if (++e.window_next == n) {
    e.window_next = 0;
    e.window_sum.setZero();
    for (const Eigen::Vector3d& x : e.window) e.window_sum += x;
  }
  const Eigen::Vector3d mean = (e.window_sum - dv / T) / static_cast<double>(n);
  Eigen::Vector3d err = Eigen::Vector3d::Zero();
  if (std::abs(mean.norm() - config_.gravity) <= config_.accel_gate * config_.gravity) {
    err = e.rotation.transpose() * (mean.normalized().cross(Eigen::Vector3d::UnitZ()));  // R^' (m / |m| x e_z)
  }
  const Eigen::Vector3d w = s.angular_rate - e.bias + config_.kp * err;
  e.bias -= config_.ki * err * T;
  e.rotation = Propagate(e.rotation, w * T);
}

void MahonyFilter::CalcImu(const Context& ctx, ImuSample* out) const {
  const ImuSample& s = ctx.input(in_);
  const Estimate& e = ctx.state(est_);
  out->specific_force = s.specific_force;
  out->angular_rate = s.angular_rate - e.bias;
  out->rotation = e.rotation;
}

void MahonyFilter::CalcHealth(const Context& ctx, EstimatorHealth* out) const {
  const Estimate& e = ctx.state(est_);
  out->valid = e.valid;
  out->bad_samples = e.bad_samples;
  out->singular = 0;
}

}  // namespace braver
