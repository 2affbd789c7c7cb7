#include "solvers/dense_qp_solver.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>

namespace braver {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Row norms below this are treated as zero rows (the row then only checks its bounds against 0).
constexpr double kTinyNorm = 1e-300;

// A plane rotation G = [c s; -s c] chosen so that G [a; b] = [h; 0], h = |(a, b)|.
struct Givens {
  double c = 1.0, s = 0.0, h = 0.0;
};

// sqrt(a^2 + b^2) rather than std::hypot (several times slower): the entries are norms of
// constraint rows in the metric of H^-1, far from overflow.
Givens MakeGivens(double a, double b) {
  const double h = std::sqrt(a * a + b * b);
  if (h == 0.0) return {};
  return {a / h, b / h, h};
}

// Columns i and j of m become c m_i + s m_j and -s m_i + c m_j.
void RotateColumns(Eigen::MatrixXd& m, int i, int j, const Givens& G) {
  double* ci = m.col(i).data();
  double* cj = m.col(j).data();
  for (Eigen::Index k = 0; k < m.rows(); ++k) {
    const double a = ci[k], b = cj[k];
    ci[k] = G.c * a + G.s * b;
    cj[k] = -G.s * a + G.c * b;
  }
}

}  // namespace

DenseQpSolver::DenseQpSolver() : DenseQpSolver(Options{}) {}

DenseQpSolver::DenseQpSolver(const Options& options) : options_(options) {
  message_.reserve(512);
}

void DenseQpSolver::Reserve(int n, int n_eq, int n_in) {
  if (n <= 0 || n_eq < 0 || n_in < 0) {
    throw std::invalid_argument("DenseQpSolver::Reserve: need n > 0, n_eq >= 0, n_in >= 0; got n = " +
                                std::to_string(n) + ", n_eq = " + std::to_string(n_eq) +
                                ", n_in = " + std::to_string(n_in));
  }
  n_ = n;
  n_eq_ = n_eq;
  n_in_ = n_in;
  L_.setZero(n, n);
  J_.setZero(n, n);
  R_.setZero(n, n);
  for (Eigen::VectorXd* v : {&x_, &u_, &d_, &z_, &r_, &normal_, &work_, &reflector_, &image_}) {
    v->setZero(n);
  }
  ax_.setZero(n_in);
  row_norm_.setZero(n_in);
  dual_eq_.setZero(n_eq);
  dual_in_.setZero(n_in);
  active_.assign(n, -1);
  row_active_.assign(n_in, 0);
  warm_set_.clear();
  warm_set_.reserve(n);
  message_.reserve(512);
}

QpStatus DenseQpSolver::Fail(QpStatus status, const char* message) {
  message_.assign(message);
  stats_.status = status;
  stats_.iterations = iterations_;
  return status;
}

void DenseQpSolver::LoadNormal(const QpProblem& p, int id) {
  if (IsEquality(id)) {
    normal_ = p.A_eq.row(id).transpose();
  } else if (IsUpperSide(id)) {
    normal_ = -p.A_in.row(RowOf(id)).transpose();
  } else {
    normal_ = p.A_in.row(RowOf(id)).transpose();
  }
  rhs_ = Rhs(p, id);
}

double DenseQpSolver::Rhs(const QpProblem& p, int id) const {
  if (IsEquality(id)) return p.b_eq(id);
  return IsUpperSide(id) ? -p.upper(RowOf(id)) : p.lower(RowOf(id));
}

// L L' = H + regularization I by the column-oriented Cholesky algorithm, then J = L^-T.
bool DenseQpSolver::Factorize(const QpProblem& p) {
  L_ = p.H;
  if (options_.regularization != 0.0) L_.diagonal().array() += options_.regularization;
  for (int j = 0; j < n_; ++j) {
    const int below = n_ - j;
    if (j > 0) {
      L_.col(j).tail(below).noalias() -= L_.block(j, 0, below, j) * L_.row(j).head(j).transpose();
    }
    const double pivot = L_(j, j);
    if (!(pivot > 0.0)) {
      char buffer[200];
      std::snprintf(buffer, sizeof(buffer),
                    "H + regularization * I is not positive definite (Cholesky pivot %d is %g); "
                    "DenseQpSolver needs a strictly convex H: set Options::regularization",
                    j, pivot);
      message_.assign(buffer);
      return false;
    }
    L_(j, j) = std::sqrt(pivot);
    L_.col(j).tail(below - 1) /= L_(j, j);
  }
  InvertTransposedFactor();
  return true;
}

