#include "systems/estimators/interaction_force_estimator.h"

#include <cmath>
#include <numbers>

#include <Eigen/LU>
#include <Eigen/Eigenvalues>

#include "systems/estimators/estimator_checks.h"
#include "systems/primitives/parameter_checks.h"

namespace braver {

InteractionForceEstimator::InteractionForceEstimator(std::string name,
                                                     const InteractionForceEstimatorConfig& config)
    : System(std::move(name)), config_(config) {
  CheckPositive(*this, "cutoff_hz", config_.cutoff_hz, "Hz");
  CheckPeriod(*this, config_.period_s, true);
  CheckNonNegative(*this, "contact_threshold", config_.contact_threshold, "N");
  if (!(config_.max_condition > 1.0) || !std::isfinite(config_.max_condition))
    ThrowParameterError(*this, "max_condition", "be a finite number > 1", FormatValue(config_.max_condition));
  DeclarePeriod(config_.period_s);
  gamma_ = std::exp(-2.0 * std::numbers::pi * config_.cutoff_hz * config_.period_s);
  beta_ = (1.0 - gamma_) / (gamma_ * config_.period_s);
  model_ = DeclareInput<ModelView>("model");
  tau_ = DeclareInput<Vector6>("tau", "N m");
  gait_ = DeclareInput<GaitState>("gait");
  forces_ = DeclareOutput<Vector6>("forces", "N", &InteractionForceEstimator::CalcForces,
                                   {model_.index, gait_.index});
  tau_d_out_ = DeclareOutput<Vector6>("tau_d", "N m", &InteractionForceEstimator::CalcTauD, {model_.index});
  contact_ = DeclareOutput<Eigen::Vector2d>("contact", "", &InteractionForceEstimator::CalcContact,
                                           {model_.index, gait_.index});
  health_ = DeclareOutput<EstimatorHealth>("health", "", &InteractionForceEstimator::CalcHealth,
                                           {model_.index, gait_.index});
  memory_ = DeclareState<Memory>("memory", Memory{});
  cache_ = DeclareScratch<StepCache<Memory>>("step", [] { return StepCache<Memory>{}; });
}

void InteractionForceEstimator::Initialize(Context& ctx) const {
  ctx.mutable_state(memory_) = Memory{};
  ctx.scratch(cache_).valid = false;
}

const InteractionForceEstimator::Memory& InteractionForceEstimator::Current(const Context& ctx) const {
  return ctx.scratch(cache_).Get(ctx.time(), [&](Memory* next) { Step(ctx, next); });
}

void InteractionForceEstimator::Update(Context& ctx) const {
  Memory& mem = ctx.mutable_state(memory_);
  mem = Current(ctx);
  ctx.scratch(cache_).valid = false;
  // tau has no feedthrough: read it here, where it is final for this sample. It is the torque
  // applied over the coming interval, which the next sample's estimate needs.
  const Vector6& tau = ctx.input(tau_);
  if (tau.allFinite()) {
    mem.tau_prev = tau;
  } else if (mem.started) {
    mem.started = false;  // the next sample cannot be estimated: restart there
    ++mem.health.bad_samples;
  }
}

void InteractionForceEstimator::Step(const Context& ctx, Memory* next) const {
  const Memory& mem = ctx.state(memory_);
  *next = mem;
  const RobotModel* m = ctx.input(model_).model;
  const GaitState& gait = ctx.input(gait_);
  next->health.singular = 0;
  if (!ModelIsFinite(m)) {
    next->started = false;  // restart the differences at the next finite sample
    next->health.valid = false;
    ++next->health.bad_samples;
    return;
  }
  if (m->nv() != 12 || m->num_feet() != 2)
    throw InputError(name() + ": needs a biped model with nv = 12 and 2 feet");

  // Fixed-size copies of the model's dynamic-size quantities (no allocation).
  const Matrix6x12 mj = m->mass_matrix().bottomRows<6>();
  const Vector12 v = m->v();
  const Vector6 hj = m->bias_forces().tail<6>();
  const Vector6 rho = mj * v;
  const double dt = config_.period_s;

  if (!mem.started) {
    next->y = beta_ * rho - mem.tau_d;  // continue from the held estimate
    next->health.valid = false;
  } else {
    // C' v - g = M_dot v - h, averaged over [t_{k-1}, t_k] (trapezoid).
    const Vector6 cv_g = (mj - mem.mj_prev) * (0.5 * (v + mem.v_prev)) / dt - 0.5 * (hj + mem.hj_prev);
    const Vector6 u = beta_ * rho + mem.tau_prev + cv_g;
    next->y = gamma_ * mem.y + (1.0 - gamma_) * u;
    next->tau_d = beta_ * rho - next->y;
    next->health.valid = true;
    for (int leg = 0; leg < 2; ++leg) {
      const bool planned = gait.stance[leg];
      const bool always = config_.contact == ContactPolicy::kAllLegs;
      if (!planned && config_.contact == ContactPolicy::kPlanned) {
        next->forces.segment<3>(3 * leg).setZero();
        next->contact[leg] = 0.0;
        continue;
      }
      const Eigen::Matrix3d a = LegJacobianTranspose(*m, leg, config_.at_contact_point);  // S_leg,i J_i'
      // cond(A)^2 = lambda_max / lambda_min of A'A (eigenvalues in increasing order).
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
      eig.computeDirect(a.transpose() * a, Eigen::EigenvaluesOnly);
      const Eigen::Vector3d& l = eig.eigenvalues();
      if (!(l[0] > 0.0) || l[2] > config_.max_condition * config_.max_condition * l[0]) {
        if (planned) {
          next->health.singular |= 1 << leg;  // hold this stance leg's last force
          next->health.valid = false;
        } else {
          next->forces.segment<3>(3 * leg).setZero();  // a swing leg: no contact assumed
          next->contact[leg] = 0.0;
        }
        continue;
      }
      const Eigen::Vector3d f = a.partialPivLu().solve(next->tau_d.segment<3>(3 * leg));
      const bool loaded = f.z() > config_.contact_threshold;  // touched down early / lifts off late
      const bool in_contact = planned || always || loaded;
      next->forces.segment<3>(3 * leg) = in_contact ? f : Eigen::Vector3d::Zero();
      next->contact[leg] = in_contact ? 1.0 : 0.0;
    }
  }
  next->mj_prev = mj;
  next->v_prev = v;
  next->hj_prev = hj;
  next->started = true;  // tau_prev is set by Update
}

void InteractionForceEstimator::CalcForces(const Context& ctx, Vector6* out) const {
  *out = Current(ctx).forces;
}

void InteractionForceEstimator::CalcContact(const Context& ctx, Eigen::Vector2d* out) const {
  *out = Current(ctx).contact;
}

void InteractionForceEstimator::CalcTauD(const Context& ctx, Vector6* out) const {
  *out = Current(ctx).tau_d;
}

void InteractionForceEstimator::CalcHealth(const Context& ctx, EstimatorHealth* out) const {
  *out = Current(ctx).health;
}

}  // namespace braver
