#include "systems/controllers/task_algebra.h"

#include <Eigen/Eigenvalues>

namespace braver {

void DynamicallyConsistentInverse(const TaskJacobian& J, const Matrix12d& Minv, double damping, TaskInverse* out) {
  const int m = static_cast<int>(J.rows());
  const TaskInverse MinvJt = Minv * J.transpose();
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 6, 6> Lambda_inv = J * MinvJt;
  Lambda_inv.diagonal().array() += damping * damping;
  const Eigen::LDLT<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 6, 6>> ldlt(Lambda_inv);
  // out = MinvJt * Lambda_inv^-1 = (Lambda_inv^-1 * MinvJt')'
  Eigen::Matrix<double, Eigen::Dynamic, kNv, 0, 6, kNv> t = ldlt.solve(MinvJt.transpose());
  *out = t.transpose();
  (void)m;
}

void DampedPseudoInverse(const TaskJacobian& J, double damping, TaskInverse* out) {
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 6, 6> JJt = J * J.transpose();
  JJt.diagonal().array() += damping * damping;
  const Eigen::LDLT<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 6, 6>> ldlt(JJt);
  Eigen::Matrix<double, Eigen::Dynamic, kNv, 0, 6, kNv> t = ldlt.solve(J);
  *out = t.transpose();
}

namespace {
using Gram = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 6, 6>;
// G^+ with eigenvalues below rel * max dropped.
Gram TruncatedInverse(const Gram& G, double rel) {
  const Eigen::SelfAdjointEigenSolver<Gram> eig(G);
  const auto& d = eig.eigenvalues();
  const double floor = rel * std::max(d.cwiseAbs().maxCoeff(), 1e-300);
  Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 6, 1> inv(d.size());
  for (int i = 0; i < d.size(); ++i) inv[i] = d[i] > floor ? 1.0 / d[i] : 0.0;
  return eig.eigenvectors() * inv.asDiagonal() * eig.eigenvectors().transpose();
}
}  // namespace

void TruncatedDynamicallyConsistentInverse(const TaskJacobian& J, const Matrix12d& Minv, double rel, TaskInverse* out) {
  const TaskInverse MinvJt = Minv * J.transpose();
  const Gram G = J * MinvJt;
  *out = MinvJt * TruncatedInverse(G, rel);
}

void TruncatedPseudoInverse(const TaskJacobian& J, double rel, TaskInverse* out) {
  const Gram G = J * J.transpose();
  *out = J.transpose() * TruncatedInverse(G, rel);
}

}  // namespace braver
