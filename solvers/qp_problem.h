#pragma once

#include <string>

#include <Eigen/Core>

namespace braver {

/// A dense convex quadratic program
///
///     minimize    1/2 x' H x + g' x
///     subject to  A_eq x  = b_eq
///                 lower <= A_in x <= upper
///
/// with x in R^n, H (n x n, symmetric), A_eq (n_eq x n) and A_in (n_in x n). A one-sided row
/// uses -infinity for `lower` or +infinity for `upper`; a row with lower == upper is an equality
/// written as an inequality (allowed). A solver backend may require more (DenseQpSolver needs H
/// positive definite); Validate() checks only what every backend needs.
///
/// The struct is plain data: fill it directly, or call Resize() once and overwrite the entries
/// every control tick (Resize() allocates; writing entries does not).
struct QpProblem {
  Eigen::MatrixXd H;     ///< n x n Hessian, symmetric.
  Eigen::VectorXd g;     ///< n linear cost.
  Eigen::MatrixXd A_eq;  ///< n_eq x n equality rows.
  Eigen::VectorXd b_eq;  ///< n_eq right-hand side.
  Eigen::MatrixXd A_in;  ///< n_in x n inequality rows.
  Eigen::VectorXd lower; ///< n_in lower bounds (may be -inf).
  Eigen::VectorXd upper; ///< n_in upper bounds (may be +inf).

  /// Sizes every field for n variables, n_eq equality rows and n_in inequality rows, and sets
  /// the problem to "minimize 1/2 |x|^2, no constraints": H = I, g = 0, A_eq = 0, b_eq = 0,
  /// A_in = 0, lower = -inf, upper = +inf.
  void Resize(int n, int n_eq, int n_in);

  int num_variables() const { return static_cast<int>(g.size()); }
  int num_equalities() const { return static_cast<int>(b_eq.size()); }
  int num_inequalities() const { return static_cast<int>(lower.size()); }

  /// Throws std::invalid_argument naming the first wrong field, its size or the offending entry,
  /// and how to fix it. See IsValid() for the checks.
  void Validate() const;

  /// Non-throwing form of Validate(): returns true if the problem is well formed; otherwise
  /// returns false and, if `error` is not null, writes the message there. It allocates nothing
  /// when the problem is valid. Checks, in order:
  ///  - dimensions: H is n x n, A_eq is n_eq x n, A_in and the bounds have n_in rows, with
  ///    n = g.size(), n_eq = b_eq.size(), n_in = lower.size();
  ///  - H, g, A_eq, b_eq, A_in are finite (no NaN, no infinity);
  ///  - H is symmetric: |H(i,j) - H(j,i)| <= kSymmetryTolerance * max(1, max |H|);
  ///  - lower and upper are not NaN, lower <= upper, lower != +inf and upper != -inf.
  bool IsValid(std::string* error) const;

  /// Relative tolerance of the symmetry check on H.
  static constexpr double kSymmetryTolerance = 1e-10;
};

}  // namespace braver