// J = L^-T, upper triangular: column j solves L' J_j = e_j by back substitution,
// J(j, j) = 1 / L(j, j), J(i, j) = -L(i+1:j, i)' J(i+1:j, j) / L(i, i) for i = j-1, ..., 0
// (contiguous dot products in both column-major matrices: at these sizes, 6 to 40, faster than
// Eigen's blocked triangular solve with its packing).
void DenseQpSolver::InvertTransposedFactor() {
  J_.setZero();
  for (int j = 0; j < n_; ++j) {
    double* x = J_.col(j).data();
    x[j] = 1.0 / L_(j, j);
    for (int i = j - 1; i >= 0; --i) {
      const double* l = L_.col(i).data();
      double sum = 0.0;
      for (int k = i + 1; k <= j; ++k) sum += l[k] * x[k];
      x[i] = -sum / l[i];
    }
  }
}

void DenseQpSolver::ComputeRowNorms(const QpProblem& p) {
  for (int i = 0; i < n_in_; ++i) row_norm_(i) = p.A_in.row(i).norm();
}

// x = -H^-1 g = -J J' g, with no active constraint.
void DenseQpSolver::StartUnconstrained(const QpProblem& p) {
  work_.noalias() = J_.transpose() * p.g;
  x_.noalias() = J_ * work_;
  x_ = -x_;
  q_ = 0;
  q_eq_ = 0;
  std::fill(row_active_.begin(), row_active_.end(), 0);
}

// For the constraint in normal_: d = J' n and the dual direction r = R^-1 d1 (J1, J2: first q
// and last n - q columns of J).
void DenseQpSolver::ComputeStep() {
  d_.noalias() = J_.transpose() * normal_;
  r_.head(q_) = d_.head(q_);
  R_.topLeftCorner(q_, q_).triangularView<Eigen::Upper>().solveInPlace(r_.head(q_));
}

// The primal direction z = J2 d2 (only needed when StepIsPrimal()).
void DenseQpSolver::ComputePrimalDirection() {
  const int m = n_ - q_;
  z_.noalias() = J_.rightCols(m) * d_.tail(m);
}

// True if the constraint of the last ComputeStep() is independent of the active set.
bool DenseQpSolver::StepIsPrimal() const {
  const int m = n_ - q_;
  if (m == 0) return false;
  const double full = d_.norm();
  return full > 0.0 && d_.tail(m).norm() > options_.dependency_tolerance * full;
}

// The active inequality whose multiplier reaches zero first along -r: returns its position and
// the step length in *t1, or -1 and t1 = inf.
int DenseQpSolver::BlockingConstraint(double* t1) const {
  int blocking = -1;
  *t1 = kInf;
  for (int k = q_eq_; k < q_; ++k) {
    if (r_(k) > 0.0) {
      const double t = std::max(0.0, u_(k)) / r_(k);
      if (t < *t1) {
        *t1 = t;
        blocking = k;
      }
    }
  }
  return blocking;
}

// Appends the constraint whose d = J' n is in d_: a Householder reflection P of the last
// n - q columns of J (J2 <- J2 P, P d2 = alpha e_1) leaves only the first q + 1 entries of
// J' n nonzero, and they become the new column of R. One rank-1 update instead of n - q - 1
// plane rotations.
void DenseQpSolver::AddToActiveSet(int id, double multiplier) {
  const int m = n_ - q_;
  double diagonal = d_(q_);
  const double tail = m > 1 ? d_.tail(m - 1).squaredNorm() : 0.0;
  if (tail > 0.0) {
    const double norm = std::sqrt(d_(q_) * d_(q_) + tail);
    const double alpha = d_(q_) >= 0.0 ? -norm : norm;  // sign opposite to d2(0): no cancellation
    auto v = reflector_.head(m);
    v = d_.tail(m);
    v(0) -= alpha;
    image_.noalias() = J_.rightCols(m) * v;
    v *= 2.0 / v.squaredNorm();
    J_.rightCols(m).noalias() -= image_ * v.transpose();
    diagonal = alpha;
  }
  R_.col(q_).head(q_) = d_.head(q_);
  R_(q_, q_) = diagonal;
  active_[q_] = id;
  u_(q_) = multiplier;
  ++q_;
  if (IsEquality(id)) {
    ++q_eq_;
  } else {
    row_active_[RowOf(id)] = 1;
  }
}

