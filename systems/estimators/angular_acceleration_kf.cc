#include "systems/estimators/angular_acceleration_kf.h"

#include <Eigen/Cholesky>

#include "systems/estimators/estimator_checks.h"
#include "systems/primitives/parameter_checks.h"

namespace braver {

AngularAccelerationKf::AngularAccelerationKf(std::string name, const AngularAccelerationKfConfig& c)
    : System(std::move(name)), config_(c) {
  CheckPeriod(*this, c.period_s, true);
  CheckPositive(*this, "max_angular_jerk", c.max_angular_jerk, "rad/s^3");
  CheckPositive(*this, "attitude_noise", c.attitude_noise, "rad");
  CheckPositive(*this, "gyro_noise", c.gyro_noise, "rad/s");
  CheckNonNegative(*this, "phi_process_noise", c.phi_process_noise, "rad");
  CheckNonNegative(*this, "omega_process_noise", c.omega_process_noise, "rad/s");
  CheckNonNegative(*this, "omega_dot_process_noise", c.omega_dot_process_noise, "rad/s^2");
  CheckPositive(*this, "initial_omega_dot_stddev", c.initial_omega_dot_stddev, "rad/s^2");
  DeclarePeriod(c.period_s);
  const double dt = c.period_s;
  const Eigen::Matrix3d i3 = Eigen::Matrix3d::Identity();
  f_.setIdentity();
  f_.block<3, 3>(0, 3) = dt * i3;
  f_.block<3, 3>(0, 6) = 0.5 * dt * dt * i3;
  f_.block<3, 3>(3, 6) = dt * i3;
  h_.setZero();
  h_.block<3, 3>(0, 0) = i3;
  h_.block<3, 3>(3, 3) = i3;
  const double jerk = dt * c.max_angular_jerk;
  q_.setZero();
  q_.block<3, 3>(0, 0) = c.phi_process_noise * c.phi_process_noise * i3;
  q_.block<3, 3>(3, 3) = c.omega_process_noise * c.omega_process_noise * i3;
  q_.block<3, 3>(6, 6) = (jerk * jerk + c.omega_dot_process_noise * c.omega_dot_process_noise) * i3;
  r_.setZero();
  r_.block<3, 3>(0, 0) = c.attitude_noise * c.attitude_noise * i3;
  r_.block<3, 3>(3, 3) = c.gyro_noise * c.gyro_noise * i3;
  p0_.setZero();
  p0_.block<3, 3>(0, 0) = r_.block<3, 3>(0, 0);
  p0_.block<3, 3>(3, 3) = r_.block<3, 3>(3, 3);
  p0_.block<3, 3>(6, 6) = c.initial_omega_dot_stddev * c.initial_omega_dot_stddev * i3;

  imu_ = DeclareInput<ImuReading>("imu");
  omega_dot_ = DeclareOutput<Eigen::Vector3d>("omega_dot", "rad/s^2", &AngularAccelerationKf::CalcOmegaDot,
                                              {imu_.index});
  omega_ = DeclareOutput<Eigen::Vector3d>("omega", "rad/s", &AngularAccelerationKf::CalcOmega, {imu_.index});
  health_ = DeclareOutput<EstimatorHealth>("health", "", &AngularAccelerationKf::CalcHealth, {imu_.index});
  memory_ = DeclareState<Memory>("memory", Memory{});
  cache_ = DeclareScratch<StepCache<Memory>>("step", [] { return StepCache<Memory>{}; });
}

void AngularAccelerationKf::Initialize(Context& ctx) const {
  ctx.mutable_state(memory_) = Memory{};
  ctx.scratch(cache_).valid = false;
}

const AngularAccelerationKf::Memory& AngularAccelerationKf::Current(const Context& ctx) const {
  return ctx.scratch(cache_).Get(ctx.time(), [&](Memory* next) { Step(ctx, next); });
}

void AngularAccelerationKf::Update(Context& ctx) const {
  ctx.mutable_state(memory_) = Current(ctx);
  ctx.scratch(cache_).valid = false;
}

void AngularAccelerationKf::Step(const Context& ctx, Memory* next) const {
  const Memory& mem = ctx.state(memory_);
  *next = mem;
  const ImuReading& imu = ctx.input(imu_);
  if (!ImuIsFinite(imu)) {
    next->have_attitude = false;
    next->health.valid = false;
    ++next->health.bad_samples;
    return;
  }
  const Eigen::Vector3d omega_meas = imu.rotation * imu.angular_rate;
  if (!mem.started) {
    next->x.setZero();
    next->x.segment<3>(3) = omega_meas;
    next->p = p0_;
    next->r_prev = imu.rotation;
    next->started = next->have_attitude = true;
    next->health.valid = false;
    return;
  }
  // Predict (eq. 11 with B U folded into Q, eqs. 15-16).
  const Vector9 x_pred = f_ * mem.x;
  const Matrix9 p_pred = f_ * mem.p * f_.transpose() + q_;
  // Measurement: phi relative to the previous measured attitude, and omega.
  Eigen::Matrix<double, 6, 1> z;
  Eigen::Matrix<double, 6, 6> r = r_;
  if (mem.have_attitude) {
    z.head<3>() = RotationVector(imu.rotation * mem.r_prev.transpose());
  } else {
    z.head<3>() = x_pred.head<3>();                     // no attitude difference across a gap:
    r.block<3, 3>(0, 0) *= 1e12;                        // update with the gyro only
  }
  z.tail<3>() = omega_meas;
  const Eigen::Matrix<double, 6, 6> s = h_ * p_pred * h_.transpose() + r;
  const Eigen::Matrix<double, 9, 6> k = (s.llt().solve(h_ * p_pred)).transpose();
  next->x = x_pred + k * (z - h_ * x_pred);
  const Matrix9 ikh = Matrix9::Identity() - k * h_;
  next->p = ikh * p_pred * ikh.transpose() + k * r * k.transpose();
  // Re-base phi on the attitude just measured.
  next->x.head<3>() -= z.head<3>();
  if (!mem.have_attitude) {
    next->x.head<3>().setZero();
    next->p.topRows<3>().setZero();
    next->p.leftCols<3>().setZero();
    next->p.block<3, 3>(0, 0) = r_.block<3, 3>(0, 0);
  }
  next->r_prev = imu.rotation;
  next->have_attitude = true;
  next->health.valid = true;
}

void AngularAccelerationKf::CalcOmegaDot(const Context& ctx, Eigen::Vector3d* out) const {
  *out = Current(ctx).x.tail<3>();
}

void AngularAccelerationKf::CalcOmega(const Context& ctx, Eigen::Vector3d* out) const {
  *out = Current(ctx).x.segment<3>(3);
}

void AngularAccelerationKf::CalcHealth(const Context& ctx, EstimatorHealth* out) const {
  *out = Current(ctx).health;
}

}  // namespace braver
