#include "systems/controllers/torque_qp.h"

#include "systems/controllers/reference_path.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <limits>
#include <memory>

#include "solvers/dense_qp_solver.h"
#include "systems/controllers/reference_path.h"
#include "systems/framework/diagram_builder.h"
#include "systems/framework/simulator.h"
#include "tests/controllers/controller_test_util.h"

namespace braver {
namespace {

using Eigen::MatrixXd;
using Eigen::Vector2d;
using Eigen::Vector3d;
using Eigen::VectorXd;
using test::kPeriod;
using test::ValueSource;

constexpr int kLeft = 0, kRight = 1;
const double kNaN = std::numeric_limits<double>::quiet_NaN();

// What the spy saw: the solution of the last solve, and a switch to make solves fail.
struct SpyLog {
  VectorXd x;
  int solves = 0;
  bool fail = false;
};

// The real dense solver, observed: records each solution so that the test can rebuild
// q_ddot = q_ddot^d + dq_ddot and F = F* + dF from the documented layout
// x = [dF (3 n_st), dq_ddot (12), eta (3 n_sw)] (eps = J_st q_ddot + J_st_dot v is eliminated).
class SpySolver final : public QpSolver {
 public:
  explicit SpySolver(SpyLog* log) : log_(log) {}
  QpStatus Solve(const QpProblem& problem, VectorXd* x) override {
    ++log_->solves;
    if (log_->fail) return QpStatus::kInfeasible;  // x untouched, as the contract says
    const QpStatus s = inner_.Solve(problem, x);
    stats_ = inner_.stats();
    if (s == QpStatus::kSolved) log_->x = *x;
    return s;
  }
  const char* name() const override { return "spy"; }

 private:
  SpyLog* log_;
  DenseQpSolver inner_;
};

RobotState WalkingState() {
  Vector6d j;
  j << 0.05, -0.6, 1.2, -0.08, -0.85, 1.45;
  Vector12d v;
  v << 0.2, -0.3, 0.1, 0.25, -0.05, 0.08, 0.4, -1.2, 0.9, -0.3, 0.8, -1.1;
  return test::MakeState(j, test::Rpy(0.04, -0.06, 0.3), v, Vector2d(0.1, -0.05));
}

GaitState SingleSupport(int swing) {
  GaitState g;
  g.walking = true;
  g.stance[swing] = false;
  g.swing_progress[swing] = 0.4;
  g.stance_progress[swing] = 1.0;
  return g;
}

struct Harness {
  RobotState state;
  GaitState gait;
  ContactPlan plan;
  Vector12d qdd = Vector12d::Zero();
  SpyLog log;
  TorqueQpConfig config;
  RobotModel model{test::BraverUrdf()};
  std::unique_ptr<Diagram> diagram;
  std::unique_ptr<Simulator> sim;
  TorqueQp* tqp = nullptr;

  explicit Harness(const RobotState& s) : state(s) {
    test::UpdateModel(&model, state);
    DiagramBuilder b("d");
    auto& xs = b.Add<ValueSource<RobotState>>("state", &state);
    auto& gs = b.Add<ValueSource<GaitState>>("gait", &gait);
    auto& ps = b.Add<ValueSource<ContactPlan>>("plan", &plan);
    auto& qs = b.Add<ValueSource<Vector12d>>("qdd", &qdd);
    auto& rm = b.Add<RobotModelBlock>("model", test::Prototype(), kPeriod);
    SpyLog* l = &log;
    tqp = &b.Add<TorqueQp>("tqp", config, kPeriod, [l] { return std::make_unique<SpySolver>(l); });
    b.Connect(xs.y(), rm.state());
    b.Connect(rm.model(), tqp->model());
    b.Connect(gs.y(), tqp->gait());
    b.Connect(ps.y(), tqp->plan());
    b.Connect(qs.y(), tqp->qdd());
    diagram = b.Build();
    sim = std::make_unique<Simulator>(*diagram);
    sim->Initialize();
    // Run between the controller's samples: each Step() then covers exactly one sample (at
    // k 2 ms) with the inputs set before it, and its Update().
    sim->AdvanceTo(0.5e-3);
  }
  const JointCommand& Step() {
    sim->AdvanceTo(sim->time() + kPeriod);
    test::UpdateModel(&model, state);
    return Command();
  }
  const JointCommand& Command() const { return sim->context().Get(tqp->command()); }

