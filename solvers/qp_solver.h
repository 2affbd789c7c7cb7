#pragma once

#include <string>

#include <Eigen/Core>

#include "solvers/qp_problem.h"

namespace braver {

/// Outcome of QpSolver::Solve().
enum class QpStatus {
  kSolved,          ///< x is the minimizer, finite, within the solver's tolerances.
  kInfeasible,      ///< No x satisfies the constraints (detected, not guessed).
  kMaxIterations,   ///< The iteration cap was hit before convergence.
  kNumericalError,  ///< The solver broke down (ill conditioning, non-finite numbers, ...).
  kInvalidProblem,  ///< The problem is malformed (see QpProblem::IsValid) or not supported.
};

/// "solved", "infeasible", "max_iterations", "numerical_error", "invalid_problem".
const char* ToString(QpStatus status);

/// What the last Solve() did.
struct QpSolveStats {
  QpStatus status = QpStatus::kInvalidProblem;  ///< Status of the last Solve() (same as returned).
  int iterations = 0;        ///< Backend-specific count, see each backend's class comment.
  int active_constraints = 0;  ///< Constraints active at the solution, if the backend knows.
  double objective = 0.0;    ///< 1/2 x'Hx + g'x at the returned x (valid when kSolved).
};

/// Interface of a dense QP backend for the problem of QpProblem.
///
/// Contract of Solve(problem, x):
///  - returns kSolved only with a finite x; then x is resized to n if needed and overwritten;
///  - on any other status x is left unchanged (the caller can keep its last good command);
///  - never throws for a malformed problem: returns kInvalidProblem and message() names the
///    wrong field;
///  - after kSolved, dual_eq() and dual_in() hold multipliers with the convention
///        H x + g = A_eq' y_eq + A_in' y_in,
///    y_in(i) >= 0 where the lower bound of row i is active, <= 0 where the upper bound is,
///    0 where the row is inactive.
/// A solver object is not thread safe; use one per thread.
class QpSolver {
 public:
  virtual ~QpSolver() = default;

  virtual QpStatus Solve(const QpProblem& problem, Eigen::VectorXd* x) = 0;

  /// Short backend name, for logs and benchmarks ("dense_goldfarb_idnani", "ipopt").
  virtual const char* name() const = 0;

  const QpSolveStats& stats() const { return stats_; }
  /// Why the last Solve() did not return kSolved (empty after kSolved).
  const std::string& message() const { return message_; }
  /// Multipliers of the equality rows after kSolved (see the class comment for the sign).
  const Eigen::VectorXd& dual_eq() const { return dual_eq_; }
  /// Multipliers of the inequality rows after kSolved (see the class comment for the sign).
  const Eigen::VectorXd& dual_in() const { return dual_in_; }

 protected:
  QpSolveStats stats_;
  std::string message_;
  Eigen::VectorXd dual_eq_;
  Eigen::VectorXd dual_in_;
};

}  // namespace braver
