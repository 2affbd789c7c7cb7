#pragma once

#include <vector>

#include <Eigen/Core>

#include "solvers/qp_problem.h"
#include "solvers/qp_solver.h"

namespace braver {

/// Dense, allocation-free QP solver for small strictly convex problems (the whole-body
/// controller's 6-40 variable QPs at 500 Hz).
///
/// Problem (QpProblem): minimize 1/2 x'Hx + g'x  s.t.  A_eq x = b_eq,  lower <= A_in x <= upper,
/// with H + regularization * I positive definite (otherwise Solve() returns kInvalidProblem).
///
/// Algorithm: the dual active-set method of Goldfarb and Idnani ("A numerically stable dual
/// method for solving strictly convex quadratic programs", Math. Programming 27, 1983), the
/// method of QuadProg++ and eiquadprog, written here from the paper on Eigen. It starts from the
/// unconstrained minimizer x = -H^-1 g, adds the equality rows, then repeatedly adds the most
/// violated inequality (distance of x to the row's hyperplane), dropping constraints whose
/// multipliers would turn negative, so that every iterate is dual feasible and the minimizer of
/// the objective on its active set. It keeps J = L^-T Q and R with J' N = [R; 0] (H = L L',
/// N the active normals) and updates them in O(n^2) per change: a Householder reflection of
/// the inactive columns of J to add a constraint, plane rotations to drop one. A two-sided row
/// is handled natively as two half-spaces (a'x >= lower and -a'x >= -upper) of which at most
/// one is active; infinite sides are never considered.
///
/// Terminates with:
///  - kSolved when no row is violated by more than feasibility_tolerance * (|a| + |bound|);
///  - kInfeasible when a violated constraint can be added neither by a primal step (it depends
///    linearly on the active set) nor by a dual step (no active multiplier limits the step):
///    this is a certificate of infeasibility; also when dependent equalities are inconsistent;
///  - kMaxIterations after options.max_iterations active-set changes;
///  - kNumericalError if the result is not finite.
/// Linearly dependent but consistent equality rows are skipped.
///
/// Warm start (on by default): the next Solve() of a problem of the same size first imposes the
/// inequality constraints active at the last solution (as equalities, skipping dependent ones),
/// computes the minimizer and multipliers on that set, drops constraints with negative
/// multipliers until the point is dual feasible, and runs the method from there. Any dual
/// feasible start leads to the same unique minimizer, so this changes only the work done.
///
/// stats().iterations counts active-set changes: additions and drops of the dual method, plus
/// the drops of the warm start. The re-imposition of the previous set is not counted as
/// iterations (it needs no constraint scan): see warm_start_constraints().
///
/// Memory: Reserve(n, n_eq, n_in) (or the first Solve() of a size) allocates everything;
/// later Solve() calls of the same size allocate nothing (a test counts operator new and
/// malloc, which Eigen uses).
/// Cost: O(n^3) per Solve() for the factorization of H, then O(n^2 + n_in n) per iteration.
/// Measured (tests/bench/bench_qp): about 1 us for the 6-variable contact QP and 15-20 us for
/// the 30-variable torque QP, against milliseconds for Ipopt.
/// Units and scaling are the caller's; tolerances are relative to row norms and bounds.
class DenseQpSolver final : public QpSolver {
 public:
  struct Options {
    /// Cap on active-set changes per Solve(); kMaxIterations beyond it.
    int max_iterations = 1000;
    /// Start from the active set of the last solution of a problem of the same size.
    bool warm_start = true;
    /// A row is violated if its residual exceeds this times (|a_i| + |bound|).
    double feasibility_tolerance = 1e-9;
    /// A constraint is linearly dependent on the active set if the part of J'a outside the
    /// active span is below this fraction of |J'a|.
    double dependency_tolerance = 1e-10;
    /// Added to the diagonal of H before factorizing (0 by default). Makes a positive
    /// semidefinite H usable, at the price of solving a slightly different problem: the
    /// solution moves by about regularization * |x| / lambda_min(H + regularization I).
    double regularization = 0.0;
  };

  DenseQpSolver();
  explicit DenseQpSolver(const Options& options);

  /// Sizes all workspace for n variables, n_eq equality rows and n_in inequality rows and
  /// forgets the warm start. Throws std::invalid_argument if n <= 0 or a count is negative.
  void Reserve(int n, int n_eq, int n_in);

  QpStatus Solve(const QpProblem& problem, Eigen::VectorXd* x) override;
  const char* name() const override { return "dense_goldfarb_idnani"; }

  const Options& options() const { return options_; }
  void set_options(const Options& options) { options_ = options; }
  /// Forgets the last active set: the next Solve() starts cold.
  void ResetWarmStart() { warm_set_.clear(); }
  /// Number of constraints of the previous active set that the last Solve() kept at its start.
  int warm_start_constraints() const { return warm_start_constraints_; }

 private:
  // Constraint ids: [0, n_eq) are equality rows; n_eq + 2 i is "row i >= lower(i)",
  // n_eq + 2 i + 1 is "row i <= upper(i)". Each is written n'x >= b (or = b) with normal n.
  bool IsEquality(int id) const { return id < n_eq_; }
  int RowOf(int id) const { return (id - n_eq_) / 2; }
  bool IsUpperSide(int id) const { return ((id - n_eq_) & 1) != 0; }
  void LoadNormal(const QpProblem& p, int id);  // writes normal_ and returns rhs in rhs_
  double Rhs(const QpProblem& p, int id) const;

  QpStatus Fail(QpStatus status, const char* message);
  bool Factorize(const QpProblem& p);
  void InvertTransposedFactor();
  void ComputeRowNorms(const QpProblem& p);
  void StartUnconstrained(const QpProblem& p);
  bool AddEqualities(const QpProblem& p);
  void WarmStart(const QpProblem& p);
  QpStatus RunDualActiveSet(const QpProblem& p);
  int MostViolated(const QpProblem& p);
  void ComputeStep();
  void ComputePrimalDirection();
  bool StepIsPrimal() const;
  int BlockingConstraint(double* t1) const;
  void AddToActiveSet(int id, double multiplier);
  void DropFromActiveSet(int position);
  void SolveOnActiveSet(const QpProblem& p);
  void Finish(const QpProblem& p, Eigen::VectorXd* x);

  Options options_;
  int n_ = 0, n_eq_ = 0, n_in_ = 0;
  int q_ = 0;      // number of active constraints
  int q_eq_ = 0;   // of which equalities (always the first q_eq_)
  int iterations_ = 0;
  int warm_start_constraints_ = 0;

  Eigen::MatrixXd L_;  // Cholesky factor of H + regularization I (lower)
  Eigen::MatrixXd J_;  // L^-T Q; first q_ columns span the active normals
  Eigen::MatrixXd R_;  // leading q_ x q_ block upper triangular, J1' N = R
  Eigen::VectorXd x_, u_, d_, z_, r_, normal_, work_, ax_, row_norm_;
  Eigen::VectorXd reflector_, image_;  // Householder vector and J2 times it
  double rhs_ = 0.0;
  std::vector<int> active_;       // ids of the active constraints, size n_ (first q_ used)
  std::vector<char> row_active_;  // per inequality row: is one of its sides active
  std::vector<int> warm_set_;     // inequality ids active at the last solution
};

}  // namespace braver
