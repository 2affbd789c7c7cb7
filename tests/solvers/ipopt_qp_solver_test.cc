#include "solvers/ipopt_qp_solver.h"

#include <random>

#include <Eigen/Dense>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/solvers/random_qp.h"

namespace braver {
namespace {

using testing::InfeasibleKind;
using testing::kInf;
using ::testing::HasSubstr;

QpProblem TwoDimensionalProblem(double lower, double upper) {
  QpProblem p;
  p.Resize(2, 0, 1);
  p.H = 2.0 * Eigen::MatrixXd::Identity(2, 2);
  p.g << -2.0, -4.0;  // minimizer (1, 2)
  p.A_in << 1.0, 1.0;
  p.lower << lower;
  p.upper << upper;
  return p;
}

TEST(IpoptQpSolverTest, Name) { EXPECT_STREQ(IpoptQpSolver().name(), "ipopt"); }

TEST(IpoptQpSolverTest, UnconstrainedIsMinusHInverseG) {
  std::mt19937 rng(11);
  QpProblem p;
  p.Resize(10, 0, 0);
  testing::RandomCost(rng, 10, &p);
  IpoptQpSolver solver;
  Eigen::VectorXd x;
  ASSERT_EQ(solver.Solve(p, &x), QpStatus::kSolved) << solver.message();
  EXPECT_LE((x + p.H.llt().solve(p.g)).cwiseAbs().maxCoeff(), 1e-8);
  EXPECT_GE(solver.stats().iterations, 1);
}

TEST(IpoptQpSolverTest, EqualityOnlyMatchesTheKktSystem) {
  std::mt19937 rng(12);
  const int n = 12, n_eq = 5;
  const QpProblem p = testing::RandomFeasibleQp(rng, n, n_eq, 0);
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n + n_eq, n + n_eq);
  K.topLeftCorner(n, n) = p.H;
  K.topRightCorner(n, n_eq) = -p.A_eq.transpose();
  K.bottomLeftCorner(n_eq, n) = p.A_eq;
  Eigen::VectorXd rhs(n + n_eq);
  rhs << -p.g, p.b_eq;
  const Eigen::VectorXd sol = K.fullPivLu().solve(rhs);
  IpoptQpSolver solver;
  Eigen::VectorXd x;
  ASSERT_EQ(solver.Solve(p, &x), QpStatus::kSolved) << solver.message();
  EXPECT_LE((x - sol.head(n)).cwiseAbs().maxCoeff(), 1e-8);
  EXPECT_LE((solver.dual_eq() - sol.tail(n_eq)).cwiseAbs().maxCoeff(), 1e-7);
}

TEST(IpoptQpSolverTest, TwoDimensionalKnownActiveBounds) {
  IpoptQpSolver solver;
  Eigen::VectorXd x;
  ASSERT_EQ(solver.Solve(TwoDimensionalProblem(-kInf, 1.0), &x), QpStatus::kSolved);
  EXPECT_NEAR(x(0), 0.0, 1e-8);
  EXPECT_NEAR(x(1), 1.0, 1e-8);
  EXPECT_NEAR(solver.dual_in()(0), -2.0, 1e-7);  // upper side: y <= 0
  ASSERT_EQ(solver.Solve(TwoDimensionalProblem(4.0, 10.0), &x), QpStatus::kSolved);
  EXPECT_NEAR(x(0), 1.5, 1e-8);
  EXPECT_NEAR(x(1), 2.5, 1e-8);
  EXPECT_NEAR(solver.dual_in()(0), 1.0, 1e-7);  // lower side: y >= 0
  EXPECT_NEAR(solver.stats().objective, 0.5 - 5.0, 1e-8);
}

TEST(IpoptQpSolverTest, KktHoldsOnRandomProblems) {
  std::mt19937 rng(13);
  IpoptQpSolver solver;
  for (int i = 0; i < 40; ++i) {
    const QpProblem p = testing::RandomControllerSizedQp(rng);
    Eigen::VectorXd x;
    ASSERT_EQ(solver.Solve(p, &x), QpStatus::kSolved) << "case " << i << ": " << solver.message();
    const testing::Kkt k = testing::CheckKkt(p, x, solver.dual_eq(), solver.dual_in());
    const double scale = 1.0 + p.g.cwiseAbs().maxCoeff();
    EXPECT_LE(k.stationarity, 1e-7 * scale) << "case " << i;
    EXPECT_LE(k.primal, 1e-7) << "case " << i;
    EXPECT_LE(k.complementarity, 1e-7 * scale) << "case " << i;
    // Interior-point multipliers of inactive sides are tiny, not exactly zero.
    EXPECT_LE(k.dual_sign, 1e-7 * scale) << "case " << i;
  }
}

TEST(IpoptQpSolverTest, ContradictoryBoundsAreInfeasible) {
  QpProblem p;
  p.Resize(2, 0, 2);
  p.A_in << 1, 1, -1, -1;
  p.lower << 2.0, -1.0;  // x1 + x2 >= 2 and x1 + x2 <= 1
  IpoptQpSolver solver;
  Eigen::VectorXd x = Eigen::Vector2d(7.0, 7.0);
  EXPECT_EQ(solver.Solve(p, &x), QpStatus::kInfeasible) << solver.message();
  EXPECT_THAT(solver.message(), HasSubstr("Infeasible_Problem_Detected"));
  EXPECT_EQ(x, Eigen::Vector2d(7.0, 7.0)) << "x must be left unchanged on failure";
}

TEST(IpoptQpSolverTest, RandomInfeasibleProblemsAreDetected) {
  std::mt19937 rng(14);
  IpoptQpSolver solver;
  for (InfeasibleKind kind : {InfeasibleKind::kContradictoryPair,
                              InfeasibleKind::kEqualitiesVsBounds,
                              InfeasibleKind::kFarkasCombination}) {
    for (int i = 0; i < 5; ++i) {
      const QpProblem p = testing::RandomInfeasibleQp(rng, kind);
      Eigen::VectorXd x;
      EXPECT_EQ(solver.Solve(p, &x), QpStatus::kInfeasible)
          << "kind " << static_cast<int>(kind) << " case " << i << ": " << solver.message();
      EXPECT_EQ(x.size(), 0);
    }
  }
}

TEST(IpoptQpSolverTest, InvalidProblemIsReportedWithoutCallingIpopt) {
  QpProblem p = TwoDimensionalProblem(0.0, 1.0);
  p.H(0, 1) = 1.0;  // not symmetric
  IpoptQpSolver solver;
  Eigen::VectorXd x = Eigen::Vector2d(7.0, 7.0);
  EXPECT_EQ(solver.Solve(p, &x), QpStatus::kInvalidProblem);
  EXPECT_THAT(solver.message(), HasSubstr("H is not symmetric"));
  EXPECT_EQ(solver.stats().iterations, 0);
  EXPECT_EQ(x, Eigen::Vector2d(7.0, 7.0));
  EXPECT_EQ(solver.Solve(TwoDimensionalProblem(0.0, 1.0), nullptr), QpStatus::kInvalidProblem);
}

TEST(IpoptQpSolverTest, IterationCapGivesMaxIterations) {
  std::mt19937 rng(15);
  IpoptQpSolver::Options options;
  options.max_iterations = 1;
  IpoptQpSolver solver(options);
  const QpProblem p = testing::RandomFeasibleQp(rng, 20, 3, 30);
  Eigen::VectorXd x = Eigen::VectorXd::Constant(20, 7.0);
  EXPECT_EQ(solver.Solve(p, &x), QpStatus::kMaxIterations) << solver.message();
  EXPECT_TRUE((x.array() == 7.0).all());
}

TEST(IpoptQpSolverTest, ReusableAcrossSizes) {
  std::mt19937 rng(16);
  IpoptQpSolver solver;
  for (int n : {6, 30, 6}) {
    const QpProblem p = testing::RandomFeasibleQp(rng, n, 2, n);
    Eigen::VectorXd x;
    ASSERT_EQ(solver.Solve(p, &x), QpStatus::kSolved) << solver.message();
    EXPECT_EQ(x.size(), n);
  }
}

}  // namespace
}  // namespace braver
