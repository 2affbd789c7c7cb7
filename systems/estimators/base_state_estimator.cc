#include "systems/estimators/base_state_estimator.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Cholesky>
#include <Eigen/Geometry>

#include "systems/estimators/estimator_checks.h"
#include "systems/primitives/parameter_checks.h"

namespace braver {

namespace {

// The prototype's URDF, after checking that it is a biped the filter is written for.
const UrdfModel& BipedUrdf(const std::string& block, const RobotModel& prototype) {
  if (prototype.nv() != 12 || prototype.num_feet() != 2)
    throw InputError(block + ": needs a biped model with nv = 12 and 2 feet; the model has nv = " +
                     std::to_string(prototype.nv()) + " and " + std::to_string(prototype.num_feet()) + " feet");
  return prototype.urdf();
}

}  // namespace

BaseStateEstimator::BaseStateEstimator(std::string name, const RobotModel& prototype,
                                       const BaseStateEstimatorConfig& config)
    : System(std::move(name)), config_(config), kinematics_(BipedUrdf(this->name(), prototype)) {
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
  cache_ = DeclareScratch<StepCache<Memory>>("step", [] { return StepCache<Memory>{}; });
}

void BaseStateEstimator::Initialize(Context& ctx) const {
  ctx.mutable_state(memory_) = Memory{};
  ctx.scratch(cache_).valid = false;
}

const BaseStateEstimator::Memory& BaseStateEstimator::Current(const Context& ctx) const {
  return ctx.scratch(cache_).Get(ctx.time(), [&](Memory* next) { Step(ctx, next); });
}

void BaseStateEstimator::Update(Context& ctx) const {
  ctx.mutable_state(memory_) = Current(ctx);
  ctx.scratch(cache_).valid = false;
}

template <int M>
void BaseStateEstimator::CorrectAxis(int axis, const Eigen::Vector3d rel[2], const Eigen::Vector3d vrel[2],
                                     const double scale[2], Eigen::Vector4d* y, Eigen::Matrix4d* p) const {
  // Rows per foot i: s_i - p = rel_i, v = -vrel_i, and on the z axis s_i = foot radius.
  const BaseStateEstimatorConfig& c = config_;
  Eigen::Matrix<double, M, 4> h = Eigen::Matrix<double, M, 4>::Zero();
  Eigen::Matrix<double, M, 1> z, r;
  constexpr int rows = M / 2;
  for (int i = 0; i < 2; ++i) {
    const int o = rows * i;
    h(o, 0) = -1.0;
    h(o, 2 + i) = 1.0;
    z[o] = rel[i][axis];
    r[o] = c.kinematic_position_noise * c.kinematic_position_noise * std::sqrt(scale[i]);
    h(o + 1, 1) = 1.0;
    z[o + 1] = -vrel[i][axis];
    r[o + 1] = c.kinematic_velocity_noise * c.kinematic_velocity_noise * scale[i];
    if constexpr (rows == 3) {
      h(o + 2, 2 + i) = 1.0;
      z[o + 2] = foot_radius_[i];
      r[o + 2] = c.foot_height_noise * c.foot_height_noise * scale[i];
    }
  }
  const Eigen::Matrix<double, M, 4> hp = h * *p;
  Eigen::Matrix<double, M, M> s = hp * h.transpose();
  s.diagonal() += r;
  // K = P H' S^-1 (S = L L'), solved one column of H P at a time (small unrolled solves).
  const Eigen::LLT<Eigen::Matrix<double, M, M>> llt(s);
  Eigen::Matrix<double, 4, M> k;
  for (int j = 0; j < 4; ++j) k.row(j) = llt.solve(hp.col(j)).transpose();
  *y += k * (z - h * *y);
  // Joseph form.
  const Eigen::Matrix4d ikh = Eigen::Matrix4d::Identity() - k * h;
  const Eigen::Matrix4d pn = ikh * *p * ikh.transpose() + k * r.asDiagonal() * k.transpose();
  *p = 0.5 * (pn + pn.transpose());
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
  LegKinematics::Feet feet;
  kinematics_.Compute(rot, joints.q, &feet);
  Eigen::Vector3d rel[2], vrel[2];
  double trust[2];
  for (int i = 0; i < 2; ++i) {
    rel[i] = feet.r[i];
    vrel[i] = omega.cross(rel[i]) + feet.jacobian[i] * joints.qd;
    trust[i] = ContactTrust(gait, i, c.trust_window);
  }
  next->trust = Eigen::Vector2d(trust[0], trust[1]);

  if (!mem.started) {
    const double z = std::max(foot_radius_[0] - rel[0].z(), foot_radius_[1] - rel[1].z());
    next->x.setZero();
    next->x.head<3>() = Eigen::Vector3d(c.initial_xy.x(), c.initial_xy.y(), z);
    for (int i = 0; i < 2; ++i) next->x.segment<3>(6 + 3 * i) = next->x.head<3>() + rel[i];
    for (Eigen::Matrix4d& p : next->p) p = Eigen::Vector4d(1e-6, 1e-4, 1e-6, 1e-6).asDiagonal();
    next->started = true;
  } else {
    const Eigen::Vector3d a = rot * imu.specific_force + Eigen::Vector3d(0.0, 0.0, -c.gravity);
    double scale[2];
    for (int i = 0; i < 2; ++i) scale[i] = 1.0 + (1.0 - trust[i]) * (c.untrusted_scale - 1.0);
    const Eigen::Vector3d p_step = mem.x.segment<3>(3) * dt + 0.5 * dt * dt * a;
    const double sa2 = c.accel_noise * c.accel_noise;
    const double dt2 = dt * dt;
    for (int axis = 0; axis < 3; ++axis) {
      // This axis's state y = (p, v, s_0, s_1) and its covariance.
      Eigen::Vector4d y(mem.x[axis] + p_step[axis], mem.x[3 + axis] + a[axis] * dt, mem.x[6 + axis], mem.x[9 + axis]);
      Eigen::Matrix4d p = mem.p[axis];
      // Predict: P = F P F' + Q with F = [1 dt; 0 1] on (p, v): row 0 gets dt row 1, then column 0
      // dt column 1.
      p.row(0) += dt * p.row(1);
      p.col(0) += dt * p.col(1);
      p(0, 0) += sa2 * dt2 * dt2 / 4.0;
      p(0, 1) += sa2 * dt2 * dt / 2.0;
      p(1, 0) += sa2 * dt2 * dt / 2.0;
      p(1, 1) += sa2 * dt2;
      for (int i = 0; i < 2; ++i) p(2 + i, 2 + i) += c.foot_drift * c.foot_drift * dt * scale[i];
      if (axis < 2) {
        CorrectAxis<4>(axis, rel, vrel, scale, &y, &p);
      } else {
        CorrectAxis<6>(axis, rel, vrel, scale, &y, &p);
      }
      for (int k = 0; k < 4; ++k) next->x[3 * k + axis] = y[k];
      next->p[axis] = p;
    }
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
