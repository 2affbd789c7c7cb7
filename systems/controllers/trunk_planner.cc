#include "systems/controllers/trunk_planner.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

namespace braver {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

Eigen::Matrix3d Skew(const Eigen::Vector3d& r) {
  Eigen::Matrix3d S;
  S << 0, -r.z(), r.y(), r.z(), 0, -r.x(), -r.y(), r.x(), 0;
  return S;
}
}  // namespace

Eigen::Vector3d RotationError(const Eigen::Matrix3d& Ra, const Eigen::Matrix3d& Rb) {
  const Eigen::AngleAxisd aa(Eigen::Matrix3d(Ra * Rb.transpose()));
  return aa.angle() * aa.axis();
}

double RampedFzMax(double progress, double ramp, double fz_min, double fz_max) {
  if (ramp <= 0.0) return fz_max;
  const double up = std::clamp(progress / ramp, 0.0, 1.0), down = std::clamp((1.0 - progress) / ramp, 0.0, 1.0);
  return fz_min + (fz_max - fz_min) * std::min(up, down);
}

TrunkPlanner::TrunkPlanner(std::string name, const TrunkPlannerConfig& c, double period_s)
    : System(std::move(name)), config_(c), sway_(c.sway), period_(period_s) {
  if (!(c.mu > 0.0) || !(c.fz_max > c.fz_min) || !(c.fz_min >= 0.0) || !(c.q2 > 0.0)) {
    throw InputError("trunk planner: need mu > 0, 0 <= fz_min < fz_max, q2 > 0");
  }
  DeclarePeriod(period_s);
  model_ = DeclareInput<ModelView>("model");
  gait_ = DeclareInput<GaitState>("gait");
  command_ = DeclareInput<Eigen::Vector3d>("command", "m/s", Eigen::Vector3d::Zero());
  w_ext_ = DeclareInput<Vector6d>("external_wrench", "N", Vector6d::Zero());
  ground_ = DeclareInput<GroundPlane>("ground", "m", GroundPlane{});
  body_ = DeclareOutput<BodyReference>("body", "", &TrunkPlanner::CalcBody, {model_.index, gait_.index, command_.index, ground_.index});
  plan_ = DeclareOutput<ContactPlan>("plan", "N", &TrunkPlanner::CalcPlan, AllInputs(*this));
  memory_ = DeclareState<Memory>("memory", Memory{});
  work_ = DeclareScratch<Work>("qp", [] {
    Work w;
    for (int mask = 1; mask <= 3; ++mask) {
      const int n = mask == 3 ? 6 : 3;
      w.problem[mask].Resize(n, 0, 5 * (n / 3));
      w.solver[mask].Reserve(n, 0, 5 * (n / 3));
      w.x[mask] = Eigen::VectorXd::Zero(n);
    }
    return w;
  });
}

void TrunkPlanner::Initialize(Context& ctx) const { ctx.mutable_state(memory_) = Memory{}; }

void TrunkPlanner::CalcBody(const Context& ctx, BodyReference* out) const {
  const RobotModel& m = *ctx.input(model_).model;
  const Memory& mem = ctx.state(memory_);
  const Eigen::Vector3d& cmd = ctx.input(command_);
  const Eigen::Matrix3d& R = m.torso_rotation();
  const double yaw = mem.yaw_set ? mem.yaw_d : std::atan2(R(1, 0), R(0, 0));
  const Eigen::Vector3d c = m.com_position();
  const double z0 = config_.com_height > 0.0 ? config_.com_height : (mem.yaw_set ? mem.z0 : c.z());
  const double rise = ctx.input(ground_).Rise(c.x(), c.y());
  out->com << c.x(), c.y(), z0 + (std::isfinite(rise) ? rise : 0.0);
  out->com_vel << cmd.x(), cmd.y(), 0.0;
  out->rotation = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  out->omega << 0.0, 0.0, cmd.z();
  out->com_acc.setZero();
  const GaitState& g = ctx.input(gait_);
  if (SwayRunning(mem, g)) {
    const Eigen::Vector2d& u = mem.sway_u;
    const double e = u.dot(c.head<2>() - mem.sway_c0), e_dot = u.dot(m.com_velocity().head<2>());
    const double k = SwayScale(g, mem, m.total_mass());
    out->com_vel.head<2>() += u * (k * sway_.Profile(g.start_in)[1]);
    out->com_acc.head<2>() = u * sway_.Command(g.start_in, e, e_dot, k);
  }
}

