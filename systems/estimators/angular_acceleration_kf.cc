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
  f1_ << 1.0, dt, 0.5 * dt * dt,  //
      0.0, 1.0, dt,                //
      0.0, 0.0, 1.0;
  h1_ << 1.0, 0.0, 0.0,  //
      0.0, 1.0, 0.0;
  const double jerk = dt * c.max_angular_jerk;
  q1_ = Eigen::Vector3d(c.phi_process_noise * c.phi_process_noise, c.omega_process_noise * c.omega_process_noise,
                        jerk * jerk + c.omega_dot_process_noise * c.omega_dot_process_noise)
            .asDiagonal();
  r1_ = Eigen::Vector2d(c.attitude_noise * c.attitude_noise, c.gyro_noise * c.gyro_noise).asDiagonal();
  p01_ = Eigen::Vector3d(c.attitude_noise * c.attitude_noise, c.gyro_noise * c.gyro_noise,
                         c.initial_omega_dot_stddev * c.initial_omega_dot_stddev)
             .asDiagonal();
  // The 9-state matrices: each entry of the per-axis one times I (state index 3 component + axis).
  auto kron = [](const auto& small, auto* big) {
    big->setZero();
    for (int i = 0; i < small.rows(); ++i)
      for (int j = 0; j < small.cols(); ++j) big->template block<3, 3>(3 * i, 3 * j).diagonal().setConstant(small(i, j));
  };
  kron(f1_, &f_);
  kron(h1_, &h_);
  kron(q1_, &q_);
  kron(r1_, &r_);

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
    next->p = p01_;
    next->r_prev = imu.rotation;
    next->started = next->have_attitude = true;
    next->health.valid = false;
    return;
  }
  // Per axis a, on y_a = (phi_a, omega_a, omega_dot_a): x viewed as the 3 x 3 matrix X with
  // X(a, component) = x[3 component + a], so that the rows of X are the axes' states.
  using Matrix3 = Eigen::Matrix3d;
  const Eigen::Map<const Matrix3> x_prev(mem.x.data());
  // Predict (eq. 11 with B U folded into Q, eqs. 15-16): y = F1 y, P = F1 P F1' + Q1.
  const Matrix3 x_pred = x_prev * f1_.transpose();
  const Matrix3 p_pred = f1_ * mem.p * f1_.transpose() + q1_;
  // Measurement: phi relative to the previous measured attitude, and omega (columns of Z).
  Eigen::Matrix<double, 3, 2> z;
  Eigen::Matrix2d r = r1_;
  if (mem.have_attitude) {
    z.col(0) = RotationVector(imu.rotation * mem.r_prev.transpose());
  } else {
    z.col(0) = x_pred.col(0);  // no attitude difference across a gap:
    r(0, 0) *= 1e12;           // update with the gyro only
  }
  z.col(1) = omega_meas;
  const Eigen::Matrix2d s = h1_ * p_pred * h1_.transpose() + r;
  // K = P H1' S^-1, one column of H1 P at a time (small unrolled solves).
  const Eigen::Matrix<double, 2, 3> hp = h1_ * p_pred;
  const Eigen::LLT<Eigen::Matrix2d> llt(s);
  Eigen::Matrix<double, 3, 2> k;
  for (int j = 0; j < 3; ++j) k.row(j) = llt.solve(hp.col(j)).transpose();
  Eigen::Map<Matrix3> x_next(next->x.data());
  x_next = x_pred + (z - x_pred * h1_.transpose()) * k.transpose();
  const Matrix3 ikh = Matrix3::Identity() - k * h1_;
  next->p = ikh * p_pred * ikh.transpose() + k * r * k.transpose();
  // Re-base phi on the attitude just measured.
  x_next.col(0) -= z.col(0);
  if (!mem.have_attitude) {
    x_next.col(0).setZero();
    next->p.row(0).setZero();
    next->p.col(0).setZero();
    next->p(0, 0) = r1_(0, 0);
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
