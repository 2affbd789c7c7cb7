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

// Where each block of x starts: dF (3 n_st), dq_ddot (12), [eps (3 n_st), reference path], eta (3 n_sw).
struct Layout {
  int ns, nsw;
  bool slack;
  int iF, iQ, iE, iH;
};
Layout MakeLayout(int mask, bool slack) {
  const int ns = Count(mask), nsw = 2 - ns;
  const int iF = 0, iQ = 3 * ns, iE = iQ + 12, iH = iE + (slack ? 3 * ns : 0);
  return {ns, nsw, slack, iF, iQ, iE, iH};
}

// The stance feet's rows, stacked in leg order (rows beyond 3 n_st are zero).
struct Stance {
  Eigen::Matrix<double, 6, 12> Jst;  // stance Jacobian J_st
  Vector6d Fstar, Jdv;               // planned forces F*, J_st_dot v
};
Stance StackStance(const RobotModel& m, const GaitState& g, const ContactPlan& plan) {
  Stance st;
  st.Jst = Eigen::Matrix<double, 6, 12>::Zero();
  st.Fstar = Vector6d::Zero();
  st.Jdv = Vector6d::Zero();
  int k = 0;
  for (int i = 0; i < kNumLegs; ++i) {
    if (!g.stance[i]) continue;
    st.Jst.middleRows<3>(3 * k) = m.foot_jacobian(i);
    st.Jdv.segment<3>(3 * k) = m.foot_jacobian_dot_v(i);
    st.Fstar.segment<3>(3 * k) = plan.forces.segment<3>(3 * i);
    ++k;
  }
  return st;
}

// H and g: the wrench and dF terms, the swing slacks, and the stance slack (kept or eliminated).
void FillCost(const TorqueQpConfig& cfg, const Layout& l, const Eigen::Matrix<double, 6, 12>& Jst,
              const Eigen::Matrix<double, 6, 6>& JfT, const Vector6d& c, QpProblem* qp) {
  const int ns = l.ns, nsw = l.nsw, iF = l.iF, iQ = l.iQ, iE = l.iE, iH = l.iH;
  qp->H.setZero();
  qp->g.setZero();
  const Eigen::Matrix<double, 6, 6> HF = JfT.transpose() * cfg.w1.asDiagonal() * JfT +
                                         cfg.w_force * Eigen::Matrix<double, 6, 6>::Identity();
  qp->H.block(iF, iF, 3 * ns, 3 * ns) = HF.topLeftCorner(3 * ns, 3 * ns);
  if (nsw > 0) qp->H.block(iH, iH, 3 * nsw, 3 * nsw).diagonal().setConstant(cfg.w_eta);
  if (l.slack) {
    qp->H.block(iQ, iQ, 12, 12).diagonal() = cfg.w2;
    qp->H.block(iE, iE, 3 * ns, 3 * ns).diagonal().setConstant(cfg.w_eps);
  } else {
    // Eliminated: 1/2 w_eps |J_st dq_ddot + c|^2 adds w_eps J_st' J_st to H and w_eps J_st' c to g.
    Matrix12d HQ = cfg.w_eps * Jst.transpose().lazyProduct(Jst);  // coefficient-based: no GEMM
    HQ.diagonal() += cfg.w2;
    qp->H.block(iQ, iQ, 12, 12) = HQ;
    qp->g.segment<12>(iQ) = cfg.w_eps * (Jst.transpose() * c);
  }
}

// Equalities: floating-base dynamics, then (reference path) the stance-foot slacks.
void FillEqualities(const Layout& l, const Matrix12d& M, const Vector12d& h, const Vector12d& qdd_d, const Stance& st,
                    const Eigen::Matrix<double, 6, 6>& JfT, const Vector6d& c, QpProblem* qp) {
  const int ns = l.ns, iF = l.iF, iQ = l.iQ, iE = l.iE;
  qp->A_eq.setZero();
  qp->A_eq.block(0, iQ, 6, 12) = M.topRows<6>();
  qp->A_eq.block(0, iF, 6, 3 * ns) = -JfT.leftCols(3 * ns);
  qp->b_eq.head<6>() = JfT.leftCols(3 * ns) * st.Fstar.head(3 * ns) - h.head<6>() - M.topRows<6>() * qdd_d;
  if (l.slack) {
    qp->A_eq.block(6, iQ, 3 * ns, 12) = st.Jst.topRows(3 * ns);
    qp->A_eq.block(6, iE, 3 * ns, 3 * ns).diagonal().setConstant(-1.0);
    qp->b_eq.segment(6, 3 * ns) = -c.head(3 * ns);
  }
}

