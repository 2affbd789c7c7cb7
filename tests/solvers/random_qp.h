#pragma once
// Test helpers for the QP solvers: seeded random problems shaped like the whole-body
// controller's QPs (feasible by construction, or infeasible by construction), and a KKT check.

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include <Eigen/Core>

#include "solvers/qp_problem.h"

namespace braver::testing {

inline constexpr double kInf = std::numeric_limits<double>::infinity();

inline Eigen::MatrixXd Gaussian(std::mt19937& rng, int rows, int cols) {
  std::normal_distribution<double> normal;
  Eigen::MatrixXd m(rows, cols);
  for (int j = 0; j < cols; ++j)
    for (int i = 0; i < rows; ++i) m(i, j) = normal(rng);
  return m;
}

inline double Uniform(std::mt19937& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

inline int UniformInt(std::mt19937& rng, int lo, int hi) {
  return std::uniform_int_distribution<int>(lo, hi)(rng);
}

/// A positive definite H = M M' / n + delta I with delta in [0.01, 1] (condition number up to
/// a few hundred), a cost pulling x away from the feasible point so that constraints bind.
inline void RandomCost(std::mt19937& rng, int n, QpProblem* p) {
  const Eigen::MatrixXd M = Gaussian(rng, n, n);
  p->H = M * M.transpose() / n;
  p->H.diagonal().array() += std::pow(10.0, Uniform(rng, -2.0, 0.0));
  p->g = Gaussian(rng, n, 1) * Uniform(rng, 1.0, 10.0);
}

/// Fills rows [first, first + count) of A_in with random rows (scaled by 10^U(-1, 1)) and bounds
/// around A_in x0: two-sided, one-sided, both infinite, or lower == upper (5 %).
inline void RandomRowsAround(std::mt19937& rng, const Eigen::VectorXd& x0, int first, int count,
                             QpProblem* p) {
  const int n = static_cast<int>(x0.size());
  for (int i = first; i < first + count; ++i) {
    p->A_in.row(i) = Gaussian(rng, 1, n) * std::pow(10.0, Uniform(rng, -1.0, 1.0));
    const double ax = p->A_in.row(i).dot(x0);
    const double kind = Uniform(rng, 0.0, 1.0);
    double lo = ax - Uniform(rng, 0.0, 1.0), up = ax + Uniform(rng, 0.0, 1.0);
    if (kind < 0.05) {
      lo = up = ax;
    } else if (kind < 0.35) {
      up = kInf;
    } else if (kind < 0.65) {
      lo = -kInf;
    } else if (kind < 0.68) {
      lo = -kInf;
      up = kInf;
    }
    p->lower(i) = lo;
    p->upper(i) = up;
  }
}

/// A feasible problem: pick x0, set b_eq = A_eq x0 and the bounds around A_in x0. Writes x0 to
/// *feasible_point if given.
inline QpProblem RandomFeasibleQp(std::mt19937& rng, int n, int n_eq, int n_in,
                                  Eigen::VectorXd* feasible_point = nullptr) {
  QpProblem p;
  p.Resize(n, n_eq, n_in);
  RandomCost(rng, n, &p);
  const Eigen::VectorXd x0 = Gaussian(rng, n, 1);
  if (feasible_point != nullptr) *feasible_point = x0;
  if (n_eq > 0) {
    p.A_eq = Gaussian(rng, n_eq, n);
    p.b_eq = p.A_eq * x0;
  }
  RandomRowsAround(rng, x0, 0, n_in, &p);
  return p;
}

/// Sizes like the controller's QPs: 6-40 variables, up to 6 equalities, n/2 to n + 10 rows.
inline QpProblem RandomControllerSizedQp(std::mt19937& rng) {
  const int n = UniformInt(rng, 6, 40);
  const int n_eq = UniformInt(rng, 0, std::min(6, n / 3));
  const int n_in = UniformInt(rng, n / 2, n + 10);
  return RandomFeasibleQp(rng, n, n_eq, n_in);
}

/// Moves a problem made by RandomFeasibleQp a little, keeping it feasible: the feasible point
/// x0 and the cost g take a random step of size `step`; b_eq and the bounds follow x0.
inline void Perturb(std::mt19937& rng, double step, Eigen::VectorXd* x0, QpProblem* p) {
  const Eigen::VectorXd dx = Gaussian(rng, static_cast<int>(x0->size()), 1) * step;
  *x0 += dx;
  p->g += Gaussian(rng, static_cast<int>(x0->size()), 1) * step;
  if (p->num_equalities() > 0) p->b_eq = p->A_eq * *x0;
  if (p->num_inequalities() > 0) {
    const Eigen::VectorXd shift = p->A_in * dx;
    p->lower += shift;  // infinite bounds stay infinite
    p->upper += shift;
  }
}

enum class InfeasibleKind {
  kContradictoryPair,      // lower <= a'x <= upper and bounds on -a'x that exclude it
  kEqualitiesVsBounds,     // a row that is a combination of the equalities, bounded away
  kFarkasCombination,      // a'_k x >= l_k for k rows, and -(sum w_k a_k)'x >= l beyond them
};

/// An infeasible problem of controller size: feasible random rows around x0 plus a few rows
/// that contradict each other (or the equalities) by a margin of at least 0.1.
inline QpProblem RandomInfeasibleQp(std::mt19937& rng, InfeasibleKind kind) {
  const int n = UniformInt(rng, 6, 40);
  const int n_eq = kind == InfeasibleKind::kEqualitiesVsBounds ? UniformInt(rng, 1, std::min(6, n / 3))
                                                                : UniformInt(rng, 0, std::min(6, n / 3));
  const int extra = kind == InfeasibleKind::kFarkasCombination ? 4 : 2;
  const int n_random = UniformInt(rng, n / 2, n);
  QpProblem p = RandomFeasibleQp(rng, n, n_eq, n_random + extra);
  const Eigen::VectorXd x0 = Gaussian(rng, n, 1);
  if (n_eq > 0) p.b_eq = p.A_eq * x0;
  RandomRowsAround(rng, x0, 0, n_random, &p);
  const double margin = Uniform(rng, 0.1, 1.0);
  const int r = n_random;
  switch (kind) {
    case InfeasibleKind::kContradictoryPair: {
      const Eigen::RowVectorXd a = Gaussian(rng, 1, n);
      const double c = a.dot(x0);
      p.A_in.row(r) = a;  // c + margin <= a'x <= c + margin + 1
      p.lower(r) = c + margin;
      p.upper(r) = c + margin + 1.0;
      p.A_in.row(r + 1) = -2.0 * a;  // -2a'x >= -2c, i.e. a'x <= c
      p.lower(r + 1) = -2.0 * c;
      p.upper(r + 1) = kInf;
      break;
    }
    case InfeasibleKind::kEqualitiesVsBounds: {
      const Eigen::VectorXd w = Gaussian(rng, n_eq, 1);
      p.A_in.row(r) = (p.A_eq.transpose() * w).transpose();  // a'x = w'b_eq on the equalities
      p.lower(r) = w.dot(p.b_eq) + margin;
      p.upper(r) = kInf;
      p.A_in.row(r + 1) = Gaussian(rng, 1, n);  // a harmless row
      p.lower(r + 1) = -kInf;
      p.upper(r + 1) = p.A_in.row(r + 1).dot(x0) + 1.0;
      break;
    }
    case InfeasibleKind::kFarkasCombination: {
      Eigen::RowVectorXd combination = Eigen::RowVectorXd::Zero(n);
      double bound_sum = 0.0;
      for (int k = 0; k < 3; ++k) {
        const Eigen::RowVectorXd a = Gaussian(rng, 1, n);
        const double w = Uniform(rng, 0.5, 2.0);
        const double l = a.dot(x0) - Uniform(rng, 0.0, 1.0);
        p.A_in.row(r + k) = a;  // a'x >= l
        p.lower(r + k) = l;
        p.upper(r + k) = kInf;
        combination += w * a;
        bound_sum += w * l;
      }
      p.A_in.row(r + 3) = -combination;  // -(sum w a)'x >= -(sum w l) + margin: impossible
      p.lower(r + 3) = -bound_sum + margin;
      p.upper(r + 3) = kInf;
      break;
    }
  }
  return p;
}

/// Worst violations of the KKT conditions of a QpProblem with the convention of QpSolver:
/// H x + g = A_eq' y_eq + A_in' y_in; y_in(i) >= 0 only where the lower bound is active and
/// <= 0 only where the upper bound is.
struct Kkt {
  double stationarity = 0.0;     // max |H x + g - A_eq' y_eq - A_in' y_in|
  double primal = 0.0;           // max violation of the equalities and bounds
  double complementarity = 0.0;  // max |y_i| * slack of the side its sign refers to
  double dual_sign = 0.0;        // max |y_i| on a side that has an infinite bound
};

inline Kkt CheckKkt(const QpProblem& p, const Eigen::VectorXd& x, const Eigen::VectorXd& y_eq,
                    const Eigen::VectorXd& y_in) {
  Kkt k;
  Eigen::VectorXd residual = p.H * x + p.g;
  if (p.num_equalities() > 0) residual -= p.A_eq.transpose() * y_eq;
  if (p.num_inequalities() > 0) residual -= p.A_in.transpose() * y_in;
  k.stationarity = residual.cwiseAbs().maxCoeff();
  if (p.num_equalities() > 0) k.primal = (p.A_eq * x - p.b_eq).cwiseAbs().maxCoeff();
  for (int i = 0; i < p.num_inequalities(); ++i) {
    const double ax = p.A_in.row(i).dot(x);
    k.primal = std::max({k.primal, p.lower(i) - ax, ax - p.upper(i)});
    const double y = y_in(i);
    if (y > 0.0) {
      if (std::isfinite(p.lower(i))) {
        k.complementarity = std::max(k.complementarity, y * std::abs(ax - p.lower(i)));
      } else {
        k.dual_sign = std::max(k.dual_sign, y);
      }
    } else if (y < 0.0) {
      if (std::isfinite(p.upper(i))) {
        k.complementarity = std::max(k.complementarity, -y * std::abs(p.upper(i) - ax));
      } else {
        k.dual_sign = std::max(k.dual_sign, -y);
      }
    }
  }
  return k;
}

}  // namespace braver::testing
