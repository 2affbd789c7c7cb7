#include "systems/estimators/momentum_observer.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "systems/estimators/estimator_checks.h"
#include "systems/primitives/parameter_checks.h"

namespace braver {

namespace {

double Gain(const System& block, const std::string& key, double cutoff_hz, double dt, bool exact) {
  const double k = 2.0 * std::numbers::pi * cutoff_hz;
  if (exact) return (1.0 - std::exp(-k * dt)) / dt;
  if (!(k * dt < 2.0))
    ThrowParameterError(block, key,
                        "give K dt = 2 pi f_c dt < 2 without exact_discrete_pole (f_c < " +
                            FormatValue(1.0 / (std::numbers::pi * dt)) + " Hz), or set exact_discrete_pole",
                        FormatValue(cutoff_hz));
  return k;
}

}  // namespace

MomentumObserver::MomentumObserver(std::string name, const MomentumObserverConfig& config)
    : System(std::move(name)), config_(config) {
  CheckPositive(*this, "cutoff_hz", config_.cutoff_hz, "Hz");
  CheckFinite(*this, "angular_cutoff_hz", config_.angular_cutoff_hz, "Hz");
  CheckPeriod(*this, config_.period_s, true);
  CheckPositive(*this, "gravity", config_.gravity, "m/s^2");
  DeclarePeriod(config_.period_s);
  const double ang_hz = config_.angular_cutoff_hz > 0.0 ? config_.angular_cutoff_hz : config_.cutoff_hz;
  k_lin_ = Gain(*this, "cutoff_hz", config_.cutoff_hz, config_.period_s, config_.exact_discrete_pole);
  k_ang_ = Gain(*this, "angular_cutoff_hz", ang_hz, config_.period_s, config_.exact_discrete_pole);
  model_ = DeclareInput<ModelView>("model");
  forces_ = DeclareInput<Vector6>("forces", "N");
  const std::vector<int> all = AllInputs(*this);
  f_ext_ = DeclareOutput<Eigen::Vector3d>("f_ext", "N", &MomentumObserver::CalcFext, all);
  tau_ext_ = DeclareOutput<Eigen::Vector3d>("tau_ext", "N m", &MomentumObserver::CalcTauExt, all);
  health_ = DeclareOutput<EstimatorHealth>("health", "", &MomentumObserver::CalcHealth, all);
  memory_ = DeclareState<Memory>("memory", Memory{});
  cache_ = DeclareScratch<StepCache<Memory>>("step", [] { return StepCache<Memory>{}; });
}

void MomentumObserver::Initialize(Context& ctx) const {
  ctx.mutable_state(memory_) = Memory{};
  ctx.scratch(cache_).valid = false;
}

const MomentumObserver::Memory& MomentumObserver::Current(const Context& ctx) const {
  return ctx.scratch(cache_).Get(ctx.time(), [&](Memory* next) { Step(ctx, next); });
}

void MomentumObserver::Update(Context& ctx) const {
  ctx.mutable_state(memory_) = Current(ctx);
  ctx.scratch(cache_).valid = false;
}

void MomentumObserver::Step(const Context& ctx, Memory* next) const {
  const Memory& mem = ctx.state(memory_);
  *next = mem;
  const RobotModel* m = ctx.input(model_).model;
  const Vector6& forces = ctx.input(forces_);
  if (!ModelIsFinite(m) || !forces.allFinite()) {
    next->started = false;
    next->health.valid = false;
    ++next->health.bad_samples;
    return;
  }
  const double mass = m->total_mass();
  const Eigen::Vector3d p_lin = m->centroidal_momentum().tail<3>();  // m c_dot
  const Eigen::Vector3d l_ang = m->centroidal_momentum().head<3>();
  if (!mem.started) {  // P_0, L_0: continue from the held estimate (0 at the start)
    next->d_lin = p_lin - mem.r_lin / k_lin_;
    next->d_ang = l_ang - mem.r_ang / k_ang_;
    next->started = true;
    next->health.valid = false;
    return;
  }
  const Eigen::Vector3d& c = m->com_position();
  Eigen::Vector3d f_sum = Eigen::Vector3d::Zero(), moment = Eigen::Vector3d::Zero();
  const int feet = std::min(m->num_feet(), 2);
  for (int i = 0; i < feet; ++i) {
    const Eigen::Vector3d f = forces.segment<3>(3 * i);
    const Eigen::Vector3d p = m->foot_position(i) - Eigen::Vector3d(0.0, 0.0, m->urdf().feet()[i].radius);
    f_sum += f;
    moment += (p - c).cross(f);
  }
  const double dt = config_.period_s;
  const Eigen::Vector3d weight(0.0, 0.0, -mass * config_.gravity);
  next->d_lin = mem.d_lin + (f_sum + weight + mem.r_lin) * dt;
  next->d_ang = mem.d_ang + (moment + mem.r_ang) * dt;
  next->r_lin = k_lin_ * (p_lin - next->d_lin);
  next->r_ang = k_ang_ * (l_ang - next->d_ang);
  next->health.valid = true;
}

void MomentumObserver::CalcFext(const Context& ctx, Eigen::Vector3d* out) const {
  *out = Current(ctx).r_lin;
}

void MomentumObserver::CalcTauExt(const Context& ctx, Eigen::Vector3d* out) const {
  *out = Current(ctx).r_ang;
}

void MomentumObserver::CalcHealth(const Context& ctx, EstimatorHealth* out) const {
  *out = Current(ctx).health;
}

}  // namespace braver
