#pragma once
// Small fixed-storage linear algebra for the prioritized task hierarchy (no heap allocation:
// Eigen matrices with dynamic row counts up to 6 keep their storage inline).
//   Dynamically consistent inverse (eq. 27):  J^{M+} = M^-1 J' (J M^-1 J' + lambda^2 I)^-1
//   Damped pseudo-inverse (KinWBC):           J^+    = J' (J J' + lambda^2 I)^-1
// lambda (damping) keeps both finite near singular task Jacobians.
#include <Eigen/Cholesky>
#include <Eigen/Core>

#include "systems/controllers/controller_types.h"

namespace braver {

using TaskJacobian = Eigen::Matrix<double, Eigen::Dynamic, kNv, Eigen::RowMajor, 6, kNv>;
using TaskVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 6, 1>;
using TaskInverse = Eigen::Matrix<double, kNv, Eigen::Dynamic, 0, kNv, 6>;

void DynamicallyConsistentInverse(const TaskJacobian& J, const Matrix12d& Minv, double damping, TaskInverse* out);
void DampedPseudoInverse(const TaskJacobian& J, double damping, TaskInverse* out);
// Truncated versions for the null-space projectors N = I - J^+ J: the Gram matrix's eigenvalues
// below rel_threshold times the largest are dropped rather than damped, so that N stays an exact
// projector (J N = 0) even when J is singular and a singular lower task cannot leak into the
// tasks above it.
void TruncatedDynamicallyConsistentInverse(const TaskJacobian& J, const Matrix12d& Minv, double rel_threshold,
                                           TaskInverse* out);
void TruncatedPseudoInverse(const TaskJacobian& J, double rel_threshold, TaskInverse* out);

// A task of the hierarchy: x_ddot = J q_ddot + J_dot v, and its command.
struct Task {
  TaskJacobian J;
  TaskVector Jdot_v;     // J_dot v (zero where neglected)
  TaskVector xdd;        // commanded task acceleration x_ddot^d
  TaskVector error;      // position error (KinWBC)
  TaskVector xd;         // commanded task velocity (KinWBC)
  void Resize(int rows) {
    J.setZero(rows, kNv);
    Jdot_v.setZero(rows);
    xdd.setZero(rows);
    error.setZero(rows);
    xd.setZero(rows);
  }
};

}  // namespace braver
