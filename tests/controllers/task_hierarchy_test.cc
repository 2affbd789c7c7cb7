#include "systems/controllers/task_hierarchy.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

#include "tests/controllers/controller_test_util.h"

namespace braver {
namespace {

// The BRAVER mass matrix at a non-trivial state and its inverse.
Matrix12d MassMatrixInverse() {
  Vector6d j;
  j << 0.1, -0.5, 1.1, -0.05, -0.9, 1.6;
  RobotModel m(test::BraverUrdf());
  test::UpdateModel(&m, test::MakeState(j, test::Rpy(0.1, -0.2, 0.7)));
  const Matrix12d M = m.mass_matrix();
  return M.inverse();
}

// A random hierarchy of the walking controller's shape: a contact task of `contact_rows`, two
// 3-row tasks and, if swing, a third; seeded.
int RandomTasks(int contact_rows, bool swing, unsigned seed, Task tasks[4]) {
  std::mt19937 gen(seed);
  std::normal_distribution<double> n(0.0, 1.0);
  const int rows[4] = {contact_rows, 3, 3, 3};
  const int count = swing ? 4 : 3;
  for (int i = 0; i < count; ++i) {
    tasks[i].Resize(rows[i]);
    for (int r = 0; r < rows[i]; ++r) {
      for (int c = 0; c < kNv; ++c) tasks[i].J(r, c) = n(gen);
      tasks[i].Jdot_v[r] = n(gen);
      tasks[i].xdd[r] = n(gen);
      tasks[i].error[r] = 0.1 * n(gen);
      tasks[i].xd[r] = n(gen);
    }
  }
  return count;
}

struct Results {
  Vector12d qdd, dq, qdot;
};

Results Solve(const Task* tasks, int n, const Matrix12d& Minv, bool reference) {
  SetControllerReferencePath(reference);
  Results r;
  r.qdd = TaskHierarchy::Accelerations(tasks, n, Minv, 1e-3);
  TaskHierarchy::Kinematics(tasks, n, 1e-3, &r.dq, &r.qdot);
  SetControllerReferencePath(false);
  return r;
}

void ExpectSame(const Results& a, const Results& b, const std::string& what, double tol = 1e-9) {
  EXPECT_LT((a.qdd - b.qdd).norm(), tol * (1.0 + b.qdd.norm())) << what << ": qdd";
  EXPECT_LT((a.dq - b.dq).norm(), tol * (1.0 + b.dq.norm())) << what << ": dq";
  EXPECT_LT((a.qdot - b.qdot).norm(), tol * (1.0 + b.qdot.norm())) << what << ": qdot";
}

// The fixed-size recursion against the generic one (reference path), for every task shape of
// the walking controller (double support: 6 + 3 + 3 rows; single: 3 + 3 + 3 + 3) and two more
// with at most 12 rows, over seeds. (More rows than the 12 DoF would make the last task's Gram
// matrix singular, and its damped inverse amplify rounding, in both paths alike.)
TEST(TaskHierarchy, MatchesTheGenericRecursion) {
  const Matrix12d Minv = MassMatrixInverse();
  const std::pair<int, bool> shapes[] = {{6, false}, {3, true}, {3, false}, {0, true}};
  for (const auto& [contact, swing] : shapes) {
    {
      for (unsigned seed = 1; seed <= 10; ++seed) {
        Task tasks[4];
        const int n = RandomTasks(contact, swing, seed, tasks);
        const std::string what = "contact " + std::to_string(contact) + (swing ? " + swing" : "") + ", seed " +
                                 std::to_string(seed);
        ExpectSame(Solve(tasks, n, Minv, false), Solve(tasks, n, Minv, true), what);
      }
    }
  }
}

// A lower task that repeats a row of a higher one has a singular projected Gram matrix (one
// eigenvalue at rounding level, the others O(1)): the truncated inverse takes the eigen-
// decomposition path and drops it as the generic one does, and the tasks above stay achieved.
TEST(TaskHierarchy, SingularLowerTaskTakesTheTruncatedPath) {
  const Matrix12d Minv = MassMatrixInverse();
  Task tasks[4];
  const int n = RandomTasks(3, true, 3, tasks);
  tasks[2].J.row(0) = tasks[1].J.row(0);  // one CoM row = an orientation row: that row of J N = 0
  const Results fast = Solve(tasks, n, Minv, false), generic = Solve(tasks, n, Minv, true);
  // The damped command inverse (lambda = 1e-3) amplifies rounding along the singular direction
  // by up to 1 / lambda^2 in both paths: 1e-6 relative (measured 3e-8).
  ExpectSame(fast, generic, "singular third task", 1e-6);
  // The contact task holds: J_1 qdd = -J_1_dot v (to the damping's order).
  const Eigen::Vector3d contact = tasks[0].J * fast.qdd + tasks[0].Jdot_v;
  EXPECT_LT(contact.norm(), 1e-4 * (1.0 + tasks[0].Jdot_v.norm()));
  EXPECT_TRUE(fast.qdd.allFinite() && fast.dq.allFinite() && fast.qdot.allFinite());
}

// A row count the fixed-size code has no step for (here 2) goes to the generic recursion.
TEST(TaskHierarchy, OtherRowCountsUseTheGenericRecursion) {
  const Matrix12d Minv = MassMatrixInverse();
  Task tasks[4];
  const int n = RandomTasks(3, false, 9, tasks);
  Task two;
  two.Resize(2);
  two.J = tasks[1].J.topRows(2);
  two.xdd = tasks[1].xdd.head(2);
  two.error = tasks[1].error.head(2);
  two.xd = tasks[1].xd.head(2);
  two.Jdot_v = tasks[1].Jdot_v.head(2);
  tasks[1] = two;
  const Results a = Solve(tasks, n, Minv, false), b = Solve(tasks, n, Minv, true);
  EXPECT_EQ(a.qdd, b.qdd);
  EXPECT_EQ(a.dq, b.dq);
  EXPECT_EQ(a.qdot, b.qdot);
}

}  // namespace
}  // namespace braver
