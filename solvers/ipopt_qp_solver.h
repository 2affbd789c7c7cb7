#pragma once

#include <memory>

#include <Eigen/Core>

#include "solvers/qp_problem.h"
#include "solvers/qp_solver.h"

namespace braver {

/// QpProblem solved by Ipopt (interior point, Waechter and Biegler, "On the implementation of
/// an interior-point filter line-search algorithm for large-scale nonlinear programming",
/// Math. Programming 106, 2006), through its TNLP interface. The reference backend that
/// DenseQpSolver is checked against, and a selectable backend where speed does not matter.
///
/// The QP is passed as an NLP with dense constraint Jacobian [A_eq; A_in], constraint bounds
/// [b_eq; lower] <= g(x) <= [b_eq; upper] (infinite bounds become Ipopt's +-1e20, i.e. none),
/// and the exact Hessian (lower triangle of H), declared constant. H need only be positive
/// semidefinite on the feasible set for the answer to be the global minimizer.
/// Ipopt runs quietly (print_level 0, no banner) with tol 1e-11 and bound_relax_factor 0 (by
/// default Ipopt relaxes each bound by 1e-8 max(1, |bound|)). On 1000 random controller-sized
/// QPs this agrees with DenseQpSolver to 3e-8 (max abs); tol 1e-10 gave 5e-7, from the
/// residual complementarity of the interior point on weakly active rows, for one iteration less.
///
/// Status mapping: Solve_Succeeded and Solved_To_Acceptable_Level -> kSolved;
/// Infeasible_Problem_Detected -> kInfeasible; maximum iterations or CPU time -> kMaxIterations;
/// invalid problem definition, too few degrees of freedom, invalid option -> kInvalidProblem;
/// everything else -> kNumericalError. message() names Ipopt's status on failure.
/// stats().iterations is Ipopt's iteration count.
///
/// Cost: a few milliseconds per small QP (about 0.5 ms of fixed overhead per iteration, see
/// shared/TOOLCHAIN.md), and it allocates on every Solve(): not for the 500 Hz loop.
/// The Ipopt headers stay in ipopt_qp_solver.cc.
class IpoptQpSolver final : public QpSolver {
 public:
  struct Options {
    double tolerance = 1e-11;   ///< Ipopt "tol" (scaled NLP error).
    int max_iterations = 3000;  ///< Ipopt "max_iter".
    int print_level = 0;        ///< Ipopt "print_level" (0: quiet, 5: Ipopt's default).
  };

  IpoptQpSolver();
  explicit IpoptQpSolver(const Options& options);
  ~IpoptQpSolver() override;
  IpoptQpSolver(const IpoptQpSolver&) = delete;
  IpoptQpSolver& operator=(const IpoptQpSolver&) = delete;

  QpStatus Solve(const QpProblem& problem, Eigen::VectorXd* x) override;
  const char* name() const override { return "ipopt"; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace braver
