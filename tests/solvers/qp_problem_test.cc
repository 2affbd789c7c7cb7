#include "solvers/qp_problem.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace braver {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

constexpr double kInf = std::numeric_limits<double>::infinity();

QpProblem ValidProblem() {
  QpProblem p;
  p.Resize(3, 1, 2);
  p.H << 2, 0.5, 0, 0.5, 3, 0, 0, 0, 1;
  p.g << 1, -1, 0;
  p.A_eq << 1, 1, 1;
  p.b_eq << 1;
  p.A_in << 1, 0, 0, 0, 1, -1;
  p.lower << 0, -kInf;
  p.upper << kInf, 2;
  return p;
}

// The message of Validate() for `p`, or "" if it passes.
std::string ValidateMessage(const QpProblem& p) {
  try {
    p.Validate();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(QpProblemTest, ResizeGivesAnUnconstrainedIdentityProblem) {
  QpProblem p;
  p.Resize(4, 2, 3);
  EXPECT_EQ(p.num_variables(), 4);
  EXPECT_EQ(p.num_equalities(), 2);
  EXPECT_EQ(p.num_inequalities(), 3);
  EXPECT_TRUE(p.H.isIdentity());
  EXPECT_TRUE(p.g.isZero());
  EXPECT_EQ(p.A_eq.rows(), 2);
  EXPECT_EQ(p.A_eq.cols(), 4);
  EXPECT_EQ(p.A_in.rows(), 3);
  EXPECT_EQ(p.A_in.cols(), 4);
  EXPECT_TRUE((p.lower.array() == -kInf).all());
  EXPECT_TRUE((p.upper.array() == kInf).all());
  EXPECT_NO_THROW(p.Validate());
}

TEST(QpProblemTest, ResizeRejectsBadSizes) {
  QpProblem p;
  EXPECT_THROW(p.Resize(0, 0, 0), std::invalid_argument);
  EXPECT_THROW(p.Resize(3, -1, 0), std::invalid_argument);
  EXPECT_THROW(p.Resize(3, 0, -2), std::invalid_argument);
}

TEST(QpProblemTest, ValidProblemPasses) {
  const QpProblem p = ValidProblem();
  EXPECT_NO_THROW(p.Validate());
  std::string error = "untouched";
  EXPECT_TRUE(p.IsValid(&error));
  EXPECT_EQ(error, "untouched");
  EXPECT_TRUE(p.IsValid(nullptr));
}

TEST(QpProblemTest, NoConstraintRowsNeedNoColumns) {
  QpProblem p;
  p.H = Eigen::MatrixXd::Identity(2, 2);
  p.g = Eigen::VectorXd::Ones(2);
  EXPECT_NO_THROW(p.Validate());  // A_eq, b_eq, A_in, lower, upper all empty
}

TEST(QpProblemTest, DimensionMismatchNamesFieldAndSizes) {
  QpProblem p = ValidProblem();
  p.H.resize(2, 3);
  EXPECT_THAT(ValidateMessage(p), AllOf(HasSubstr("H is 2 x 3"), HasSubstr("n = g.size() = 3")));

  p = ValidProblem();
  p.A_eq.resize(1, 2);
  EXPECT_THAT(ValidateMessage(p), AllOf(HasSubstr("A_eq is 1 x 2"), HasSubstr("n_eq")));

  p = ValidProblem();
  p.b_eq.resize(2);
  EXPECT_THAT(ValidateMessage(p), HasSubstr("A_eq is 1 x 3, expected n_eq x n"));

  p = ValidProblem();
  p.upper.resize(3);
  EXPECT_THAT(ValidateMessage(p), HasSubstr("upper has size 3"));

  p = ValidProblem();
  p.A_in.resize(3, 3);
  EXPECT_THAT(ValidateMessage(p), HasSubstr("A_in is 3 x 3"));

  p = ValidProblem();
  p.g.resize(0);
  EXPECT_THAT(ValidateMessage(p), HasSubstr("g is empty"));
}

TEST(QpProblemTest, NonFiniteEntriesAreNamed) {
  const double nan = std::nan("");
  QpProblem p = ValidProblem();
  p.H(1, 2) = p.H(2, 1) = nan;
  EXPECT_THAT(ValidateMessage(p), HasSubstr("H(2, 1) = nan is not finite"));

  p = ValidProblem();
  p.g(2) = kInf;
  EXPECT_THAT(ValidateMessage(p), HasSubstr("g(2) = inf is not finite"));

  p = ValidProblem();
  p.A_eq(0, 1) = nan;
  EXPECT_THAT(ValidateMessage(p), HasSubstr("A_eq(0, 1)"));

  p = ValidProblem();
  p.b_eq(0) = -kInf;
  EXPECT_THAT(ValidateMessage(p), HasSubstr("b_eq(0)"));

  p = ValidProblem();
  p.A_in(1, 0) = nan;
  EXPECT_THAT(ValidateMessage(p), HasSubstr("A_in(1, 0)"));

  p = ValidProblem();
  p.lower(1) = nan;
  EXPECT_THAT(ValidateMessage(p), AllOf(HasSubstr("row 1 of A_in"), HasSubstr("NaN")));
}

TEST(QpProblemTest, LowerAboveUpperIsNamed) {
  QpProblem p = ValidProblem();
  p.lower(1) = 3.0;  // upper(1) = 2
  EXPECT_THAT(ValidateMessage(p),
              AllOf(HasSubstr("row 1 of A_in"), HasSubstr("lower = 3"), HasSubstr("upper = 2"),
                    HasSubstr("lower > upper")));
}

TEST(QpProblemTest, InfiniteBoundOnTheWrongSideIsRejected) {
  QpProblem p = ValidProblem();
  p.lower(0) = kInf;
  p.upper(0) = kInf;
  EXPECT_THAT(ValidateMessage(p), HasSubstr("row 0 of A_in"));
  p = ValidProblem();
  p.lower(1) = -kInf;
  p.upper(1) = -kInf;
  EXPECT_THAT(ValidateMessage(p), HasSubstr("row 1 of A_in"));
}

TEST(QpProblemTest, EqualBoundsAreAllowed) {
  QpProblem p = ValidProblem();
  p.lower(0) = p.upper(0) = 0.5;
  EXPECT_NO_THROW(p.Validate());
}

TEST(QpProblemTest, AsymmetricHIsNamed) {
  QpProblem p = ValidProblem();
  p.H(0, 1) = 0.6;  // H(1, 0) = 0.5
  EXPECT_THAT(ValidateMessage(p), AllOf(HasSubstr("H is not symmetric"), HasSubstr("H(1, 0)")));
}

TEST(QpProblemTest, SymmetryToleranceIsRelative) {
  QpProblem p = ValidProblem();
  p.H *= 1e6;
  p.H(0, 1) += 1e-6;  // relative 1e-12 of max |H|
  EXPECT_NO_THROW(p.Validate());
}

}  // namespace
}  // namespace braver
