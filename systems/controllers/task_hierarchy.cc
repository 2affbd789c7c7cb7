#include "systems/controllers/task_hierarchy.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

namespace braver {
namespace {

template <int R>
using Gram = Eigen::Matrix<double, R, R>;

// G^+ with eigenvalues below rel * lambda_max dropped (see the header for the fast path).
template <int R>
Gram<R> TruncatedInverse(const Gram<R>& G, double rel) {
  const Eigen::LLT<Gram<R>> llt(G);
  if (llt.info() == Eigen::Success) {
    const Gram<R> inv = llt.solve(Gram<R>::Identity());
    const double bound = G.trace() * inv.norm();
    if (std::isfinite(bound) && bound * rel < 0.1) return inv;
  }
  const Eigen::SelfAdjointEigenSolver<Gram<R>> eig(G);
  const auto& d = eig.eigenvalues();
  const double floor = rel * std::max(d.cwiseAbs().maxCoeff(), 1e-300);
  Eigen::Matrix<double, R, 1> inv;
  for (int i = 0; i < R; ++i) inv[i] = d[i] > floor ? 1.0 / d[i] : 0.0;
  return eig.eigenvectors() * inv.asDiagonal() * eig.eigenvectors().transpose();
}

// One step of the recursion for a task of R rows; targets[k] and x[k] for k < count.
// `first`: N is still the identity (no task above), so J N = J and N B G^+ = B G^+ exactly
// (products with an identity are exact in floating point) and are not formed.
template <int R>
void Step(const TaskJacobian& J_task, const Matrix12d* Minv, double damping, bool last, bool first,
          Matrix12d* N, int count, const Eigen::Matrix<double, R, 1>* targets, Vector12d* const* x) {
  using Jac = Eigen::Matrix<double, R, kNv>;
  using Inv = Eigen::Matrix<double, kNv, R>;
  const Jac J = J_task;
  // lazyProduct: coefficient-based products, unrolled at these sizes (Eigen would otherwise
  // take its blocked GEMM, with packing, for products whose sizes sum past 20).
  const Jac Jpre = first ? J : Jac(J.lazyProduct(*N));
  Inv B;
  if (Minv) {
    B = Minv->lazyProduct(Jpre.transpose());
  } else {
    B = Jpre.transpose();
  }
  const Gram<R> G = Jpre.lazyProduct(B);
  Gram<R> Gd = G;
  Gd.diagonal().array() += damping * damping;
  const Eigen::LDLT<Gram<R>> ldlt(Gd);
  for (int k = 0; k < count; ++k) {
    const Eigen::Matrix<double, R, 1> rhs = targets[k] - J.lazyProduct(*x[k]);
    *x[k] += B.lazyProduct(ldlt.solve(rhs));
  }
  if (last) return;
  const Inv BG = B.lazyProduct(TruncatedInverse<R>(G, TaskHierarchy::kTruncation));
  const Inv NB = first ? BG : Inv(N->lazyProduct(BG));
  *N -= NB.lazyProduct(Jpre);
}

// The generic recursions on dynamic-size task matrices (the implementation before issue 18).
Vector12d ReferenceAccelerations(const Task* tasks, int n, const Matrix12d& Minv, double damping) {
  Vector12d qdd = Vector12d::Zero();
  Matrix12d N = Matrix12d::Identity();
  TaskInverse Jinv;
  for (int i = 0; i < n; ++i) {
    const Task& t = tasks[i];
    if (t.J.rows() == 0) continue;
    const TaskJacobian Jpre = t.J * N;
    DynamicallyConsistentInverse(Jpre, Minv, damping, &Jinv);
    const TaskVector rhs = (i == 0 ? TaskVector(-t.Jdot_v) : TaskVector(t.xdd - t.Jdot_v)) - t.J * qdd;
    qdd += Jinv * rhs;
    TruncatedDynamicallyConsistentInverse(Jpre, Minv, TaskHierarchy::kTruncation, &Jinv);
    N = N * (Matrix12d::Identity() - Jinv * Jpre);
  }
  return qdd;
}

void ReferenceKinematics(const Task* tasks, int n, double damping, Vector12d* dq, Vector12d* qdot) {
  dq->setZero();
  qdot->setZero();
  Matrix12d N = Matrix12d::Identity();
  TaskInverse Jinv;
  for (int i = 0; i < n; ++i) {
    const Task& t = tasks[i];
    if (t.J.rows() == 0) continue;
    const TaskJacobian Jpre = t.J * N;
    DampedPseudoInverse(Jpre, damping, &Jinv);
    const TaskVector e = i == 0 ? TaskVector(TaskVector::Zero(t.J.rows())) : t.error;
    const TaskVector xd = i == 0 ? TaskVector(TaskVector::Zero(t.J.rows())) : t.xd;
    *dq += Jinv * (e - t.J * *dq);
    *qdot += Jinv * (xd - t.J * *qdot);
    TruncatedPseudoInverse(Jpre, TaskHierarchy::kTruncation, &Jinv);
    N = N * (Matrix12d::Identity() - Jinv * Jpre);
  }
}

// The fixed-size steps exist for 3 and 6 rows (every task FillTasks makes); any other row count
// takes the generic path.
bool FixedSizes(const Task* tasks, int n) {
  for (int i = 0; i < n; ++i) {
    const auto rows = tasks[i].J.rows();
    if (rows != 0 && rows != 3 && rows != 6) return false;
  }
  return true;
}

// The index of the last task with rows (-1 if none).
int LastTask(const Task* tasks, int n) {
  int last = n - 1;
  while (last >= 0 && tasks[last].J.rows() == 0) --last;
  return last;
}

}  // namespace

Vector12d TaskHierarchy::Accelerations(const Task* tasks, int n, const Matrix12d& Minv, double damping) {
  if (ControllerReferencePath() || !FixedSizes(tasks, n)) return ReferenceAccelerations(tasks, n, Minv, damping);
  Vector12d qdd = Vector12d::Zero();
  Matrix12d N = Matrix12d::Identity();
  Vector12d* x[1] = {&qdd};
  const int last = LastTask(tasks, n);
  bool first = true;
  for (int i = 0; i <= last; ++i) {
    const Task& t = tasks[i];
    if (t.J.rows() == 0) continue;
    if (t.J.rows() == 3) {
      const Eigen::Vector3d target = i == 0 ? Eigen::Vector3d(-t.Jdot_v) : Eigen::Vector3d(t.xdd - t.Jdot_v);
      Step<3>(t.J, &Minv, damping, i == last, first, &N, 1, &target, x);
    } else {
      const Vector6d target = i == 0 ? Vector6d(-t.Jdot_v) : Vector6d(t.xdd - t.Jdot_v);
      Step<6>(t.J, &Minv, damping, i == last, first, &N, 1, &target, x);
    }
    first = false;
  }
  return qdd;
}

void TaskHierarchy::Kinematics(const Task* tasks, int n, double damping, Vector12d* dq, Vector12d* qdot) {
  if (ControllerReferencePath() || !FixedSizes(tasks, n)) return ReferenceKinematics(tasks, n, damping, dq, qdot);
  dq->setZero();
  qdot->setZero();
  Matrix12d N = Matrix12d::Identity();
  Vector12d* x[2] = {dq, qdot};
  const int last = LastTask(tasks, n);
  bool first = true;
  for (int i = 0; i <= last; ++i) {
    const Task& t = tasks[i];
    if (t.J.rows() == 0) continue;
    if (t.J.rows() == 3) {
      const Eigen::Vector3d targets[2] = {i == 0 ? Eigen::Vector3d::Zero() : Eigen::Vector3d(t.error),
                                          i == 0 ? Eigen::Vector3d::Zero() : Eigen::Vector3d(t.xd)};
      Step<3>(t.J, nullptr, damping, i == last, first, &N, 2, targets, x);
    } else {
      const Vector6d targets[2] = {i == 0 ? Vector6d::Zero() : Vector6d(t.error),
                                   i == 0 ? Vector6d::Zero() : Vector6d(t.xd)};
      Step<6>(t.J, nullptr, damping, i == last, first, &N, 2, targets, x);
    }
    first = false;
  }
}

}  // namespace braver
