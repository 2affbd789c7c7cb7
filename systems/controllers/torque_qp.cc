#include "systems/controllers/torque_qp.h"

#include <limits>

#include "solvers/dense_qp_solver.h"
#include "systems/controllers/reference_path.h"

namespace braver {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
int Count(int mask) { return (mask & 1) + ((mask >> 1) & 1); }

// Sizes of the QP for a contact set; `slack`: eps kept as variables (the reference path).
struct QpSizes {
  int n, n_eq, n_in;
};
QpSizes Sizes(int mask, bool slack) {
  const int ns = Count(mask), nsw = 2 - ns, ne = slack ? 3 * ns : 0;
  return {12 + 3 * ns + ne + 3 * nsw, 6 + ne, 5 * ns + 6 * nsw};
}
}  // namespace

TorqueQp::TorqueQp(std::string name, const TorqueQpConfig& c, double period_s, SolverFactory make_solver)
    : System(std::move(name)), config_(c), make_solver_(std::move(make_solver)) {
  if (!make_solver_) make_solver_ = [] { return std::make_unique<DenseQpSolver>(); };
  DeclarePeriod(period_s);
  model_ = DeclareInput<ModelView>("model");
  gait_ = DeclareInput<GaitState>("gait");
  plan_ = DeclareInput<ContactPlan>("plan");
  qdd_ = DeclareInput<Vector12d>("qdd");
  command_ = DeclareOutput<JointCommand>("command", "N m", &TorqueQp::CalcCommand, AllInputs(*this));
  last_ = DeclareState<JointCommand>("last_command", JointCommand{});
  work_ = DeclareScratch<Work>("qp", [this] {
    Work w;
    for (int mask = 1; mask <= 3; ++mask) {
      const QpSizes z = Sizes(mask, ControllerReferencePath());
      w.problem[mask].Resize(z.n, z.n_eq, z.n_in);
      w.solver[mask] = make_solver_();
      if (auto* dense = dynamic_cast<DenseQpSolver*>(w.solver[mask].get())) dense->Reserve(z.n, z.n_eq, z.n_in);
      w.x[mask] = Eigen::VectorXd::Zero(z.n);
    }
    return w;
  });
}

