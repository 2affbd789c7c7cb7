#include "systems/estimators/com_torque_estimator.h"

#include <cmath>
#include <numbers>

#include "systems/estimators/estimator_checks.h"
#include "systems/primitives/parameter_checks.h"

namespace braver {

ComTorqueEstimator::ComTorqueEstimator(std::string name, const ComTorqueEstimatorConfig& config)
    : System(std::move(name)), config_(config) {
  CheckPositive(*this, "cutoff_hz", config_.cutoff_hz, "Hz");
  CheckPeriod(*this, config_.period_s, true);
  DeclarePeriod(config_.period_s);
  gamma_ = std::exp(-2.0 * std::numbers::pi * config_.cutoff_hz * config_.period_s);
  model_ = DeclareInput<ModelView>("model");
  forces_ = DeclareInput<Vector6>("forces", "N");
  omega_ = DeclareInput<Eigen::Vector3d>("omega", "rad/s");
  omega_dot_ = DeclareInput<Eigen::Vector3d>("omega_dot", "rad/s^2");
  const std::vector<int> all = AllInputs(*this);
  tau_ext_ = DeclareOutput<Eigen::Vector3d>("tau_ext", "N m", &ComTorqueEstimator::CalcTauExt, all);
  health_ = DeclareOutput<EstimatorHealth>("health", "", &ComTorqueEstimator::CalcHealth, all);
  memory_ = DeclareState<Memory>("memory", Memory{});
  cache_ = DeclareScratch<StepCache<Memory>>("step", [] { return StepCache<Memory>{}; });
}

void ComTorqueEstimator::Initialize(Context& ctx) const {
  ctx.mutable_state(memory_) = Memory{};
  ctx.scratch(cache_).valid = false;
}

const ComTorqueEstimator::Memory& ComTorqueEstimator::Current(const Context& ctx) const {
  return ctx.scratch(cache_).Get(ctx.time(), [&](Memory* next) { Step(ctx, next); });
}

void ComTorqueEstimator::Update(Context& ctx) const {
  ctx.mutable_state(memory_) = Current(ctx);
  ctx.scratch(cache_).valid = false;
}

void ComTorqueEstimator::Step(const Context& ctx, Memory* next) const {
  const Memory& mem = ctx.state(memory_);
  *next = mem;
  const RobotModel* m = ctx.input(model_).model;
  const Vector6& forces = ctx.input(forces_);
  const Eigen::Vector3d& omega = ctx.input(omega_);
  const Eigen::Vector3d& omega_dot = ctx.input(omega_dot_);
  if (!ModelIsFinite(m) || !forces.allFinite() || !omega.allFinite() || !omega_dot.allFinite()) {
    next->have_prev = false;
    next->health.valid = false;
    ++next->health.bad_samples;
    return;
  }
  const Eigen::Matrix3d& inertia = m->centroidal_inertia();
  const Eigen::Vector3d& c = m->com_position();
  // d/dt of the centroidal angular momentum.
  Eigen::Vector3d l_dot = inertia * omega_dot;
  bool valid = true;
  if (config_.leg_motion_correction) {
    const Eigen::Vector3d l_rel = m->centroidal_momentum().head<3>() - inertia * m->v().head<3>();
    if (mem.have_prev) {
      l_dot += (inertia - mem.inertia_prev) * omega / config_.period_s +
               (l_rel - mem.l_rel_prev) / config_.period_s;
    } else {
      l_dot += omega.cross(inertia * omega);
      valid = false;
    }
    next->inertia_prev = inertia;
    next->l_rel_prev = l_rel;
    next->have_prev = true;
  } else {
    l_dot += omega.cross(inertia * omega);
  }
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  const int feet = std::min(m->num_feet(), 2);
  for (int i = 0; i < feet; ++i) {
    const Eigen::Vector3d p = m->foot_position(i) - Eigen::Vector3d(0.0, 0.0, m->urdf().feet()[i].radius);
    moment += (p - c).cross(forces.segment<3>(3 * i));
  }
  const Eigen::Vector3d x = l_dot - moment;
  next->y = mem.filter_started ? Eigen::Vector3d(gamma_ * mem.y + (1.0 - gamma_) * x) : x;
  next->filter_started = true;
  next->health.valid = valid;
}

void ComTorqueEstimator::CalcTauExt(const Context& ctx, Eigen::Vector3d* out) const {
  *out = Current(ctx).y;
}

void ComTorqueEstimator::CalcHealth(const Context& ctx, EstimatorHealth* out) const {
  *out = Current(ctx).health;
}

}  // namespace braver
