#include "systems/estimators/com_force_estimator.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "systems/estimators/estimator_checks.h"
#include "systems/primitives/parameter_checks.h"

namespace braver {

ComForceEstimator::ComForceEstimator(std::string name, const ComForceEstimatorConfig& config)
    : System(std::move(name)), config_(config) {
  CheckPositive(*this, "cutoff_hz", config_.cutoff_hz, "Hz");
  CheckPeriod(*this, config_.period_s, true);
  CheckPositive(*this, "gravity", config_.gravity, "m/s^2");
  DeclarePeriod(config_.period_s);
  gamma_ = std::exp(-2.0 * std::numbers::pi * config_.cutoff_hz * config_.period_s);
  imu_ = DeclareInput<ImuReading>("imu");
  forces_ = DeclareInput<Vector6>("forces", "N");
  model_ = DeclareInput<ModelView>("model");
  if (config_.leg_motion_correction) {
    omega_ = DeclareInput<Eigen::Vector3d>("omega", "rad/s");
    omega_dot_ = DeclareInput<Eigen::Vector3d>("omega_dot", "rad/s^2");
  }
  const std::vector<int> all = AllInputs(*this);
  f_ext_ = DeclareOutput<Eigen::Vector3d>("f_ext", "N", &ComForceEstimator::CalcFext, all);
  c_ddot_ = DeclareOutput<Eigen::Vector3d>("c_ddot", "m/s^2", &ComForceEstimator::CalcCddot, all);
  health_ = DeclareOutput<EstimatorHealth>("health", "", &ComForceEstimator::CalcHealth, all);
  memory_ = DeclareState<Memory>("memory", Memory{});
  cache_ = DeclareScratch<StepCache<Memory>>("step", [] { return StepCache<Memory>{}; });
}

InputPort<Eigen::Vector3d> ComForceEstimator::omega() const {
  if (!config_.leg_motion_correction) throw std::logic_error(name() + ": no omega input without leg_motion_correction");
  return omega_;
}

InputPort<Eigen::Vector3d> ComForceEstimator::omega_dot() const {
  if (!config_.leg_motion_correction)
    throw std::logic_error(name() + ": no omega_dot input without leg_motion_correction");
  return omega_dot_;
}

void ComForceEstimator::Initialize(Context& ctx) const {
  ctx.mutable_state(memory_) = Memory{};
  ctx.scratch(cache_).valid = false;
}

const ComForceEstimator::Memory& ComForceEstimator::Current(const Context& ctx) const {
  return ctx.scratch(cache_).Get(ctx.time(), [&](Memory* next) { Step(ctx, next); });
}

void ComForceEstimator::Update(Context& ctx) const {
  ctx.mutable_state(memory_) = Current(ctx);
  ctx.scratch(cache_).valid = false;
}

void ComForceEstimator::Step(const Context& ctx, Memory* next) const {
  const Memory& mem = ctx.state(memory_);
  *next = mem;
  const ImuReading& imu = ctx.input(imu_);
  const Vector6& forces = ctx.input(forces_);
  const RobotModel* m = ctx.input(model_).model;
  const bool correct = config_.leg_motion_correction;
  bool finite = ImuIsFinite(imu) && forces.allFinite() && ModelIsFinite(m);
  if (finite && correct) finite = ctx.input(omega_).allFinite() && ctx.input(omega_dot_).allFinite();
  if (!finite) {
    next->have_prev = false;
    next->health.valid = false;
    ++next->health.bad_samples;
    return;
  }
  const Eigen::Matrix3d& rot = imu.rotation;
  // c_ddot - a_G = R f (+ the CoM's acceleration relative to the torso origin).
  Eigen::Vector3d rel = rot * imu.specific_force;
  bool valid = true;
  if (correct) {
    const Eigen::Vector3d& omega = ctx.input(omega_);
    const Eigen::Vector3d& omega_dot = ctx.input(omega_dot_);
    const Eigen::Matrix3d& rm = m->torso_rotation();
    const Eigen::Vector3d r = m->com_position() - m->torso_position();
    const Eigen::Vector3d omega_m = m->v().head<3>();
    const Eigen::Vector3d v_o = m->v().segment<3>(3);
    const Eigen::Vector3d rb_dot = rm.transpose() * (m->com_velocity() - v_o - omega_m.cross(r));
    Eigen::Vector3d rb_ddot = Eigen::Vector3d::Zero();
    if (mem.have_prev) {
      rb_ddot = (rb_dot - mem.rb_dot_prev) / config_.period_s;
    } else {
      valid = false;
    }
    rel += omega_dot.cross(r) + omega.cross(omega.cross(r)) + 2.0 * omega.cross(rm * rb_dot) + rm * rb_ddot;
    next->rb_dot_prev = rb_dot;
    next->have_prev = true;
  }
  const Eigen::Vector3d a_g(0.0, 0.0, -config_.gravity);
  next->c_ddot = rel + a_g;
  const Eigen::Vector3d x = m->total_mass() * rel - forces.head<3>() - forces.tail<3>();
  next->y = mem.filter_started ? Eigen::Vector3d(gamma_ * mem.y + (1.0 - gamma_) * x) : x;
  next->filter_started = true;
  next->health.valid = valid;
}

void ComForceEstimator::CalcFext(const Context& ctx, Eigen::Vector3d* out) const {
  *out = Current(ctx).y;
}

void ComForceEstimator::CalcCddot(const Context& ctx, Eigen::Vector3d* out) const {
  *out = Current(ctx).c_ddot;
}

void ComForceEstimator::CalcHealth(const Context& ctx, EstimatorHealth* out) const {
  *out = Current(ctx).health;
}

}  // namespace braver
