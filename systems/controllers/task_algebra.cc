#include "systems/controllers/task_algebra.h"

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

}  // namespace braver
