#include "systems/controllers/ground_estimator.h"

#include <Eigen/Dense>
#include <cmath>

namespace braver {

GroundEstimator::GroundEstimator(std::string name, const GroundEstimatorConfig& c, double period_s)
    : System(std::move(name)), config_(c), period_(period_s) {
  if (!(c.footholds >= 2 && c.footholds <= kMaxFootholds)) {
    throw InputError("ground estimator: footholds must be in [2, " + std::to_string(kMaxFootholds) + "], got " + std::to_string(c.footholds));
  }
  if (!(c.regularization > 0.0)) throw InputError("ground estimator: regularization must be > 0 m^2, got " + std::to_string(c.regularization));
  if (!(c.max_gradient >= 0.0 && c.max_gradient <= 1.0)) {
    throw InputError("ground estimator: max_gradient must be in [0, 1], got " + std::to_string(c.max_gradient));
  }
  if (!(c.record_at > 0.0 && c.record_at < 1.0)) throw InputError("ground estimator: record_at must be in (0, 1), got " + std::to_string(c.record_at));
  if (!(c.still_speed > 0.0)) throw InputError("ground estimator: still_speed must be > 0 m/s, got " + std::to_string(c.still_speed));
  if (!(c.deadband >= 0.0 && c.deadband <= 0.1)) throw InputError("ground estimator: deadband must be in [0, 0.1] m, got " + std::to_string(c.deadband));
  if (!(c.tau >= 0.0 && c.tau <= 10.0)) throw InputError("ground estimator: tau must be in [0, 10] s, got " + std::to_string(c.tau));
  DeclarePeriod(period_s);
  model_ = DeclareInput<ModelView>("model");
  gait_ = DeclareInput<GaitState>("gait");
  ground_ = DeclareOutput<GroundPlane>("ground", "m", &GroundEstimator::CalcGround, {});
  memory_ = DeclareState<Memory>("memory", Memory{});
}

Eigen::Vector3d GroundEstimator::Fit(const Eigen::Vector3d* p, int n, double lambda, double max_gradient) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (int i = 0; i < n; ++i) mean += p[i];
  mean /= n;
  Eigen::Matrix2d A = lambda * Eigen::Matrix2d::Identity();
  Eigen::Vector2d rhs = Eigen::Vector2d::Zero();
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d d = p[i] - mean;
    A += d.head<2>() * d.head<2>().transpose();
    rhs += d.head<2>() * d.z();
  }
  Eigen::Vector2d g = A.ldlt().solve(rhs);  // A is symmetric positive definite (lambda > 0)
  if (!g.allFinite()) g.setZero();
  const double norm = g.norm();
  if (norm > max_gradient) g *= max_gradient / norm;
  return {mean.z() - g.dot(mean.head<2>()), g.x(), g.y()};
}

void GroundEstimator::Add(Memory* m, const Eigen::Vector3d& p) const {
  if (!p.allFinite()) return;  // a non-finite state adds nothing
  m->footholds[m->next] = p;
  m->next = (m->next + 1) % config_.footholds;
  if (m->count < config_.footholds) ++m->count;
}

void GroundEstimator::Update(Context& ctx) const {
  Memory& m = ctx.mutable_state(memory_);
  const RobotModel& model = *ctx.input(model_).model;
  const GaitState& g = ctx.input(gait_);
  if (!m.initialized) {
    for (int i = 0; i < kNumLegs; ++i) Add(&m, model.foot_position(i));
    if (m.count == 0) return;  // a non-finite first state: try again next tick
    m.plane.coeff = Fit(m.footholds, m.count, config_.regularization, config_.max_gradient);
    const Eigen::Vector3d c = model.com_position();
    m.plane.z_initial = m.plane.FootHeight(c.x(), c.y());
    m.plane.deadband = config_.deadband;
    m.initialized = true;
    return;
  }
  for (int i = 0; i < kNumLegs; ++i) {
    if (!g.stance[i]) {
      m.recorded[i] = false;
    } else if (!m.recorded[i] && g.stance_progress[i] >= config_.record_at &&
               (model.foot_jacobian(i) * model.v()).norm() < config_.still_speed) {
      Add(&m, model.foot_position(i));
      m.recorded[i] = true;
    }
  }
  const Eigen::Vector3d fit = Fit(m.footholds, m.count, config_.regularization, config_.max_gradient);
  m.plane.coeff += (fit - m.plane.coeff) * (period_ / (config_.tau + period_));
}

}  // namespace braver