double TrunkPlanner::SwayScale(const GaitState& g, const Memory& mem, double mass) const {
  // A lateral load f towards the first stance foot moves the stance's pendulum equilibrium by
  // f z0 / (m g) towards it, as the sway does: the sway gives way by that much.
  const double side = g.first_leg == 1 ? 1.0 : -1.0, d = sway_.config().shift;
  if (!(d > 0.0) || !std::isfinite(g.lateral_load)) return 1.0;
  return std::clamp(1.0 - side * g.lateral_load * mem.z0 / (mass * 9.81 * d), 0.0, 1.0);
}

bool TrunkPlanner::SwayRunning(const Memory& mem, const GaitState& g) const {
  // A start moved earlier (start_in falls faster than time) ends the sway at once.
  return mem.sway == 1 && !g.walking && g.start_in >= mem.sway_r - 1.5 * period_;
}

void TrunkPlanner::CalcPlan(const Context& ctx, ContactPlan* out) const {
  const RobotModel& m = *ctx.input(model_).model;
  const GaitState& g = ctx.input(gait_);
  const Memory& mem = ctx.state(memory_);
  BodyReference ref;
  CalcBody(ctx, &ref);
  const double mass = m.total_mass();
  const Eigen::Vector3d c = m.com_position(), cd = m.com_velocity();
  // Base angular velocity (world) is the first block of v.
  const Eigen::Vector3d w = m.v().head<3>();
  Vector6d Wd;
  Wd.head<3>() = mass * (config_.kp_com.cwiseProduct(ref.com - c) + config_.kd_com.cwiseProduct(ref.com_vel - cd)) +
                 Eigen::Vector3d(0.0, 0.0, mass * 9.81);
  if (!ref.com_acc.isZero(0.0)) Wd.head<3>() += mass * ref.com_acc;
  const Eigen::Vector3d e_R = RotationError(ref.rotation, m.torso_rotation());
  Wd.tail<3>() = m.centroidal_inertia() *
                 (config_.kp_rot.cwiseProduct(e_R) + config_.kd_rot.cwiseProduct(ref.omega - w));
  Wd -= ctx.input(w_ext_);

  const int mask = (g.stance[0] ? 1 : 0) | (g.stance[1] ? 2 : 0);
  *out = mem.last;
  out->wrench_desired = Wd;
  if (mask == 0) {  // never planned by the gait (duty > 0.5), kept for safety
    out->forces.setZero();
    out->wrench.setZero();
    return;
  }
  Work& wk = ctx.scratch(work_);
  QpProblem& qp = wk.problem[mask];
  const int n = mask == 3 ? 6 : 3;
  Eigen::Matrix<double, 6, 6> A = Eigen::Matrix<double, 6, 6>::Zero();
  int k = 0;
  for (int i = 0; i < kNumLegs; ++i) {
    if (!(mask & (1 << i))) continue;
    A.block<3, 3>(0, 3 * k).setIdentity();
    A.block<3, 3>(3, 3 * k) = Skew(m.foot_position(i) - c);
    ++k;
  }
  // Fixed-size products (the stance columns come first in A), then copies of the used corner:
  // no heap allocation.
  const Eigen::Matrix<double, 6, 6> At_Q1 = A.transpose() * config_.q1.asDiagonal();
  const Eigen::Matrix<double, 6, 6> H6 = At_Q1 * A + config_.q2 * Eigen::Matrix<double, 6, 6>::Identity();
  const Vector6d g6 = -(At_Q1 * Wd);
  qp.H = H6.topLeftCorner(n, n);
  qp.g = g6.head(n);
  qp.A_in.setZero();
  k = 0;
  for (int i = 0; i < kNumLegs; ++i) {
    if (!(mask & (1 << i))) continue;
    const int r = 5 * k, col = 3 * k;
    for (int axis = 0; axis < 2; ++axis) {  // -mu Fz <= F_axis <= mu Fz as two rows
      qp.A_in(r + 2 * axis, col + axis) = 1.0;
      qp.A_in(r + 2 * axis, col + 2) = -config_.mu;
      qp.lower(r + 2 * axis) = -kInf;
      qp.upper(r + 2 * axis) = 0.0;
      qp.A_in(r + 2 * axis + 1, col + axis) = 1.0;
      qp.A_in(r + 2 * axis + 1, col + 2) = config_.mu;
      qp.lower(r + 2 * axis + 1) = 0.0;
      qp.upper(r + 2 * axis + 1) = kInf;
    }
    qp.A_in(r + 4, col + 2) = 1.0;
    qp.lower(r + 4) = config_.fz_min;
    qp.upper(r + 4) = RampedFzMax(g.stance_progress[i], config_.ramp, config_.fz_min, config_.fz_max);
    ++k;
  }
  Eigen::VectorXd& x = wk.x[mask];
  if (wk.solver[mask].Solve(qp, &x) != QpStatus::kSolved) {
    // The last good plan, without forces on legs that are no longer in stance.
    out->qp_failures = mem.last.qp_failures + 1;
    out->wrench.setZero();
    for (int i = 0; i < kNumLegs; ++i) {
      if (!(mask & (1 << i))) out->forces.segment<3>(3 * i).setZero();
      out->wrench.head<3>() += out->forces.segment<3>(3 * i);
      out->wrench.tail<3>() += (m.foot_position(i) - c).cross(Eigen::Vector3d(out->forces.segment<3>(3 * i)));
    }
    return;
  }
  out->forces.setZero();
  k = 0;
  for (int i = 0; i < kNumLegs; ++i) {
    if (!(mask & (1 << i))) continue;
    out->forces.segment<3>(3 * i) = x.segment<3>(3 * k);
    ++k;
  }
  out->wrench.setZero();
  for (int j = 0; j < n; ++j) out->wrench += A.col(j) * x[j];
}

