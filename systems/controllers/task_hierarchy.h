#pragma once
// TaskHierarchy: the prioritized task recursions of the WholeBodyPlanner (eqs. 27-28, metric
// M^-1) and of KinWBC (eq. 31, identity metric) on fixed-size matrices. A task has 3 or 6 rows
// (one foot, both feet, orientation, CoM); each step dispatches to code compiled for that row
// count, so every product is an unrolled fixed-size Eigen product (no dynamic GEMM, no heap).
//
// One step for task i with Jacobian J (rows r), the projector N of the tasks above it and the
// metric W (W = M^-1 for accelerations, W = I for KinWBC):
//   J_pre = J N,  B = W J_pre',  G = J_pre B                       (r x r Gram matrix)
//   x_k  += B (G + lambda^2 I)^-1 (target_k - J x_k)              (damped; each right-hand side k)
//   N    <- N - (N B G^+) J_pre                                   (truncated G^+, exact projector)
// G^+ drops the eigenvalues below rel_threshold times the largest. When the bound
// trace(G) ||G^-1||_F (>= lambda_max / lambda_min) is below 0.1 / rel_threshold, no eigenvalue
// can be dropped and G^+ = G^-1 is taken from a Cholesky factor; otherwise from the eigen-
// decomposition, as in task_algebra.h. The last task's projector is not needed and not formed.
//
// The same results, up to rounding, as the generic recursions on dynamic-size matrices that the
// planners ran before (kept as the reference path: reference_path.h), which also take any task
// of another row count.
#include "systems/controllers/reference_path.h"
#include "systems/controllers/task_algebra.h"

namespace braver {

class TaskHierarchy {
 public:
  // q_ddot^d of the WholeBodyPlanner: tasks[0] is the contact task (target -J_dot v), the
  // others target x_ddot^d - J_dot v. Minv = M^-1 (12 x 12, symmetric positive definite).
  static Vector12d Accelerations(const Task* tasks, int n, const Matrix12d& Minv, double damping);
  // KinWBC: dq (position correction) and qdot (velocity reference), 12-vectors in v order;
  // tasks[0] (contacts) targets zero error and zero velocity, the others error and xd.
  static void Kinematics(const Task* tasks, int n, double damping, Vector12d* dq, Vector12d* qdot);

  // Relative eigenvalue threshold of the projectors' truncated inverses (both planners).
  static constexpr double kTruncation = 1e-9;
};

}  // namespace braver
