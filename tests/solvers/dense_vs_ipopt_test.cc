// DenseQpSolver checked against IpoptQpSolver on seeded random problems of the controller's
// sizes: same solutions (max abs difference <= 1e-6), same infeasibility verdicts, same
// rejection of malformed problems.

#include <algorithm>
#include <cstdio>
#include <functional>
#include <random>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "solvers/dense_qp_solver.h"
#include "solvers/ipopt_qp_solver.h"
#include "tests/solvers/random_qp.h"
#include "tests/test_time.h"

namespace braver {
namespace {

using testing::InfeasibleKind;

struct Agreement {
  int problems = 0;
  double max_x_difference = 0.0;
  double max_objective_difference = 0.0;  // relative to 1 + |objective|
  long dense_iterations = 0, ipopt_iterations = 0;
};

// Solves `count` problems from `make` with both backends and checks that they agree.
Agreement CompareOn(int count, unsigned seed, const std::function<QpProblem(std::mt19937&)>& make) {
  std::mt19937 rng(seed);
  DenseQpSolver dense;
  IpoptQpSolver ipopt;
  Agreement a;
  for (int i = 0; i < count; ++i) {
    const QpProblem p = make(rng);
    Eigen::VectorXd x_dense, x_ipopt;
    const QpStatus s_dense = dense.Solve(p, &x_dense);
    const QpStatus s_ipopt = ipopt.Solve(p, &x_ipopt);
    EXPECT_EQ(s_dense, QpStatus::kSolved) << "case " << i << ": " << dense.message();
    EXPECT_EQ(s_ipopt, QpStatus::kSolved) << "case " << i << ": " << ipopt.message();
    if (s_dense != QpStatus::kSolved || s_ipopt != QpStatus::kSolved) continue;
    const double dx = (x_dense - x_ipopt).cwiseAbs().maxCoeff();
    EXPECT_LE(dx, 1e-6) << "case " << i << " (n = " << p.num_variables()
                        << ", n_eq = " << p.num_equalities()
                        << ", n_in = " << p.num_inequalities() << ")";
    const double f = dense.stats().objective;
    a.max_x_difference = std::max(a.max_x_difference, dx);
    a.max_objective_difference = std::max(a.max_objective_difference,
                                          std::abs(f - ipopt.stats().objective) / (1 + std::abs(f)));
    a.dense_iterations += dense.stats().iterations;
    a.ipopt_iterations += ipopt.stats().iterations;
    ++a.problems;
  }
  return a;
}

void Report(const char* what, const Agreement& a) {
  std::printf("%s: %d problems solved by both, max |x_dense - x_ipopt| = %.3g, "
              "max relative objective difference = %.3g, mean iterations dense %.1f, ipopt %.1f\n",
              what, a.problems, a.max_x_difference, a.max_objective_difference,
              double(a.dense_iterations) / std::max(a.problems, 1),
              double(a.ipopt_iterations) / std::max(a.problems, 1));
}

TEST(DenseVsIpoptTest, AgreeOnRandomControllerSizedProblems) {
  const int count = test::TestCount(1000, 100);  // 1000 (sanitizers: fewer; Ipopt's allocations are slow there)
  const Agreement a = CompareOn(count, 2024, testing::RandomControllerSizedQp);
  Report("random 6-40 variables", a);
  EXPECT_EQ(a.problems, count);
  EXPECT_LE(a.max_x_difference, 1e-6);
}

TEST(DenseVsIpoptTest, AgreeOnContactQps) {
  const int count = test::TestCount(200, 50);
  const Agreement a = CompareOn(count, 7, testing::ContactQp);
  Report("contact QP (6 variables, 10 rows)", a);
  EXPECT_EQ(a.problems, count);
}

TEST(DenseVsIpoptTest, AgreeOnTorqueQps) {
  const int count = test::TestCount(200, 50);
  const Agreement a = CompareOn(count, 8, testing::TorqueQp);
  Report("torque QP (30 variables, 6 equalities, 22 rows)", a);
  EXPECT_EQ(a.problems, count);
}

TEST(DenseVsIpoptTest, BothDetectInfeasibility) {
  std::mt19937 rng(99);
  DenseQpSolver dense;
  IpoptQpSolver ipopt;
  int agreed = 0, cases = 0;
  for (InfeasibleKind kind : {InfeasibleKind::kContradictoryPair,
                              InfeasibleKind::kEqualitiesVsBounds,
                              InfeasibleKind::kFarkasCombination}) {
    for (int i = 0; i < 20; ++i, ++cases) {
      const QpProblem p = testing::RandomInfeasibleQp(rng, kind);
      Eigen::VectorXd x_dense, x_ipopt;
      const QpStatus s_dense = dense.Solve(p, &x_dense);
      const QpStatus s_ipopt = ipopt.Solve(p, &x_ipopt);
      EXPECT_EQ(s_dense, QpStatus::kInfeasible)
          << "kind " << int(kind) << " case " << i << ": " << dense.message();
      EXPECT_EQ(s_ipopt, QpStatus::kInfeasible)
          << "kind " << int(kind) << " case " << i << ": " << ipopt.message();
      agreed += s_dense == QpStatus::kInfeasible && s_ipopt == QpStatus::kInfeasible;
    }
  }
  std::printf("infeasible: both solvers said kInfeasible on %d of %d problems\n", agreed, cases);
  EXPECT_EQ(agreed, cases);
}

TEST(DenseVsIpoptTest, BothRejectMalformedProblems) {
  std::mt19937 rng(5);
  const QpProblem good = testing::RandomFeasibleQp(rng, 8, 2, 6);
  std::vector<std::pair<std::string, std::function<void(QpProblem*)>>> breakers = {
      {"H", [](QpProblem* p) { p->H.conservativeResize(8, 7); }},
      {"A_eq", [](QpProblem* p) { p->A_eq.conservativeResize(2, 9); }},
      {"A_in", [](QpProblem* p) { p->A_in.conservativeResize(5, 8); }},
      {"upper", [](QpProblem* p) { p->upper.conservativeResize(7); }},
      {"g(3)", [](QpProblem* p) { p->g(3) = std::nan(""); }},
      {"H is not symmetric", [](QpProblem* p) { p->H(0, 1) += 1.0; }},
      {"lower > upper", [](QpProblem* p) { p->lower(2) = 5.0, p->upper(2) = 4.0; }},
  };
  for (const auto& [field, breaker] : breakers) {
    QpProblem p = good;
    breaker(&p);
    try {
      p.Validate();
      ADD_FAILURE() << "Validate() accepted a problem with a bad " << field;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
    DenseQpSolver dense;
    IpoptQpSolver ipopt;
    Eigen::VectorXd x;
    EXPECT_EQ(dense.Solve(p, &x), QpStatus::kInvalidProblem) << field;
    EXPECT_EQ(ipopt.Solve(p, &x), QpStatus::kInvalidProblem) << field;
    EXPECT_EQ(dense.message(), ipopt.message());
    EXPECT_EQ(x.size(), 0);
  }
}

}  // namespace
}  // namespace braver
