#include "systems/estimators/base_state_estimator.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Cholesky>
#include <Eigen/Geometry>

#include "systems/estimators/estimator_checks.h"
#include "systems/primitives/parameter_checks.h"

namespace braver {

namespace {
constexpr int kMeas = 14;  // per foot: 3 relative position, 3 velocity, 1 height
}

BaseStateEstimator::BaseStateEstimator(std::string name, const RobotModel& prototype,
                                       const BaseStateEstimatorConfig& config)
    : System(std::move(name)), prototype_(prototype), config_(config) {
  if (prototype.nv() != 12 || prototype.num_feet() != 2)
    throw InputError(this->name() + ": needs a biped model with nv = 12 and 2 feet; the model has nv = " +
                     std::to_string(prototype.nv()) + " and " + std::to_string(prototype.num_feet()) + " feet");
  const BaseStateEstimatorConfig& c = config_;
  CheckPeriod(*this, c.period_s, true);
  CheckPositive(*this, "gravity", c.gravity, "m/s^2");
  CheckPositive(*this, "accel_noise", c.accel_noise, "m/s^2");
  CheckPositive(*this, "foot_drift", c.foot_drift, "m/sqrt(s)");
  CheckPositive(*this, "kinematic_position_noise", c.kinematic_position_noise, "m");
  CheckPositive(*this, "kinematic_velocity_noise", c.kinematic_velocity_noise, "m/s");
  CheckPositive(*this, "foot_height_noise", c.foot_height_noise, "m");
  if (!(c.untrusted_scale >= 1.0) || !std::isfinite(c.untrusted_scale))
    ThrowParameterError(*this, "untrusted_scale", "be a finite number >= 1", FormatValue(c.untrusted_scale));
  if (!(c.trust_window >= 0.0 && c.trust_window <= 0.5))
    ThrowParameterError(*this, "trust_window", "be in [0, 0.5] (fraction of the stance phase)",
                        FormatValue(c.trust_window));
  CheckFinite(*this, "initial_xy", Eigen::VectorXd(c.initial_xy), "m");
  for (int i = 0; i < 2; ++i) foot_radius_[i] = prototype.urdf().feet()[i].radius;
  DeclarePeriod(c.period_s);
  imu_ = DeclareInput<ImuReading>("imu");
  joints_ = DeclareInput<JointReading>("joints");
  gait_ = DeclareInput<GaitState>("gait");
  const std::vector<int> all = AllInputs(*this);
  state_ = DeclareOutput<RobotState>("state", "", &BaseStateEstimator::CalcState, all);
  trust_ = DeclareOutput<Eigen::Vector2d>("trust", "", &BaseStateEstimator::CalcTrust, all);
  health_ = DeclareOutput<EstimatorHealth>("health", "", &BaseStateEstimator::CalcHealth, all);
  memory_ = DeclareState<Memory>("memory", Memory{});
  scratch_ = DeclareScratch<Scratch>("model", [this] {
    return Scratch{RobotModel(prototype_.urdf()), Eigen::VectorXd::Zero(13), Eigen::VectorXd::Zero(12),
                   Memory{}};
  });
}

void BaseStateEstimator::Initialize(Context& ctx) const {
  ctx.mutable_state(memory_) = Memory{};
  ctx.scratch(scratch_).valid = false;
}

const BaseStateEstimator::Memory& BaseStateEstimator::Current(const Context& ctx) const {
  Scratch& s = ctx.scratch(scratch_);
  if (!s.valid || s.time != ctx.time()) {
    Step(ctx, &s.next);
    s.time = ctx.time();
    s.valid = true;
  }
  return s.next;
}

void BaseStateEstimator::Update(Context& ctx) const {
  ctx.mutable_state(memory_) = Current(ctx);
  ctx.scratch(scratch_).valid = false;
}

void BaseStateEstimator::Step(const Context& ctx, Memory* next) const {
  const Memory& mem = ctx.state(memory_);
  *next = mem;
  const ImuReading& imu = ctx.input(imu_);
  const JointReading& joints = ctx.input(joints_);
  const GaitState& gait = ctx.input(gait_);
  if (!ImuIsFinite(imu) || !JointsAreFinite(joints)) {
    next->health.valid = false;
    ++next->health.bad_samples;
    return;
  }
  const BaseStateEstimatorConfig& c = config_;
  const double dt = c.period_s;
  Eigen::Quaterniond quat(imu.rotation);
  quat.normalize();
  if (quat.w() < 0.0) quat.coeffs() = -quat.coeffs();
  const Eigen::Matrix3d rot = quat.toRotationMatrix();
  const Eigen::Vector3d omega = rot * imu.angular_rate;

  // Leg kinematics relative to the torso origin, in world axes.
  Scratch& s = ctx.scratch(scratch_);
  s.q.setZero();
  s.q[3] = quat.w();
  s.q[4] = quat.x();
  s.q[5] = quat.y();
  s.q[6] = quat.z();
  s.q.tail<6>() = joints.q;
  s.v.setZero();
  s.v.head<3>() = omega;
  s.v.tail<6>() = joints.qd;
  s.model.Update(s.q, s.v);
  const Vector12 v12 = s.v;
  Eigen::Vector3d rel[2], vrel[2];
  double trust[2];
  for (int i = 0; i < 2; ++i) {
    rel[i] = s.model.foot_position(i);
    const Eigen::Matrix<double, 3, 12> jac = s.model.foot_jacobian(i);
    vrel[i] = jac * v12;
    trust[i] = ContactTrust(gait, i, c.trust_window);
  }
  next->trust = Eigen::Vector2d(trust[0], trust[1]);

  if (!mem.started) {
    const double z = std::max(foot_radius_[0] - rel[0].z(), foot_radius_[1] - rel[1].z());
    next->x.setZero();
    next->x.head<3>() = Eigen::Vector3d(c.initial_xy.x(), c.initial_xy.y(), z);
    for (int i = 0; i < 2; ++i) next->x.segment<3>(6 + 3 * i) = next->x.head<3>() + rel[i];
    next->p.setZero();
    next->p.diagonal().head<3>().setConstant(1e-6);
    next->p.diagonal().segment<3>(3).setConstant(1e-4);
    next->p.diagonal().tail<6>().setConstant(1e-6);
    next->started = true;
  } else {
    // Predict with the IMU acceleration.
    const Eigen::Vector3d a = rot * imu.specific_force + Eigen::Vector3d(0.0, 0.0, -c.gravity);
    Vector12 x = mem.x;
    x.head<3>() += mem.x.segment<3>(3) * dt + 0.5 * dt * dt * a;
    x.segment<3>(3) += a * dt;
    Matrix12 f = Matrix12::Identity();
    f.block<3, 3>(0, 3) = dt * Eigen::Matrix3d::Identity();
    Matrix12 q = Matrix12::Zero();
    const double sa2 = c.accel_noise * c.accel_noise;
    const double dt2 = dt * dt;
    for (int k = 0; k < 3; ++k) {
      q(k, k) = sa2 * dt2 * dt2 / 4.0;
      q(k, 3 + k) = q(3 + k, k) = sa2 * dt2 * dt / 2.0;
      q(3 + k, 3 + k) = sa2 * dt2;
    }
    double scale[2];
    for (int i = 0; i < 2; ++i) {
      scale[i] = 1.0 + (1.0 - trust[i]) * (c.untrusted_scale - 1.0);
      for (int k = 0; k < 3; ++k) q(6 + 3 * i + k, 6 + 3 * i + k) = c.foot_drift * c.foot_drift * dt * scale[i];
    }
    Matrix12 p = f * mem.p * f.transpose() + q;

    // Correct with the legs.
    Eigen::Matrix<double, kMeas, 12> h = Eigen::Matrix<double, kMeas, 12>::Zero();
    Eigen::Matrix<double, kMeas, 1> z, r;
    for (int i = 0; i < 2; ++i) {
      const int o = 7 * i;
      const int foot = 6 + 3 * i;
      h.block<3, 3>(o, 0) = -Eigen::Matrix3d::Identity();
      h.block<3, 3>(o, foot) = Eigen::Matrix3d::Identity();
      z.segment<3>(o) = rel[i];
      r.segment<3>(o).setConstant(c.kinematic_position_noise * c.kinematic_position_noise * std::sqrt(scale[i]));
      h.block<3, 3>(o + 3, 3) = Eigen::Matrix3d::Identity();
      z.segment<3>(o + 3) = -vrel[i];
      r.segment<3>(o + 3).setConstant(c.kinematic_velocity_noise * c.kinematic_velocity_noise * scale[i]);
      h(o + 6, foot + 2) = 1.0;
      z[o + 6] = foot_radius_[i];
      r[o + 6] = c.foot_height_noise * c.foot_height_noise * scale[i];
    }
    Eigen::Matrix<double, kMeas, kMeas> sm = h * p * h.transpose();
    sm.diagonal() += r;
    const Eigen::Matrix<double, 12, kMeas> k = sm.llt().solve(h * p).transpose();
    x += k * (z - h * x);
    const Matrix12 ikh = Matrix12::Identity() - k * h;
    p = ikh * p * ikh.transpose() + k * r.asDiagonal() * k.transpose();
    next->x = x;
    next->p = 0.5 * (p + p.transpose());
  }
  next->out.q.head<3>() = next->x.head<3>();
  next->out.q[3] = quat.w();
  next->out.q[4] = quat.x();
  next->out.q[5] = quat.y();
  next->out.q[6] = quat.z();
  next->out.q.tail<6>() = joints.q;
  next->out.v.head<3>() = omega;
  next->out.v.segment<3>(3) = next->x.segment<3>(3);
  next->out.v.tail<6>() = joints.qd;
  next->health.valid = true;
}

void BaseStateEstimator::CalcState(const Context& ctx, RobotState* out) const {
  *out = Current(ctx).out;
}

void BaseStateEstimator::CalcTrust(const Context& ctx, Eigen::Vector2d* out) const {
  *out = Current(ctx).trust;
}

void BaseStateEstimator::CalcHealth(const Context& ctx, EstimatorHealth* out) const {
  *out = Current(ctx).health;
}

}  // namespace braver