  // Stacked stance Jacobian, J_dot v and planned forces (stance feet in leg order).
  int Stance(MatrixXd* J, VectorXd* Jdv, VectorXd* F) const {
    const int ns = (gait.stance[0] ? 1 : 0) + (gait.stance[1] ? 1 : 0);
    J->resize(3 * ns, 12);
    Jdv->resize(3 * ns);
    F->resize(3 * ns);
    int k = 0;
    for (int i = 0; i < 2; ++i) {
      if (!gait.stance[i]) continue;
      J->middleRows(3 * k, 3) = model.foot_jacobian(i);
      Jdv->segment(3 * k, 3) = model.foot_jacobian_dot_v(i);
      F->segment(3 * k, 3) = plan.forces.segment<3>(3 * i);
      ++k;
    }
    return ns;
  }
  // A q_ddot^d consistent with the plan: floating-base rows M_f qdd + h_f = S_f J' F* and the
  // stance feet at rest, J qdd + J_dot v = 0 (the least-norm solution when underdetermined).
  Vector12d ConsistentQdd() const {
    MatrixXd J;
    VectorXd Jdv, F;
    Stance(&J, &Jdv, &F);
    const MatrixXd M = model.mass_matrix();
    const VectorXd h = model.bias_forces();
    MatrixXd A(6 + J.rows(), 12);
    VectorXd b(6 + J.rows());
    A.topRows(6) = M.topRows(6);
    b.head(6) = (J.transpose() * F).head(6) - h.head(6);
    A.bottomRows(J.rows()) = J;
    b.tail(J.rows()) = -Jdv;
    return A.completeOrthogonalDecomposition().solve(b);
  }
};

// The documented reconstruction from the spy: checks the floating-base rows, tau = joint rows of
// M qdd + h - J' F, the friction pyramid on F = F* + dF and the stance slack.
void CheckDynamics(const Harness& h, const char* what) {
  MatrixXd J;
  VectorXd Jdv, Fstar;
  const int ns = h.Stance(&J, &Jdv, &Fstar);
  const int nsw = 2 - ns;
  const VectorXd& x = h.log.x;
  ASSERT_EQ(x.size(), 12 + 3 * ns + 3 * nsw) << what;
  const VectorXd F = Fstar + x.head(3 * ns);
  const Vector12d qdd = h.qdd + x.segment(3 * ns, 12);
  const MatrixXd M = h.model.mass_matrix();
  const VectorXd gen = M * qdd + h.model.bias_forces() - J.transpose() * F;
  const double scale = (M * qdd).norm() + h.model.bias_forces().norm() + F.norm();
  EXPECT_LT(gen.head(6).norm(), 1e-8 * scale) << what << ": floating-base rows " << gen.head(6).transpose();
  EXPECT_LT((gen.tail(6) - h.Command().tau).norm(), 1e-8 * scale)
      << what << ": tau " << h.Command().tau.transpose() << " vs " << gen.tail(6).transpose();
  for (int k = 0; k < ns; ++k) {
    const Vector3d f = F.segment<3>(3 * k);
    const double tol = 1e-7 * (1.0 + f.norm());
    EXPECT_LE(std::abs(f.x()), h.config.mu * f.z() + tol) << what << " foot " << k << ": " << f.transpose();
    EXPECT_LE(std::abs(f.y()), h.config.mu * f.z() + tol) << what << " foot " << k << ": " << f.transpose();
    EXPECT_GE(f.z(), -tol) << what;
    EXPECT_LE(f.z(), h.config.fz_max + tol) << what;
  }
}

// Planner outputs that already agree with the dynamics: no correction (dq_ddot = 0, dF = 0) and
// tau^cmd = the joint rows of M q_ddot^d + h - J' F* (computed here).
TEST(TorqueQp, ConsistentPlanNeedsNoCorrection) {
  for (int swing : {-1, kLeft, kRight}) {
    Harness h(WalkingState());
    if (swing >= 0) h.gait = SingleSupport(swing);
    h.plan.forces << 3.0, -2.0, 40.0, -4.0, 1.0, 45.0;
    if (swing >= 0) h.plan.forces.segment<3>(3 * swing).setZero();
    h.qdd = h.ConsistentQdd();
    const JointCommand& cmd = h.Step();
    ASSERT_GE(h.log.solves, 1);
    EXPECT_EQ(cmd.qp_failures, 0);
    EXPECT_LT(h.log.x.norm(), 1e-6 * (h.qdd.norm() + h.plan.forces.norm()))
        << "swing " << swing << ": correction " << h.log.x.transpose();
    MatrixXd J;
    VectorXd Jdv, F;
    h.Stance(&J, &Jdv, &F);
    const VectorXd gen = h.model.mass_matrix() * h.qdd + h.model.bias_forces() - J.transpose() * F;
    ASSERT_LT(gen.head(6).norm(), 1e-9 * gen.norm());  // the test's own consistency
    EXPECT_LT((cmd.tau - gen.tail(6)).norm(), 1e-6 * gen.norm())
        << cmd.tau.transpose() << " vs " << gen.tail(6).transpose();
    CheckDynamics(h, "consistent");
  }
}

// Inconsistent inputs (q_ddot^d = 0 while the robot moves, forces that do not balance the body):
// the QP corrects them so that the floating-base rows hold exactly.
TEST(TorqueQp, FloatingBaseRowsHoldExactly) {
  for (int swing : {-1, kLeft, kRight}) {
    Harness h(WalkingState());
    if (swing >= 0) h.gait = SingleSupport(swing);
    h.plan.forces << 0.0, 0.0, 42.0, 0.0, 0.0, 42.0;
    if (swing >= 0) h.plan.forces.segment<3>(3 * swing).setZero();
    h.qdd.setZero();
    h.qdd(2) = 1.0;
    h.qdd(8) = -3.0;
    h.Step();
    EXPECT_EQ(h.Command().qp_failures, 0);
    EXPECT_GT(h.log.x.norm(), 1e-3);  // something had to change
    CheckDynamics(h, swing < 0 ? "double support" : "single support");
  }
}

// The eliminated stance slack gives the minimizer of the formulation with eps as variables and
// its equality rows (the reference path, reference_path.h): the same dF, dq_ddot, eta and tau.
TEST(TorqueQp, EliminatedSlackMatchesTheSlackFormulation) {
  for (int swing : {-1, kLeft, kRight}) {
    VectorXd x[2];
    Vector6d tau[2];
    for (int reference = 0; reference < 2; ++reference) {
      SetControllerReferencePath(reference == 1);
      Harness h(WalkingState());
      if (swing >= 0) h.gait = SingleSupport(swing);
      h.plan.forces << 30.0, 0.0, 40.0, -10.0, 35.0, 45.0;  // partly outside the pyramid
      if (swing >= 0) h.plan.forces.segment<3>(3 * swing).setZero();
      h.qdd.setZero();
      h.qdd(2) = 1.0;
      h.qdd(8) = -3.0;  // stance feet would accelerate: eps matters
      tau[reference] = h.Step().tau;
      EXPECT_EQ(h.Command().qp_failures, 0);
      x[reference] = h.log.x;
    }
    SetControllerReferencePath(false);
    const int ns = swing < 0 ? 2 : 1, nsw = 2 - ns;
    ASSERT_EQ(x[0].size(), 12 + 3 * ns + 3 * nsw);
    ASSERT_EQ(x[1].size(), 12 + 6 * ns + 3 * nsw);
    const double scale = 1.0 + x[1].norm();
    EXPECT_LT((x[0].head(3 * ns + 12) - x[1].head(3 * ns + 12)).norm(), 1e-7 * scale) << "swing " << swing;
    EXPECT_LT((x[0].tail(3 * nsw) - x[1].tail(3 * nsw)).norm(), 1e-7 * scale) << "swing " << swing;
    EXPECT_LT((tau[0] - tau[1]).norm(), 1e-7 * (1.0 + tau[1].norm())) << tau[0].transpose() << " vs " << tau[1].transpose();
    EXPECT_GT(x[1].segment(3 * ns + 12, 3 * ns).norm(), 1e-3) << "the slack must be active for the test to mean something";
  }
}

// A plan outside the friction pyramid: F* + dF is brought back inside it.
TEST(TorqueQp, FrictionPyramidRespectedByTheCorrectedForces) {
  Harness h(WalkingState());
  h.plan.forces << 40.0, 0.0, 40.0, -10.0, 35.0, 45.0;  // |Fx| = Fz > 0.6 Fz; |Fy| > 0.6 Fz
  h.qdd = h.ConsistentQdd();
  h.Step();
  EXPECT_EQ(h.Command().qp_failures, 0);
  CheckDynamics(h, "outside the pyramid");
  // Too much normal force: Fz_max = 300 N.
  h.plan.forces << 0.0, 0.0, 500.0, 0.0, 0.0, 100.0;
  h.qdd = h.ConsistentQdd();
  h.Step();
  CheckDynamics(h, "above fz_max");
}

TEST(TorqueQp, NaNInputsKeepTheLastCommandAndCount) {
  Harness h(WalkingState());
  h.plan.forces << 3.0, -2.0, 40.0, -4.0, 1.0, 45.0;
  h.plan.qp_failures = 7;
  h.qdd = h.ConsistentQdd();
  const Vector6d good = h.Step().tau;
  EXPECT_TRUE(good.allFinite());
  EXPECT_GT(good.norm(), 0.1);
  EXPECT_EQ(h.Command().qp_failures, 0);
  EXPECT_EQ(h.Command().trunk_qp_failures, 7);
  const Vector12d ok = h.qdd;
  h.qdd(4) = kNaN;
  for (int k = 1; k <= 3; ++k) {
    const JointCommand& c = h.Step();
    EXPECT_TRUE(c.tau.allFinite());
    EXPECT_EQ(c.tau, good) << k;
    EXPECT_EQ(c.qp_failures, k);
  }
  // NaN forces likewise.
  h.qdd = ok;
  h.plan.forces(2) = kNaN;
  EXPECT_EQ(h.Step().tau, good);
  EXPECT_EQ(h.Command().qp_failures, 4);
  // Back to finite inputs: a new command, the count stays.
  h.plan.forces << 3.0, -2.0, 40.0, -4.0, 1.0, 45.0;
  h.qdd = h.ConsistentQdd();
  h.qdd(7) += 1.0;  // a different plan
  const JointCommand& c = h.Step();
  EXPECT_TRUE(c.tau.allFinite());
  EXPECT_GT((c.tau - good).norm(), 1e-6);
  EXPECT_EQ(c.qp_failures, 4);
}

// A non-finite robot state (e.g. from an estimator) makes M and h non-finite: no NaN torque.
TEST(TorqueQp, NaNStateKeepsTheLastCommand) {
  Harness h(WalkingState());
  h.plan.forces << 3.0, -2.0, 40.0, -4.0, 1.0, 45.0;
  h.qdd = h.ConsistentQdd();
  const Vector6d good = h.Step().tau;
  h.state.v(3) = kNaN;
  const JointCommand& c = h.Step();
  EXPECT_TRUE(c.tau.allFinite());
  EXPECT_EQ(c.tau, good);
  EXPECT_EQ(c.qp_failures, 1);
}

TEST(TorqueQp, FailedSolveKeepsTheLastCommandAndCounts) {
  Harness h(WalkingState());
  h.plan.forces << 3.0, -2.0, 40.0, -4.0, 1.0, 45.0;
  h.qdd = h.ConsistentQdd();
  const Vector6d good = h.Step().tau;
  h.log.fail = true;
  h.qdd(7) += 2.0;
  const JointCommand& c = h.Step();
  EXPECT_EQ(c.tau, good);
  EXPECT_EQ(c.qp_failures, 1);
  h.log.fail = false;
  EXPECT_NE(h.Step().tau, good);
  EXPECT_EQ(h.Command().qp_failures, 1);
}

// The default (dense) solver gives the same command as the observed one.
TEST(TorqueQp, DefaultSolverAgrees) {
  const RobotState s = WalkingState();
  Harness h(s);
  h.gait = SingleSupport(kRight);
  h.plan.forces << 2.0, 1.0, 80.0, 0.0, 0.0, 0.0;
  h.qdd.setZero();
  const Vector6d spy_tau = h.Step().tau;
  RobotState state = s;
  DiagramBuilder b("d");
  auto& xs = b.Add<ValueSource<RobotState>>("state", &state);
  auto& gs = b.Add<ValueSource<GaitState>>("gait", &h.gait);
  auto& ps = b.Add<ValueSource<ContactPlan>>("plan", &h.plan);
  auto& qs = b.Add<ValueSource<Vector12d>>("qdd", &h.qdd);
  auto& rm = b.Add<RobotModelBlock>("model", test::Prototype(), kPeriod);
  auto& tqp = b.Add<TorqueQp>("tqp", TorqueQpConfig{}, kPeriod);
  b.Connect(xs.y(), rm.state());
  b.Connect(rm.model(), tqp.model());
  b.Connect(gs.y(), tqp.gait());
  b.Connect(ps.y(), tqp.plan());
  b.Connect(qs.y(), tqp.qdd());
  auto d = b.Build();
  Simulator sim(*d);
  sim.Initialize();
  EXPECT_LT((sim.context().Get(tqp.command()).tau - spy_tau).norm(), 1e-9 * spy_tau.norm());
}

}  // namespace
}  // namespace braver