// Inequality rows from `r` on: the friction pyramid on F* + dF per stance foot. Returns the next row.
int FillFriction(const TorqueQpConfig& cfg, const Layout& l, const Vector6d& Fstar, int r, QpProblem* qp) {
  for (int s = 0; s < l.ns; ++s) {
    const int col = l.iF + 3 * s;
    const Eigen::Vector3d F = Fstar.segment<3>(3 * s);
    for (int axis = 0; axis < 2; ++axis) {
      qp->A_in(r, col + axis) = 1.0;
      qp->A_in(r, col + 2) = -cfg.mu;  // F_a - mu Fz <= 0
      qp->lower(r) = -kInf;
      qp->upper(r) = -(F[axis] - cfg.mu * F.z());
      ++r;
      qp->A_in(r, col + axis) = 1.0;
      qp->A_in(r, col + 2) = cfg.mu;  // F_a + mu Fz >= 0
      qp->lower(r) = -(F[axis] + cfg.mu * F.z());
      qp->upper(r) = kInf;
      ++r;
    }
    qp->A_in(r, col + 2) = 1.0;  // 0 <= Fz <= Fz_max
    qp->lower(r) = -F.z();
    qp->upper(r) = cfg.fz_max - F.z();
    ++r;
  }
  return r;
}

// Inequality rows from `r` on: the swing slacks -eta <= J_sw dq_ddot <= eta per swing foot.
void FillSwing(const Layout& l, const RobotModel& m, const GaitState& g, int r, QpProblem* qp) {
  int sw = 0;
  for (int i = 0; i < kNumLegs; ++i) {
    if (g.stance[i]) continue;
    const auto& J = m.foot_jacobian(i);
    for (int a = 0; a < 3; ++a) {
      qp->A_in.block(r, l.iQ, 1, 12) = J.row(a);
      qp->A_in(r, l.iH + 3 * sw + a) = -1.0;  // J dqdd - eta <= 0
      qp->lower(r) = -kInf;
      qp->upper(r) = 0.0;
      ++r;
      qp->A_in.block(r, l.iQ, 1, 12) = J.row(a);
      qp->A_in(r, l.iH + 3 * sw + a) = 1.0;  // J dqdd + eta >= 0
      qp->lower(r) = 0.0;
      qp->upper(r) = kInf;
      ++r;
    }
    ++sw;
  }
}

// tau^cmd = S_j (M q_ddot + h - J_st' F) with q_ddot = q_ddot^d + dq_ddot, F = F* + dF.
Vector6d JointTorques(const Layout& l, const Matrix12d& M, const Vector12d& h, const Vector12d& qdd_d, const Stance& st,
                      const Eigen::VectorXd& x) {
  const int ns = l.ns;
  Vector12d qdd = qdd_d + x.segment<12>(l.iQ);
  Vector6d F = st.Fstar;
  F.head(3 * ns) += x.head(3 * ns);
  const Vector12d gen = M * qdd + h - st.Jst.topRows(3 * ns).transpose() * F.head(3 * ns);
  return gen.tail<6>();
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
  const Layout l = MakeLayout(mask, ControllerReferencePath());
  Work& w = ctx.scratch(work_);
  QpProblem& qp = w.problem[mask];
  const QpSizes z = Sizes(mask, l.slack);
  if (qp.num_variables() != z.n) qp.Resize(z.n, z.n_eq, z.n_in);  // only when the path is switched
  const Matrix12d M = m.mass_matrix();
  const Vector12d h = m.bias_forces();
  const Stance st = StackStance(m, g, plan);
  const Eigen::Matrix<double, 6, 6> JfT = st.Jst.leftCols<6>().transpose();  // S_f J_st' (6 x 3ns used)
  // Stance slack eps = J_st q_ddot + J_st_dot v = J_st dq_ddot + c, c = J_st q_ddot^d + J_st_dot v.
  const Vector6d c = st.Jst * qdd_d + st.Jdv;  // rows beyond 3 ns are zero
  FillCost(config_, l, st.Jst, JfT, c, &qp);
  FillEqualities(l, M, h, qdd_d, st, JfT, c, &qp);
  qp.A_in.setZero();
  FillSwing(l, m, g, FillFriction(config_, l, st.Fstar, 0, &qp), &qp);
  Eigen::VectorXd& x = w.x[mask];
  w.last_mask = mask;
  if (w.solver[mask]->Solve(qp, &x) != QpStatus::kSolved) {
    ++out->qp_failures;
    return;
  }
  const Vector6d tau = JointTorques(l, M, h, qdd_d, st, x);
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
