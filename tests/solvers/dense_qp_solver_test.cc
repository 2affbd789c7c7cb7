#include "solvers/dense_qp_solver.h"

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <new>
#include <random>
#include <vector>

#include <Eigen/Dense>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/allocation_counter.h"
#include "tests/solvers/random_qp.h"

namespace braver {
namespace {

using testing::CheckKkt;
using testing::InfeasibleKind;
using testing::kInf;
using ::testing::HasSubstr;

// Counts allocations (malloc and its relatives, so operator new and Eigen too) from its
// construction to Stop().
class AllocationCounter {
 public:
  AllocationCounter() : start_(test::AllocationCount()) {}
  void Stop() { stop_ = test::AllocationCount(); }
  long calls() const { return stop_ - start_; }

 private:
  long start_, stop_ = -1;
};

// The KKT conditions of `p` at the solver's solution, within `tol` relative to the data scale.
void ExpectKkt(const QpProblem& p, const Eigen::VectorXd& x, const QpSolver& solver, double tol) {
  const testing::Kkt k = CheckKkt(p, x, solver.dual_eq(), solver.dual_in());
  const double scale = 1.0 + p.g.cwiseAbs().maxCoeff() + p.H.cwiseAbs().maxCoeff() * x.cwiseAbs().maxCoeff();
  EXPECT_LE(k.stationarity, tol * scale);
  EXPECT_LE(k.primal, tol * (1.0 + x.cwiseAbs().maxCoeff()));
  EXPECT_LE(k.complementarity, tol * scale);
  EXPECT_EQ(k.dual_sign, 0.0);
}

// min (x1 - 1)^2 + (x2 - 2)^2 with one row a = (1, 1): H = 2 I, g = (-2, -4).
QpProblem TwoDimensionalProblem(double lower, double upper) {
  QpProblem p;
  p.Resize(2, 0, 1);
  p.H = 2.0 * Eigen::MatrixXd::Identity(2, 2);
  p.g << -2.0, -4.0;
  p.A_in << 1.0, 1.0;
  p.lower << lower;
  p.upper << upper;
  return p;
}

TEST(DenseQpSolverTest, NameAndStatusStrings) {
  DenseQpSolver solver;
  EXPECT_STREQ(solver.name(), "dense_goldfarb_idnani");
  EXPECT_STREQ(ToString(QpStatus::kSolved), "solved");
  EXPECT_STREQ(ToString(QpStatus::kInfeasible), "infeasible");
  EXPECT_STREQ(ToString(QpStatus::kMaxIterations), "max_iterations");
  EXPECT_STREQ(ToString(QpStatus::kNumericalError), "numerical_error");
  EXPECT_STREQ(ToString(QpStatus::kInvalidProblem), "invalid_problem");
}

TEST(DenseQpSolverTest, UnconstrainedIsMinusHInverseG) {
  std::mt19937 rng(1);
  for (int n : {1, 6, 40}) {
    QpProblem p;
    p.Resize(n, 0, 0);
    testing::RandomCost(rng, n, &p);
    DenseQpSolver solver;
    Eigen::VectorXd x;
    ASSERT_EQ(solver.Solve(p, &x), QpStatus::kSolved);
    const Eigen::VectorXd expected = -p.H.llt().solve(p.g);
    EXPECT_LE((x - expected).cwiseAbs().maxCoeff(), 1e-10 * (1.0 + expected.norm()));
    EXPECT_EQ(solver.stats().iterations, 0);
    EXPECT_EQ(solver.stats().active_constraints, 0);
    EXPECT_NEAR(solver.stats().objective, 0.5 * p.g.dot(expected), 1e-9 * (1.0 + p.g.norm()));
  }
}

TEST(DenseQpSolverTest, EqualityOnlyMatchesTheKktSystem) {
  std::mt19937 rng(2);
  const int n = 12, n_eq = 5;
  QpProblem p = testing::RandomFeasibleQp(rng, n, n_eq, 0);
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n + n_eq, n + n_eq);
  K.topLeftCorner(n, n) = p.H;
  K.topRightCorner(n, n_eq) = -p.A_eq.transpose();
  K.bottomLeftCorner(n_eq, n) = p.A_eq;
  Eigen::VectorXd rhs(n + n_eq);
  rhs << -p.g, p.b_eq;
  const Eigen::VectorXd sol = K.fullPivLu().solve(rhs);
  DenseQpSolver solver;
  Eigen::VectorXd x;
  ASSERT_EQ(solver.Solve(p, &x), QpStatus::kSolved);
  EXPECT_LE((x - sol.head(n)).cwiseAbs().maxCoeff(), 1e-10);
  EXPECT_LE((solver.dual_eq() - sol.tail(n_eq)).cwiseAbs().maxCoeff(), 1e-9);
  ExpectKkt(p, x, solver, 1e-10);
}

TEST(DenseQpSolverTest, TwoDimensionalUpperBoundActive) {
  // x1 + x2 <= 1 cuts off (1, 2): the solution is its projection (0, 1), with
  // H x + g = (-2, -2) = a' y, so y = -2 (upper side).
  const QpProblem p = TwoDimensionalProblem(-kInf, 1.0);
  DenseQpSolver solver;
  Eigen::VectorXd x;
  ASSERT_EQ(solver.Solve(p, &x), QpStatus::kSolved);
  EXPECT_NEAR(x(0), 0.0, 1e-12);
  EXPECT_NEAR(x(1), 1.0, 1e-12);
  EXPECT_NEAR(solver.dual_in()(0), -2.0, 1e-12);
  EXPECT_EQ(solver.stats().active_constraints, 1);
  EXPECT_NEAR(solver.stats().objective, 2.0 - 5.0, 1e-12);  // f = |x - (1,2)|^2 - 5
}

TEST(DenseQpSolverTest, TwoDimensionalLowerBoundActive) {
  // 4 <= x1 + x2 <= 10: projection of (1, 2) is (1.5, 2.5), y = +1 (lower side).
  const QpProblem p = TwoDimensionalProblem(4.0, 10.0);
  DenseQpSolver solver;
  Eigen::VectorXd x;
  ASSERT_EQ(solver.Solve(p, &x), QpStatus::kSolved);
  EXPECT_NEAR(x(0), 1.5, 1e-12);
  EXPECT_NEAR(x(1), 2.5, 1e-12);
  EXPECT_NEAR(solver.dual_in()(0), 1.0, 1e-12);
}

TEST(DenseQpSolverTest, TwoDimensionalInactiveBound) {
  const QpProblem p = TwoDimensionalProblem(0.0, 5.0);
  DenseQpSolver solver;
  Eigen::VectorXd x;
  ASSERT_EQ(solver.Solve(p, &x), QpStatus::kSolved);
  EXPECT_NEAR(x(0), 1.0, 1e-12);
  EXPECT_NEAR(x(1), 2.0, 1e-12);
  EXPECT_EQ(solver.dual_in()(0), 0.0);
}

TEST(DenseQpSolverTest, BoxConstraintsClampTheMinimizer) {
  QpProblem p;
  p.Resize(3, 0, 3);
  p.g << -3.0, 3.0, -0.5;  // unconstrained minimizer (3, -3, 0.5)
  p.A_in.setIdentity();
  p.lower.setConstant(-1.0);
  p.upper.setConstant(1.0);
  DenseQpSolver solver;
  Eigen::VectorXd x;
  ASSERT_EQ(solver.Solve(p, &x), QpStatus::kSolved);
  EXPECT_LE((x - Eigen::Vector3d(1.0, -1.0, 0.5)).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LE((solver.dual_in() - Eigen::Vector3d(-2.0, 2.0, 0.0)).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(DenseQpSolverTest, EqualBoundsActAsAnEquality) {
  QpProblem p = TwoDimensionalProblem(0.5, 0.5);
  DenseQpSolver solver;
  Eigen::VectorXd x;
  ASSERT_EQ(solver.Solve(p, &x), QpStatus::kSolved);
  EXPECT_NEAR(x.sum(), 0.5, 1e-12);
  EXPECT_NEAR(x(0), -0.25, 1e-12);
  ExpectKkt(p, x, solver, 1e-12);
}

TEST(DenseQpSolverTest, RedundantEqualitiesAreSkipped) {
  QpProblem p;
  p.Resize(3, 3, 0);
  p.A_eq << 1, 1, 0,  //
      2, 2, 0,        // twice the first row
      0, 1, 1;
  p.b_eq << 1, 2, 0;
  DenseQpSolver solver;
  Eigen::VectorXd x;
  ASSERT_EQ(solver.Solve(p, &x), QpStatus::kSolved);
  EXPECT_LE((p.A_eq * x - p.b_eq).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_EQ(solver.stats().active_constraints, 2);
}

TEST(DenseQpSolverTest, MoreConsistentEqualitiesThanVariables) {
  QpProblem p;
  p.Resize(2, 3, 0);
  p.A_eq << 1, 0, 0, 1, 1, 1;
  p.b_eq << 1, 2, 3;
  DenseQpSolver solver;
  Eigen::VectorXd x;
  ASSERT_EQ(solver.Solve(p, &x), QpStatus::kSolved);
  EXPECT_NEAR(x(0), 1.0, 1e-12);
  EXPECT_NEAR(x(1), 2.0, 1e-12);
}

TEST(DenseQpSolverTest, InconsistentEqualitiesAreInfeasible) {
  QpProblem p;
  p.Resize(3, 2, 0);
  p.A_eq << 1, 1, 0, 2, 2, 0;
  p.b_eq << 1, 3;
  DenseQpSolver solver;
  Eigen::VectorXd x = Eigen::VectorXd::Constant(3, 7.0);
  EXPECT_EQ(solver.Solve(p, &x), QpStatus::kInfeasible);
  EXPECT_THAT(solver.message(), HasSubstr("equality"));
  EXPECT_TRUE((x.array() == 7.0).all()) << "x must be left unchanged on failure";
}

TEST(DenseQpSolverTest, ContradictoryBoundsAreInfeasible) {
  QpProblem p;
  p.Resize(2, 0, 2);
  p.A_in << 1, 1, -1, -1;
  p.lower << 2.0, -1.0;  // x1 + x2 >= 2 and x1 + x2 <= 1
  DenseQpSolver solver;
  Eigen::VectorXd x = Eigen::Vector2d(7.0, 7.0);
  EXPECT_EQ(solver.Solve(p, &x), QpStatus::kInfeasible);
  EXPECT_EQ(solver.stats().status, QpStatus::kInfeasible);
  EXPECT_THAT(solver.message(), HasSubstr("infeasible"));
  EXPECT_EQ(x, Eigen::Vector2d(7.0, 7.0));
}

TEST(DenseQpSolverTest, ZeroRows) {
  QpProblem p;
  p.Resize(2, 0, 1);  // A_in = 0
  p.lower << -1.0;
  p.upper << 1.0;
  DenseQpSolver solver;
  Eigen::VectorXd x;
  EXPECT_EQ(solver.Solve(p, &x), QpStatus::kSolved);
  p.lower << 0.5;  // 0.5 <= 0 x: impossible
  EXPECT_EQ(solver.Solve(p, &x), QpStatus::kInfeasible);
}

TEST(DenseQpSolverTest, RandomInfeasibleProblemsAreDetected) {
  std::mt19937 rng(3);
  DenseQpSolver solver;
  for (InfeasibleKind kind : {InfeasibleKind::kContradictoryPair,
                              InfeasibleKind::kEqualitiesVsBounds,
                              InfeasibleKind::kFarkasCombination}) {
    for (int i = 0; i < 200; ++i) {
      const QpProblem p = testing::RandomInfeasibleQp(rng, kind);
      Eigen::VectorXd x;
      EXPECT_EQ(solver.Solve(p, &x), QpStatus::kInfeasible)
          << "kind " << static_cast<int>(kind) << " case " << i << ": " << solver.message();
      EXPECT_EQ(x.size(), 0);
    }
  }
}

TEST(DenseQpSolverTest, NotPositiveDefiniteIsRejectedUnlessRegularized) {
  QpProblem p;
  p.Resize(2, 0, 2);
  p.H << 1, 0, 0, 0;  // singular
  p.g << -1, -1;
  p.A_in.setIdentity();
  p.lower << -10, -10;
  p.upper << 10, 3;
  DenseQpSolver solver;
  Eigen::VectorXd x;
  EXPECT_EQ(solver.Solve(p, &x), QpStatus::kInvalidProblem);
  EXPECT_THAT(solver.message(), HasSubstr("not positive definite"));
  EXPECT_THAT(solver.message(), HasSubstr("pivot 1"));
  DenseQpSolver::Options options;
  options.regularization = 1e-9;
  DenseQpSolver regularized(options);
  ASSERT_EQ(regularized.Solve(p, &x), QpStatus::kSolved);
  EXPECT_NEAR(x(0), 1.0, 1e-8);
  EXPECT_NEAR(x(1), 3.0, 1e-8);
}

TEST(DenseQpSolverTest, InvalidProblemIsReportedAndXUntouched) {
  QpProblem p = TwoDimensionalProblem(0.0, 1.0);
  p.lower(0) = 2.0;  // lower > upper
  DenseQpSolver solver;
  Eigen::VectorXd x = Eigen::Vector2d(7.0, 7.0);
  EXPECT_EQ(solver.Solve(p, &x), QpStatus::kInvalidProblem);
  EXPECT_THAT(solver.message(), HasSubstr("lower > upper"));
  EXPECT_EQ(x, Eigen::Vector2d(7.0, 7.0));
  p = TwoDimensionalProblem(0.0, 1.0);
  p.A_in.resize(1, 3);
  EXPECT_EQ(solver.Solve(p, &x), QpStatus::kInvalidProblem);
  EXPECT_THAT(solver.message(), HasSubstr("A_in is 1 x 3"));
  EXPECT_EQ(solver.Solve(TwoDimensionalProblem(0.0, 1.0), nullptr), QpStatus::kInvalidProblem);
  EXPECT_THAT(solver.message(), HasSubstr("x is null"));
}

TEST(DenseQpSolverTest, IterationCapGivesMaxIterations) {
  std::mt19937 rng(4);
  DenseQpSolver::Options options;
  options.max_iterations = 1;
  options.warm_start = false;
  DenseQpSolver capped(options), free_solver;
  int capped_cases = 0;
  for (int i = 0; i < 20; ++i) {
    const QpProblem p = testing::RandomFeasibleQp(rng, 20, 3, 30);
    Eigen::VectorXd x_free, x = Eigen::VectorXd::Constant(20, 7.0);
    ASSERT_EQ(free_solver.Solve(p, &x_free), QpStatus::kSolved);
    if (free_solver.stats().iterations <= 1) continue;
    ++capped_cases;
    EXPECT_EQ(capped.Solve(p, &x), QpStatus::kMaxIterations);
    EXPECT_EQ(capped.stats().iterations, 1);
    EXPECT_TRUE((x.array() == 7.0).all());
  }
  EXPECT_GT(capped_cases, 10);
}

TEST(DenseQpSolverTest, KktHoldsOnRandomControllerSizedProblems) {
  std::mt19937 rng(5);
  DenseQpSolver solver;
  int active = 0;
  for (int i = 0; i < 2000; ++i) {
    const QpProblem p = testing::RandomControllerSizedQp(rng);
    Eigen::VectorXd x;
    ASSERT_EQ(solver.Solve(p, &x), QpStatus::kSolved) << "case " << i << ": " << solver.message();
    ASSERT_TRUE(x.allFinite());
    ExpectKkt(p, x, solver, 1e-8);
    active += solver.stats().active_constraints - p.num_equalities();
  }
  EXPECT_GT(active, 2000) << "the random problems should have active inequalities";
}

TEST(DenseQpSolverTest, ChangingSizesBetweenSolves) {
  std::mt19937 rng(6);
  DenseQpSolver solver;
  for (int n : {6, 30, 6, 17}) {
    const QpProblem p = testing::RandomFeasibleQp(rng, n, 2, n);
    Eigen::VectorXd x;
    ASSERT_EQ(solver.Solve(p, &x), QpStatus::kSolved);
    EXPECT_EQ(x.size(), n);
    ExpectKkt(p, x, solver, 1e-8);
  }
}

TEST(DenseQpSolverTest, WarmStartKeepsTheAnswerAndSavesIterations) {
  std::mt19937 rng(7);
  DenseQpSolver::Options cold_options;
  cold_options.warm_start = false;
  DenseQpSolver warm, cold(cold_options);
  long warm_total = 0, cold_total = 0;
  for (int sequence = 0; sequence < 10; ++sequence) {
    Eigen::VectorXd x0;
    QpProblem p = testing::RandomFeasibleQp(rng, 30, 6, 24, &x0);
    warm.ResetWarmStart();
    for (int tick = 0; tick < 50; ++tick) {
      testing::Perturb(rng, 1e-3, &x0, &p);
      Eigen::VectorXd x_warm, x_cold;
      ASSERT_EQ(warm.Solve(p, &x_warm), QpStatus::kSolved);
      ASSERT_EQ(cold.Solve(p, &x_cold), QpStatus::kSolved);
      EXPECT_LE((x_warm - x_cold).cwiseAbs().maxCoeff(), 1e-9);
      EXPECT_LE(warm.stats().iterations, cold.stats().iterations)
          << "sequence " << sequence << " tick " << tick;
      warm_total += warm.stats().iterations;
      cold_total += cold.stats().iterations;
    }
  }
  std::printf("warm start: %ld iterations in total, cold: %ld (500 perturbed problems)\n",
              warm_total, cold_total);
  EXPECT_LT(warm_total, cold_total);
}

TEST(DenseQpSolverTest, WarmStartFromAnUnrelatedProblemGivesTheSameAnswer) {
  std::mt19937 rng(8);
  DenseQpSolver::Options cold_options;
  cold_options.warm_start = false;
  DenseQpSolver warm, cold(cold_options);
  for (int i = 0; i < 500; ++i) {
    const QpProblem p = testing::RandomFeasibleQp(rng, 20, 4, 30);
    Eigen::VectorXd x_warm, x_cold;
    ASSERT_EQ(warm.Solve(p, &x_warm), QpStatus::kSolved);
    ASSERT_EQ(cold.Solve(p, &x_cold), QpStatus::kSolved);
    EXPECT_LE((x_warm - x_cold).cwiseAbs().maxCoeff(), 1e-9) << "case " << i;
  }
}

TEST(DenseQpSolverTest, RepeatedSameSizeSolvesDoNotAllocate) {
  std::mt19937 rng(9);
  std::vector<QpProblem> problems;
  std::vector<Eigen::VectorXd> x0s(100);
  for (int i = 0; i < 100; ++i) problems.push_back(testing::RandomFeasibleQp(rng, 30, 6, 20, &x0s[i]));
  QpProblem infeasible = problems[0];  // same size, rows 0 and 1 contradict each other
  infeasible.A_in.row(1) = -infeasible.A_in.row(0);
  infeasible.lower(0) = 1.0;
  infeasible.upper(0) = kInf;
  infeasible.lower(1) = 0.0;
  infeasible.upper(1) = kInf;
  for (bool warm_start : {true, false}) {
    DenseQpSolver::Options options;
    options.warm_start = warm_start;
    DenseQpSolver solver(options);
    Eigen::VectorXd x;
    ASSERT_EQ(solver.Solve(problems[0], &x), QpStatus::kSolved);  // sizes everything
    int solved = 0;
    AllocationCounter counter;
    for (int round = 0; round < 3; ++round) {
      for (const QpProblem& p : problems) solved += solver.Solve(p, &x) == QpStatus::kSolved;
      solver.Solve(infeasible, &x);
    }
    counter.Stop();
    EXPECT_EQ(solved, 300);
    EXPECT_EQ(counter.calls(), 0) << "warm_start = " << warm_start;
    // A new size re-sizes the workspace: the counter sees the solver's own allocations.
    const QpProblem bigger = testing::RandomFeasibleQp(rng, 31, 6, 20);
    AllocationCounter resize_counter;
    solver.Solve(bigger, &x);
    resize_counter.Stop();
    EXPECT_GT(resize_counter.calls(), 0);
  }
}

TEST(DenseQpSolverTest, AllocationCounterSeesEigenAndStdAllocations) {
  test::ExpectCounterSeesEveryAllocator();
  AllocationCounter counter;
  std::vector<int>* w = new std::vector<int>(10);
  counter.Stop();
  delete w;
  EXPECT_GE(counter.calls(), 2);  // new vector, its storage
}

}  // namespace
}  // namespace braver