void TorqueQp::CalcCommand(const Context& ctx, JointCommand* out) const {
  const RobotModel& m = *ctx.input(model_).model;
  const GaitState& g = ctx.input(gait_);
  const ContactPlan& plan = ctx.input(plan_);
  const Vector12d& qdd_d = ctx.input(qdd_);
  *out = ctx.state(last_);
  out->trunk_qp_failures = plan.qp_failures;
  const int mask = (g.stance[0] ? 1 : 0) | (g.stance[1] ? 2 : 0);
  if (mask == 0 || !qdd_d.allFinite() || !plan.forces.allFinite()) {
    ++out->qp_failures;
    return;
  }
  const int ns = Count(mask), nsw = 2 - ns;
  const bool slack = ControllerReferencePath();
  const int iF = 0, iQ = 3 * ns, iE = iQ + 12, iH = iE + (slack ? 3 * ns : 0);
  Work& w = ctx.scratch(work_);
  QpProblem& qp = w.problem[mask];
  const QpSizes z = Sizes(mask, slack);
  if (qp.num_variables() != z.n) qp.Resize(z.n, z.n_eq, z.n_in);  // only when the path is switched
  const Matrix12d M = m.mass_matrix();
  const Vector12d h = m.bias_forces();
  // Stacked stance Jacobian (rows of stance feet) and the planned forces.
  Eigen::Matrix<double, 6, 12> Jst = Eigen::Matrix<double, 6, 12>::Zero();
  Vector6d Fstar = Vector6d::Zero(), Jdv = Vector6d::Zero();
  int k = 0;
  for (int i = 0; i < kNumLegs; ++i) {
    if (!g.stance[i]) continue;
    Jst.middleRows<3>(3 * k) = m.foot_jacobian(i);
    Jdv.segment<3>(3 * k) = m.foot_jacobian_dot_v(i);
    Fstar.segment<3>(3 * k) = plan.forces.segment<3>(3 * i);
    ++k;
  }
  const Eigen::Matrix<double, 6, 6> JfT = Jst.leftCols<6>().transpose();  // S_f J_st' (6 x 3ns used)

  qp.H.setZero();
  qp.g.setZero();
  const Eigen::Matrix<double, 6, 6> HF = JfT.transpose() * config_.w1.asDiagonal() * JfT +
                                         config_.w_force * Eigen::Matrix<double, 6, 6>::Identity();
  qp.H.block(iF, iF, 3 * ns, 3 * ns) = HF.topLeftCorner(3 * ns, 3 * ns);
  if (nsw > 0) qp.H.block(iH, iH, 3 * nsw, 3 * nsw).diagonal().setConstant(config_.w_eta);
  // Stance slack eps = J_st q_ddot + J_st_dot v = J_st dq_ddot + c, c = J_st q_ddot^d + J_st_dot v.
  const Vector6d c = Jst * qdd_d + Jdv;  // rows beyond 3 ns are zero
  if (slack) {
    qp.H.block(iQ, iQ, 12, 12).diagonal() = config_.w2;
    qp.H.block(iE, iE, 3 * ns, 3 * ns).diagonal().setConstant(config_.w_eps);
  } else {
    // Eliminated: 1/2 w_eps |J_st dq_ddot + c|^2 adds w_eps J_st' J_st to H and w_eps J_st' c to g.
    Matrix12d HQ = config_.w_eps * Jst.transpose().lazyProduct(Jst);  // coefficient-based: no GEMM
    HQ.diagonal() += config_.w2;
    qp.H.block(iQ, iQ, 12, 12) = HQ;
    qp.g.segment<12>(iQ) = config_.w_eps * (Jst.transpose() * c);
  }

  // Equalities: floating-base dynamics, then (reference path) the stance-foot slacks.
  qp.A_eq.setZero();
  qp.A_eq.block(0, iQ, 6, 12) = M.topRows<6>();
  qp.A_eq.block(0, iF, 6, 3 * ns) = -JfT.leftCols(3 * ns);
  qp.b_eq.head<6>() = JfT.leftCols(3 * ns) * Fstar.head(3 * ns) - h.head<6>() - M.topRows<6>() * qdd_d;
  if (slack) {
    qp.A_eq.block(6, iQ, 3 * ns, 12) = Jst.topRows(3 * ns);
    qp.A_eq.block(6, iE, 3 * ns, 3 * ns).diagonal().setConstant(-1.0);
    qp.b_eq.segment(6, 3 * ns) = -c.head(3 * ns);
  }

  // Inequalities: friction pyramid on F* + dF per stance foot, swing slacks per swing foot.
  qp.A_in.setZero();
  int r = 0;
  for (int s = 0; s < ns; ++s) {
    const int col = iF + 3 * s;
    const Eigen::Vector3d F = Fstar.segment<3>(3 * s);
    for (int axis = 0; axis < 2; ++axis) {
      qp.A_in(r, col + axis) = 1.0;
      qp.A_in(r, col + 2) = -config_.mu;  // F_a - mu Fz <= 0
      qp.lower(r) = -kInf;
      qp.upper(r) = -(F[axis] - config_.mu * F.z());
      ++r;
      qp.A_in(r, col + axis) = 1.0;
      qp.A_in(r, col + 2) = config_.mu;  // F_a + mu Fz >= 0
      qp.lower(r) = -(F[axis] + config_.mu * F.z());
      qp.upper(r) = kInf;
      ++r;
    }
    qp.A_in(r, col + 2) = 1.0;  // 0 <= Fz <= Fz_max
    qp.lower(r) = -F.z();
    qp.upper(r) = config_.fz_max - F.z();
    ++r;
  }
  int sw = 0;
  for (int i = 0; i < kNumLegs; ++i) {
    if (g.stance[i]) continue;
    const auto& J = m.foot_jacobian(i);
    for (int a = 0; a < 3; ++a) {
      qp.A_in.block(r, iQ, 1, 12) = J.row(a);
      qp.A_in(r, iH + 3 * sw + a) = -1.0;  // J dqdd - eta <= 0
      qp.lower(r) = -kInf;
      qp.upper(r) = 0.0;
      ++r;
      qp.A_in.block(r, iQ, 1, 12) = J.row(a);
      qp.A_in(r, iH + 3 * sw + a) = 1.0;  // J dqdd + eta >= 0
      qp.lower(r) = 0.0;
      qp.upper(r) = kInf;
      ++r;
    }
    ++sw;
  }
  Eigen::VectorXd& x = w.x[mask];
  w.last_mask = mask;
  if (w.solver[mask]->Solve(qp, &x) != QpStatus::kSolved) {
    ++out->qp_failures;
    return;
  }
  Vector12d qdd = qdd_d + x.segment<12>(iQ);
  Vector6d F = Fstar;
  F.head(3 * ns) += x.head(3 * ns);
  const Vector12d gen = M * qdd + h - Jst.topRows(3 * ns).transpose() * F.head(3 * ns);
  const Vector6d tau = gen.tail<6>();
  if (!tau.allFinite()) {
    ++out->qp_failures;
    return;
  }
  out->tau = tau;
}

const QpProblem* TorqueQp::last_problem(const Context& ctx) const {
  const Work& w = ctx.scratch(work_);
  return w.last_mask ? &w.problem[w.last_mask] : nullptr;
}

void TorqueQp::Update(Context& ctx) const { ctx.mutable_state(last_) = ctx.output(command_); }

}  // namespace braver