// Removes the active inequality at `position`: shifts the later columns of R left and restores
// the triangle with rotations of neighbouring rows, applying the same rotations to J.
void DenseQpSolver::DropFromActiveSet(int position) {
  row_active_[RowOf(active_[position])] = 0;
  for (int k = position; k + 1 < q_; ++k) {
    R_.col(k).head(q_) = R_.col(k + 1).head(q_);
    u_(k) = u_(k + 1);
    active_[k] = active_[k + 1];
  }
  --q_;
  for (int j = position; j < q_; ++j) {
    const Givens G = MakeGivens(R_(j, j), R_(j + 1, j));
    R_(j, j) = G.h;
    R_(j + 1, j) = 0.0;
    for (int col = j + 1; col < q_; ++col) {
      const double a = R_(j, col), b = R_(j + 1, col);
      R_(j, col) = G.c * a + G.s * b;
      R_(j + 1, col) = -G.s * a + G.c * b;
    }
    RotateColumns(J_, j, j + 1, G);
  }
}

// Adds the equality rows with full primal steps. A row dependent on the earlier ones is skipped
// if consistent; returns false if it is inconsistent.
bool DenseQpSolver::AddEqualities(const QpProblem& p) {
  for (int i = 0; i < n_eq_; ++i) {
    LoadNormal(p, i);
    ComputeStep();
    const double residual = normal_.dot(x_) - rhs_;
    if (!StepIsPrimal()) {
      const double scale = normal_.norm() + std::abs(rhs_);
      if (std::abs(residual) > options_.feasibility_tolerance * std::max(scale, 1.0)) return false;
      continue;
    }
    const int m = n_ - q_;
    const double t = -residual / d_.tail(m).squaredNorm();
    ComputePrimalDirection();
    x_ += t * z_;
    u_.head(q_) -= t * r_.head(q_);
    AddToActiveSet(i, t);
  }
  return true;
}

// Minimizer and multipliers with the active constraints held as equalities. With J' N = [R; 0]
// and J' H J = I, write x = J y: then N' x = b gives y1 = R^-T b, stationarity gives
// y2 = -J2' g and u = R^-1 (y1 + J1' g).
void DenseQpSolver::SolveOnActiveSet(const QpProblem& p) {
  const int m = n_ - q_;
  work_.noalias() = J_.transpose() * p.g;
  for (int k = 0; k < q_; ++k) d_(k) = Rhs(p, active_[k]);
  R_.topLeftCorner(q_, q_).triangularView<Eigen::Upper>().transpose().solveInPlace(d_.head(q_));
  d_.tail(m) = -work_.tail(m);
  x_.noalias() = J_ * d_;
  u_.head(q_) = d_.head(q_) + work_.head(q_);
  R_.topLeftCorner(q_, q_).triangularView<Eigen::Upper>().solveInPlace(u_.head(q_));
}

// Re-imposes the last active set, then drops constraints with negative multipliers (most
// negative first) until the point is dual feasible.
void DenseQpSolver::WarmStart(const QpProblem& p) {
  for (int id : warm_set_) {
    if (q_ == n_) break;
    if (!std::isfinite(Rhs(p, id))) continue;
    LoadNormal(p, id);
    ComputeStep();
    if (StepIsPrimal()) AddToActiveSet(id, 0.0);
  }
  SolveOnActiveSet(p);
  while (true) {
    int most_negative = -1;
    double worst = 0.0;
    for (int k = q_eq_; k < q_; ++k) {
      if (u_(k) < worst) {
        worst = u_(k);
        most_negative = k;
      }
    }
    if (most_negative < 0) break;
    DropFromActiveSet(most_negative);
    ++iterations_;
    SolveOnActiveSet(p);
  }
  warm_start_constraints_ = q_ - q_eq_;
}

// The inactive side with the largest distance (residual / row norm) beyond tolerance, or -1.
int DenseQpSolver::MostViolated(const QpProblem& p) {
  if (n_in_ == 0) return -1;
  ax_.noalias() = p.A_in * x_;
  const double tol = options_.feasibility_tolerance;
  int worst_id = -1;
  double worst = 0.0;
  for (int i = 0; i < n_in_; ++i) {
    if (row_active_[i]) continue;
    const double norm = row_norm_(i);
    const double lo = p.lower(i), up = p.upper(i);
    const double below = lo - ax_(i), above = ax_(i) - up;  // -inf for an infinite side
    if (below > tol * (norm + std::abs(lo))) {
      const double distance = below / std::max(norm, kTinyNorm);
      if (distance > worst) {
        worst = distance;
        worst_id = n_eq_ + 2 * i;
      }
    } else if (above > tol * (norm + std::abs(up))) {
      const double distance = above / std::max(norm, kTinyNorm);
      if (distance > worst) {
        worst = distance;
        worst_id = n_eq_ + 2 * i + 1;
      }
    }
  }
  return worst_id;
}