void TrunkPlanner::Update(Context& ctx) const {
  Memory& mem = ctx.mutable_state(memory_);
  if (!mem.yaw_set) {
    const Eigen::Matrix3d& R = ctx.input(model_).model->torso_rotation();
    mem.yaw_d = std::atan2(R(1, 0), R(0, 0));
    mem.z0 = ctx.input(model_).model->com_position().z();
    mem.yaw_set = true;
  }
  mem.yaw_d += ctx.input(command_).z() * period_;
  if (sway_.enabled()) {
    const GaitState& g = ctx.input(gait_);
    const double D = sway_.config().duration_s;
    if (mem.sway == 0 && !g.walking && g.start_in <= D + 0.5 * period_) {
      // Begins only where the whole profile fits (not under a start moved earlier).
      mem.sway = g.start_in >= D - 1.5 * period_ ? 1 : 2;
      const RobotModel& m = *ctx.input(model_).model;
      mem.sway_c0 = m.com_position().head<2>();
      const double side = g.first_leg == 1 ? 1.0 : -1.0;  // the first stance foot: left (+y) when the right lifts off
      mem.sway_u = side * Eigen::Vector2d(-std::sin(mem.yaw_d), std::cos(mem.yaw_d));
    } else if (mem.sway == 1 && !SwayRunning(mem, g)) {
      mem.sway = 2;
    }
    mem.sway_r = g.start_in;
  }
  mem.last = ctx.output(plan_);
}

}  // namespace braver
