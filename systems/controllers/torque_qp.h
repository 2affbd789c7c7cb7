#pragma once
// TorqueQp: the paper's final torque optimization (eq. 29). Given the whole-body planner's
// q_ddot^d and the trunk planner's F*, it finds small corrections delta = [dF, dq_ddot] and
// slacks zeta = [eps, eta] such that the floating-base dynamics hold exactly:
//   min  ||W*_com,d - W_com||^2_W1 + ||q_ddot^d - q_ddot||^2_W2 + ||zeta||^2_W3
//   s.t. S_f (M q_ddot + h) = S_f J_st' F                       (6 floating-base rows of eq. 1)
//        eps_i = J_st,i q_ddot + J_st,i_dot v                  (relaxed stance: foot acceleration)
//        -eta_j <= J_sw,j (q_ddot - q_ddot^d) <= eta_j         (relaxed swing tracking)
//        friction pyramid and 0 <= Fz <= Fz_max on F = F* + dF
// with q_ddot = q_ddot^d + dq_ddot. The wrench term is taken in the floating-base coordinates:
// S_f J_st' (F* - F) = -S_f J_st' dF, i.e. [moment about the torso origin; force] in v order
// (the same wrench as eq. 29's up to the change of reference point; w1 weighs it per row).
// Then tau^cmd = S_j (M q_ddot + h - J_st' F): the joint rows of eq. 1.
// The stance slack is eliminated: with c = J_st q_ddot^d + J_st_dot v, eps = J_st dq_ddot + c,
// so ||eps||^2_W3 adds w_eps J_st' J_st to the dq_ddot block of the Hessian and w_eps J_st' c to
// the gradient (the same minimizer as with eps as variables and its equality rows).
// Variables x = [dF (3 n_st), dq_ddot (12), eta (3 n_sw)]: 18 in double and in single support;
// 6 equalities and 5 n_st + 6 n_sw inequality rows; one preallocated problem per contact set,
// solved by the dense active-set solver (or any QpSolver). A failed solve keeps the last good
// tau^cmd and counts the failure; tau^cmd is never NaN. With the reference path on
// (reference_path.h) eps stays in x after dq_ddot, with its 3 n_st equality rows (24/21
// variables, the formulation before issue 18).
//
// Ports: inputs model ModelView, gait GaitState, plan ContactPlan (F*), qdd Vector<12>
//        (q_ddot^d); output command JointCommand (tau^cmd, N m; failures).
#include <functional>
#include <memory>
#include <string>

#include "solvers/qp_solver.h"
#include "systems/controllers/controller_types.h"
#include "systems/controllers/robot_model_block.h"
#include "systems/framework/context.h"
#include "systems/framework/system.h"

namespace braver {

struct TorqueQpConfig {
  Vector6d w1 = Vector6d::Constant(1.0);                       // floating-base wrench weights
  double w_force = 1e-3;                                        // regularization of dF
  Vector12d w2 = (Vector12d() << Vector6d::Constant(10.0), Vector6d::Constant(0.1)).finished();  // dq_ddot
  double w_eps = 1e3;                                           // stance-foot acceleration slack
  double w_eta = 10.0;                                          // swing-foot slack
  double mu = 0.6;
  double fz_max = 300.0;                                        // N
};

class TorqueQp final : public System {
 public:
  // `make_solver` makes one solver per contact set and context (dense by default).
  using SolverFactory = std::function<std::unique_ptr<QpSolver>()>;
  TorqueQp(std::string name, const TorqueQpConfig& config, double period_s, SolverFactory make_solver = nullptr);
  std::string kind() const override { return "TorqueQP"; }
  InputPort<ModelView> model() const { return model_; }
  InputPort<GaitState> gait() const { return gait_; }
  InputPort<ContactPlan> plan() const { return plan_; }
  InputPort<Vector12d> qdd() const { return qdd_; }
  OutputPort<JointCommand> command() const { return command_; }
  void Update(Context& ctx) const override;
  // The QP of the last computed command in `ctx` (for benchmarks and checks), or nullptr.
  const QpProblem* last_problem(const Context& ctx) const;

 private:
  struct Work {
    QpProblem problem[4];
    std::unique_ptr<QpSolver> solver[4];
    Eigen::VectorXd x[4];
    int last_mask = 0;
  };
  void CalcCommand(const Context& ctx, JointCommand* out) const;

  TorqueQpConfig config_;
  SolverFactory make_solver_;
  InputPort<ModelView> model_;
  InputPort<GaitState> gait_;
  InputPort<ContactPlan> plan_;
  InputPort<Vector12d> qdd_;
  OutputPort<JointCommand> command_;
  StateIndex<JointCommand> last_;
  StateIndex<Work> work_;
};

}  // namespace braver