// Goldfarb-Idnani steps 1-3: pick a violated constraint p, then take primal-dual steps along
// (z, -r) of length min(t1, t2), dropping the blocking constraint on partial steps, until p is
// added (t2 <= t1) or no step exists (infeasible).
QpStatus DenseQpSolver::RunDualActiveSet(const QpProblem& p) {
  while (true) {
    const int id = MostViolated(p);
    if (id < 0) return QpStatus::kSolved;
    double u_plus = 0.0;  // multiplier of the constraint being added
    while (true) {
      if (iterations_ >= options_.max_iterations) {
        return Fail(QpStatus::kMaxIterations, "iteration cap (Options::max_iterations) reached");
      }
      LoadNormal(p, id);
      ComputeStep();
      double t1 = kInf;
      const int blocking = BlockingConstraint(&t1);
      const bool primal = StepIsPrimal();
      if (!primal && blocking < 0) {
        return Fail(QpStatus::kInfeasible,
                    "infeasible: a violated inequality depends linearly on the active "
                    "constraints and no multiplier can absorb it");
      }
      ++iterations_;
      double t2 = kInf;
      if (primal) {
        const double slack = normal_.dot(x_) - rhs_;
        t2 = std::max(0.0, -slack) / d_.tail(n_ - q_).squaredNorm();
        ComputePrimalDirection();
        x_ += std::min(t1, t2) * z_;
      }
      const double t = std::min(t1, t2);
      u_.head(q_) -= t * r_.head(q_);
      u_plus += t;
      if (primal && t2 <= t1) {
        AddToActiveSet(id, u_plus);
        break;
      }
      DropFromActiveSet(blocking);
    }
  }
}

QpStatus DenseQpSolver::Solve(const QpProblem& problem, Eigen::VectorXd* x) {
  stats_ = QpSolveStats{};
  iterations_ = 0;
  warm_start_constraints_ = 0;
  if (x == nullptr) return Fail(QpStatus::kInvalidProblem, "DenseQpSolver::Solve: x is null");
  if (!problem.IsValid(&message_)) {
    stats_.status = QpStatus::kInvalidProblem;
    return stats_.status;
  }
  if (problem.num_variables() != n_ || problem.num_equalities() != n_eq_ ||
      problem.num_inequalities() != n_in_) {
    Reserve(problem.num_variables(), problem.num_equalities(), problem.num_inequalities());
  }
  message_.clear();
  if (!Factorize(problem)) {
    stats_.status = QpStatus::kInvalidProblem;
    return stats_.status;
  }
  ComputeRowNorms(problem);
  StartUnconstrained(problem);
  if (!AddEqualities(problem)) {
    return Fail(QpStatus::kInfeasible,
                "infeasible: linearly dependent equality rows have inconsistent right-hand sides");
  }
  if (options_.warm_start && !warm_set_.empty()) WarmStart(problem);
  const QpStatus status = RunDualActiveSet(problem);
  if (status != QpStatus::kSolved) return status;
  if (!x_.allFinite()) return Fail(QpStatus::kNumericalError, "the solution is not finite");
  Finish(problem, x);
  return QpStatus::kSolved;
}

void DenseQpSolver::Finish(const QpProblem& p, Eigen::VectorXd* x) {
  dual_eq_.setZero();
  dual_in_.setZero();
  warm_set_.clear();
  for (int k = 0; k < q_; ++k) {
    const int id = active_[k];
    if (IsEquality(id)) {
      dual_eq_(id) = u_(k);
    } else {
      dual_in_(RowOf(id)) += IsUpperSide(id) ? -u_(k) : u_(k);
      warm_set_.push_back(id);
    }
  }
  work_.noalias() = p.H * x_;
  stats_.status = QpStatus::kSolved;
  stats_.iterations = iterations_;
  stats_.active_constraints = q_;
  stats_.objective = 0.5 * x_.dot(work_) + p.g.dot(x_);
  if (x->size() != n_) x->resize(n_);
  *x = x_;
}

}  // namespace braver
