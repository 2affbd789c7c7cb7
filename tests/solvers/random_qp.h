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

/// Skew matrix of r: Skew(r) f = r x f.
inline Eigen::Matrix3d Skew(const Eigen::Vector3d& r) {
  Eigen::Matrix3d S;
  S << 0, -r.z(), r.y(), r.z(), 0, -r.x(), -r.y(), r.x(), 0;
  return S;
}

/// Friction pyramid and normal-force rows for the 3 forces starting at column `col`:
/// fx -+ mu fz and fy -+ mu fz on the right side of 0, fz_min <= fz <= fz_max. Five rows.
inline void FrictionRows(int col, double mu, double fz_min, double fz_max, int* row,
                         QpProblem* p) {
  for (int axis = 0; axis < 2; ++axis) {
    for (double sign : {-1.0, 1.0}) {  // sign = -1: fx - mu fz <= 0; +1: fx + mu fz >= 0
      p->A_in(*row, col + axis) = 1.0;
      p->A_in(*row, col + 2) = sign * mu;
      p->lower(*row) = sign < 0 ? -kInf : 0.0;
      p->upper(*row) = sign < 0 ? 0.0 : kInf;
      ++*row;
    }
  }
  p->A_in(*row, col + 2) = 1.0;
  p->lower(*row) = fz_min;
  p->upper(*row) = fz_max;
  ++*row;
}

/// The trunk planner's force distribution QP (6 variables: two feet x 3 world-frame forces, N):
/// minimize |G f - w_des|^2_S + alpha |f|^2, G = [I I; [p1]x [p2]x] mapping foot forces to the
/// wrench about the CoM, w_des = (m (a_des + g), tau_des); friction pyramids (mu) and normal
/// force bounds: 10 rows. Random mass, feet, friction and demand, some beyond friction.
inline QpProblem ContactQp(std::mt19937& rng) {
  const double mass = Uniform(rng, 8.0, 15.0), mu = Uniform(rng, 0.4, 1.0);
  Eigen::Matrix<double, 6, 6> G;
  for (int foot = 0; foot < 2; ++foot) {
    const double side = foot == 0 ? 1.0 : -1.0;
    const Eigen::Vector3d r(Uniform(rng, -0.1, 0.1), side * Uniform(rng, 0.05, 0.15),
                            -Uniform(rng, 0.4, 0.6));
    G.block<3, 3>(0, 3 * foot).setIdentity();
    G.block<3, 3>(3, 3 * foot) = Skew(r);
  }
  Eigen::Matrix<double, 6, 1> w_des;
  w_des << mass * Uniform(rng, -6.0, 6.0), mass * Uniform(rng, -6.0, 6.0),
      mass * (9.81 + Uniform(rng, -3.0, 3.0)), Uniform(rng, -5.0, 5.0), Uniform(rng, -5.0, 5.0),
      Uniform(rng, -2.0, 2.0);
  Eigen::Matrix<double, 6, 1> S;
  S << 1, 1, 1, 10, 10, 10;
  QpProblem p;
  p.Resize(6, 0, 10);
  p.H = G.transpose() * S.asDiagonal() * G;
  p.H.diagonal().array() += 1e-3;
  p.g = -G.transpose() * S.asDiagonal() * w_des;
  int row = 0;
  for (int foot = 0; foot < 2; ++foot) FrictionRows(3 * foot, mu, 5.0, 400.0, &row, &p);
  return p;
}

