#include "solvers/qp_problem.h"

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace braver {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::string Shape(const Eigen::MatrixXd& m) {
  return std::to_string(m.rows()) + " x " + std::to_string(m.cols());
}

// Writes `message` to `error` (if given) and returns false, so checks read `return Fail(...)`.
bool Fail(std::string* error, const std::string& message) {
  if (error != nullptr) *error = "QpProblem: " + message;
  return false;
}

std::string Sizes(const QpProblem& p) {
  return " (n = g.size() = " + std::to_string(p.g.size()) + ", n_eq = b_eq.size() = " +
         std::to_string(p.b_eq.size()) + ", n_in = lower.size() = " +
         std::to_string(p.lower.size()) + ")";
}

bool CheckDimensions(const QpProblem& p, std::string* error) {
  const Eigen::Index n = p.g.size(), n_eq = p.b_eq.size(), n_in = p.lower.size();
  if (n == 0) return Fail(error, "g is empty: a problem needs at least one variable" + Sizes(p));
  if (p.H.rows() != n || p.H.cols() != n)
    return Fail(error, "H is " + Shape(p.H) + ", expected n x n" + Sizes(p));
  if (p.A_eq.rows() != n_eq || (n_eq > 0 && p.A_eq.cols() != n))
    return Fail(error, "A_eq is " + Shape(p.A_eq) + ", expected n_eq x n" + Sizes(p));
  if (p.upper.size() != n_in)
    return Fail(error, "upper has size " + std::to_string(p.upper.size()) +
                           ", expected n_in" + Sizes(p));
  if (p.A_in.rows() != n_in || (n_in > 0 && p.A_in.cols() != n))
    return Fail(error, "A_in is " + Shape(p.A_in) + ", expected n_in x n" + Sizes(p));
  return true;
}

// Checks that every entry of `m` is finite; names the first bad entry.
bool CheckFinite(const Eigen::MatrixXd& m, const char* name, std::string* error) {
  if (m.allFinite()) return true;
  for (Eigen::Index j = 0; j < m.cols(); ++j) {
    for (Eigen::Index i = 0; i < m.rows(); ++i) {
      if (!std::isfinite(m(i, j))) {
        std::ostringstream os;
        os << name << "(" << i << ", " << j << ") = " << m(i, j) << " is not finite";
        return Fail(error, os.str());
      }
    }
  }
  return true;
}

bool CheckFinite(const Eigen::VectorXd& v, const char* name, std::string* error) {
  if (v.allFinite()) return true;
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v(i))) {
      std::ostringstream os;
      os << name << "(" << i << ") = " << v(i) << " is not finite";
      return Fail(error, os.str());
    }
  }
  return true;
}

bool CheckSymmetric(const Eigen::MatrixXd& H, std::string* error) {
  const double tol = QpProblem::kSymmetryTolerance * std::max(1.0, H.cwiseAbs().maxCoeff());
  for (Eigen::Index j = 0; j < H.cols(); ++j) {
    for (Eigen::Index i = j + 1; i < H.rows(); ++i) {
      if (std::abs(H(i, j) - H(j, i)) > tol) {
        std::ostringstream os;
        os.precision(17);
        os << "H is not symmetric: H(" << i << ", " << j << ") = " << H(i, j) << " but H(" << j
           << ", " << i << ") = " << H(j, i) << " (symmetrize with H = (H + H')/2)";
        return Fail(error, os.str());
      }
    }
  }
  return true;
}

bool BoundsMessage(const QpProblem& p, Eigen::Index i, const char* what, std::string* error) {
  std::ostringstream os;
  os << "row " << i << " of A_in has lower = " << p.lower(i) << ", upper = " << p.upper(i)
     << ": " << what;
  return Fail(error, os.str());
}

bool CheckBounds(const QpProblem& p, std::string* error) {
  for (Eigen::Index i = 0; i < p.lower.size(); ++i) {
    const double lo = p.lower(i), up = p.upper(i);
    if (std::isnan(lo) || std::isnan(up))
      return BoundsMessage(p, i, "a bound is NaN (use +-infinity for no bound)", error);
    if (lo > up) return BoundsMessage(p, i, "lower > upper", error);
    if (lo == kInf || up == -kInf)
      return BoundsMessage(p, i, "no finite x can meet an infinite bound on that side", error);
  }
  return true;
}

}  // namespace

void QpProblem::Resize(int n, int n_eq, int n_in) {
  if (n <= 0 || n_eq < 0 || n_in < 0) {
    throw std::invalid_argument("QpProblem::Resize: need n > 0, n_eq >= 0, n_in >= 0; got n = " +
                                std::to_string(n) + ", n_eq = " + std::to_string(n_eq) +
                                ", n_in = " + std::to_string(n_in));
  }
  H.setIdentity(n, n);
  g.setZero(n);
  A_eq.setZero(n_eq, n);
  b_eq.setZero(n_eq);
  A_in.setZero(n_in, n);
  lower.setConstant(n_in, -kInf);
  upper.setConstant(n_in, kInf);
}

bool QpProblem::IsValid(std::string* error) const {
  return CheckDimensions(*this, error) && CheckFinite(H, "H", error) &&
         CheckFinite(g, "g", error) && CheckFinite(A_eq, "A_eq", error) &&
         CheckFinite(b_eq, "b_eq", error) && CheckFinite(A_in, "A_in", error) &&
         CheckSymmetric(H, error) && CheckBounds(*this, error);
}

void QpProblem::Validate() const {
  std::string error;
  if (!IsValid(&error)) throw std::invalid_argument(error);
}

}  // namespace braver