/// A torque QP of the whole-body controller's shape (30 variables: joint-space accelerations
/// qdd (12: 6 floating base + 6 joints), contact forces f (6), slacks d (12)). Equalities (6):
/// floating-base rows of M qdd + h = J' f. Inequalities (22): joint torques
/// tau = M_j qdd + h_j - J_j' f within +-tau_max (6), friction pyramids and normal bounds (10),
/// relaxed contact constraints |J qdd + Jdot v - d_c| <= eps (6). Cost: weighted acceleration
/// tracking, force regularization, slack penalties and a swing task J_s qdd - d_s = a_s.
/// Random SPD M, Jacobians and targets, feasible by construction (h and Jdot v are chosen so
/// that a random admissible point satisfies every row).
inline QpProblem TorqueQp(std::mt19937& rng) {
  constexpr int nv = 12, nf = 6, nd = 12, n = nv + nf + nd;
  const Eigen::MatrixXd B = Gaussian(rng, nv, nv);
  const Eigen::MatrixXd M = B * B.transpose() / nv + Eigen::MatrixXd::Identity(nv, nv);
  const Eigen::MatrixXd Jc = Gaussian(rng, nf, nv), Js = Gaussian(rng, 6, nv);
  const double mu = Uniform(rng, 0.4, 1.0), tau_max = 30.0, eps = 0.05;
  // An admissible point: forces inside the pyramid, torques within half the limits.
  const Eigen::VectorXd qdd0 = Gaussian(rng, nv, 1);
  Eigen::VectorXd f0(nf);
  for (int foot = 0; foot < 2; ++foot) {
    const double fz = Uniform(rng, 20.0, 200.0);
    f0.segment<3>(3 * foot) << Uniform(rng, -0.5, 0.5) * mu * fz,
        Uniform(rng, -0.5, 0.5) * mu * fz, fz;
  }
  Eigen::VectorXd tau0(6);
  for (int j = 0; j < 6; ++j) tau0(j) = Uniform(rng, -0.5, 0.5) * tau_max;
  Eigen::VectorXd h(nv);
  const Eigen::VectorXd jtf = Jc.transpose() * f0;
  h.head(6) = jtf.head(6) - M.topRows(6) * qdd0;
  h.tail(6) = tau0 + jtf.tail(6) - M.bottomRows(6) * qdd0;
  const Eigen::VectorXd jdot_v = -Jc * qdd0;

  QpProblem p;
  p.Resize(n, 6, 22);
  p.A_eq.leftCols(nv) = M.topRows(6);
  p.A_eq.middleCols(nv, nf) = -Jc.transpose().topRows(6);
  p.b_eq = -h.head(6);
  int row = 0;
  p.A_in.block(0, 0, 6, nv) = M.bottomRows(6);
  p.A_in.block(0, nv, 6, nf) = -Jc.transpose().bottomRows(6);
  p.lower.head(6).setConstant(-tau_max);
  p.upper.head(6).setConstant(tau_max);
  p.lower.head(6) -= h.tail(6);
  p.upper.head(6) -= h.tail(6);
  row = 6;
  for (int foot = 0; foot < 2; ++foot) FrictionRows(nv + 3 * foot, mu, 5.0, 400.0, &row, &p);
  p.A_in.block(row, 0, 6, nv) = Jc;
  p.A_in.block(row, nv + nf, 6, 6) = -Eigen::MatrixXd::Identity(6, 6);
  p.lower.segment(row, 6).setConstant(-eps);
  p.upper.segment(row, 6).setConstant(eps);
  p.lower.segment(row, 6) -= jdot_v;
  p.upper.segment(row, 6) -= jdot_v;

  // Cost: sum of |A_k x - b_k|^2_{w_k}, accumulated as H = sum A' W A, g = -sum A' W b.
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(nv + nf + nd + 6, n);
  Eigen::VectorXd b = Eigen::VectorXd::Zero(A.rows()), w(A.rows());
  A.topLeftCorner(nv, nv).setIdentity();  // qdd - qdd_des
  b.head(nv) = Gaussian(rng, nv, 1) * 3.0;
  w.head(nv).setConstant(1.0);
  A.block(nv, nv, nf, nf).setIdentity();  // f - f_des (support the weight)
  b.segment(nv, nf) << 0, 0, 60, 0, 0, 60;
  w.segment(nv, nf).setConstant(1e-3);
  A.block(nv + nf, nv + nf, nd, nd).setIdentity();  // slacks
  w.segment(nv + nf, nd).setConstant(100.0);
  A.block(nv + nf + nd, 0, 6, nv) = Js;  // swing task J_s qdd - d_s = a_s
  A.block(nv + nf + nd, nv + nf + 6, 6, 6) = -Eigen::MatrixXd::Identity(6, 6);
  b.tail(6) = Gaussian(rng, 6, 1) * 5.0;
  w.tail(6).setConstant(10.0);
  p.H = A.transpose() * w.asDiagonal() * A;
  p.H.diagonal().array() += 1e-6;
  p.g = -A.transpose() * w.asDiagonal() * b;
  return p;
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
