#include "systems/controllers/task_algebra.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

#include "tests/controllers/controller_test_util.h"

namespace braver {
namespace {

using MatX = Eigen::MatrixXd;

// The BRAVER mass matrix at a non-trivial state, and its inverse.
struct Inertia {
  Matrix12d M, Minv;
  Inertia() {
    Vector6d j;
    j << 0.1, -0.5, 1.1, -0.05, -0.9, 1.6;
    RobotModel m(test::BraverUrdf());
    test::UpdateModel(&m, test::MakeState(j, test::Rpy(0.1, -0.2, 0.7)));
    M = m.mass_matrix();
    Minv = M.inverse();
  }
};

TaskJacobian RandomJacobian(int rows, std::mt19937* gen) {
  std::normal_distribution<double> n(0.0, 1.0);
  TaskJacobian J(rows, kNv);
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < kNv; ++c) J(r, c) = n(*gen);
  return J;
}

double MaxAbs(const MatX& a) { return a.cwiseAbs().maxCoeff(); }

class DynamicallyConsistent : public ::testing::TestWithParam<int> {};

TEST_P(DynamicallyConsistent, InverseProjectorAndConsistency) {
  const int rows = GetParam();
  const Inertia in;
  std::mt19937 gen(17 + rows);
  for (int trial = 0; trial < 5; ++trial) {
    const TaskJacobian J = RandomJacobian(rows, &gen);
    TaskInverse Jm;
    DynamicallyConsistentInverse(J, in.Minv, 0.0, &Jm);
    ASSERT_EQ(Jm.rows(), kNv);
    ASSERT_EQ(Jm.cols(), rows);
    const MatX I = MatX::Identity(rows, rows);
    // Right inverse: J J^{M+} = I.
    EXPECT_LT(MaxAbs(J * Jm - I), 1e-10);
    // The closed form M^-1 J' (J M^-1 J')^-1.
    const MatX closed = in.Minv * J.transpose() * (J * in.Minv * J.transpose()).inverse();
    EXPECT_LT(MaxAbs(Jm - closed), 1e-10 * MaxAbs(closed));
    // N = I - J^{M+} J: J N = 0, N N = N, dynamic consistency J M^-1 N' = 0, and N M^-1 symmetric
    // (N is the M-orthogonal projector onto the null space of J).
    const Matrix12d N = Matrix12d::Identity() - Jm * J;
    EXPECT_LT(MaxAbs(J * N), 1e-10);
    EXPECT_LT(MaxAbs(N * N - N), 1e-10);
    EXPECT_LT(MaxAbs(J * in.Minv * N.transpose()), 1e-10);
    const Matrix12d NMinv = N * in.Minv;
    EXPECT_LT(MaxAbs(NMinv - NMinv.transpose()), 1e-10 * MaxAbs(in.Minv));
    // J^{M+} b is the M-weighted least-norm solution of J x = b (KKT of min x'Mx s.t. Jx = b).
    const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(rows, -1.0, 2.0);
    MatX K = MatX::Zero(kNv + rows, kNv + rows);
    K.topLeftCorner(kNv, kNv) = in.M;
    K.topRightCorner(kNv, rows) = J.transpose();
    K.bottomLeftCorner(rows, kNv) = J;
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(kNv + rows);
    rhs.tail(rows) = b;
    const Eigen::VectorXd x = K.partialPivLu().solve(rhs).head(kNv);
    EXPECT_LT((Jm * b - x).norm(), 1e-10 * x.norm());
  }
}

TEST_P(DynamicallyConsistent, DampingIsTheDocumentedRegularization) {
  const int rows = GetParam();
  const Inertia in;
  std::mt19937 gen(5 + rows);
  const TaskJacobian J = RandomJacobian(rows, &gen);
  const double lambda = 1e-2;
  TaskInverse Jm;
  DynamicallyConsistentInverse(J, in.Minv, lambda, &Jm);
  const MatX Li = J * in.Minv * J.transpose();
  const MatX I = MatX::Identity(rows, rows);
  const MatX closed = in.Minv * J.transpose() * (Li + lambda * lambda * I).inverse();
  EXPECT_LT(MaxAbs(Jm - closed), 1e-10 * MaxAbs(closed));
  // J J^{M+} = I - lambda^2 (J M^-1 J' + lambda^2 I)^-1: close to I for a well-conditioned task.
  EXPECT_LT(MaxAbs(J * Jm - (I - lambda * lambda * (Li + lambda * lambda * I).inverse())), 1e-10);
  EXPECT_LT(MaxAbs(J * Jm - I), 10 * lambda * lambda / Li.eigenvalues().real().minCoeff());
}

INSTANTIATE_TEST_SUITE_P(Rows, DynamicallyConsistent, ::testing::Values(1, 3, 6));

TEST(DynamicallyConsistentInverse, SingularTaskStaysFinite) {
  const Inertia in;
  std::mt19937 gen(3);
  TaskJacobian J = RandomJacobian(6, &gen);
  J.row(5) = J.row(0);  // rank 5
  TaskInverse Jm;
  DynamicallyConsistentInverse(J, in.Minv, 1e-3, &Jm);
  EXPECT_TRUE(Jm.allFinite());
  // The achievable directions are still inverted: J J^{M+} J ~ J.
  EXPECT_LT(MaxAbs(J * Jm * J - J), 1e-4 * MaxAbs(J));
}

TEST(DampedPseudoInverse, EqualsTheExactPseudoInverseForFullRank) {
  std::mt19937 gen(11);
  for (int rows : {1, 3, 6}) {
    const TaskJacobian J = RandomJacobian(rows, &gen);
    const MatX Jd = J;
    const MatX exact = Jd.completeOrthogonalDecomposition().pseudoInverse();
    TaskInverse Jp;
    DampedPseudoInverse(J, 0.0, &Jp);
    EXPECT_LT(MaxAbs(Jp - exact), 1e-10 * MaxAbs(exact)) << rows;
    // Moore-Penrose conditions.
    EXPECT_LT(MaxAbs(J * Jp - MatX::Identity(rows, rows)), 1e-10);
    EXPECT_LT(MaxAbs(Jp * J * Jp - Jp), 1e-10);
    const MatX P = Jp * J;
    EXPECT_LT(MaxAbs(P - P.transpose()), 1e-10);
    // Damped: the SVD form V diag(s / (s^2 + lambda^2)) U', and within lambda^2 / s_min^2 of exact.
    const double lambda = 0.05;
    DampedPseudoInverse(J, lambda, &Jp);
    Eigen::JacobiSVD<MatX> svd(Jd, Eigen::ComputeThinU | Eigen::ComputeThinV);
    const Eigen::VectorXd s = svd.singularValues();
    const Eigen::VectorXd f = s.array() / (s.array().square() + lambda * lambda);
    const MatX damped = svd.matrixV() * f.asDiagonal() * svd.matrixU().transpose();
    EXPECT_LT(MaxAbs(Jp - damped), 1e-10 * MaxAbs(damped)) << rows;
    const double smin = s.minCoeff();
    EXPECT_LT((Jp - exact).norm(), 3.0 * lambda * lambda / (smin * smin * smin)) << rows;
  }
}

TEST(DampedPseudoInverse, RankDeficientIsBounded) {
  std::mt19937 gen(12);
  TaskJacobian J = RandomJacobian(3, &gen);
  J.row(2) = 2.0 * J.row(1);
  const double lambda = 1e-3;
  TaskInverse Jp;
  DampedPseudoInverse(J, lambda, &Jp);
  EXPECT_TRUE(Jp.allFinite());
  // |J^+| <= max_s s / (s^2 + lambda^2) <= 1 / (2 lambda).
  const MatX Jpd = Jp;
  EXPECT_LE(Jpd.jacobiSvd().singularValues()(0), 1.0 / (2 * lambda) + 1e-9);
  // A zero Jacobian gives a zero inverse.
  TaskJacobian Z = TaskJacobian::Zero(3, kNv);
  DampedPseudoInverse(Z, lambda, &Jp);
  EXPECT_EQ(MaxAbs(Jp), 0.0);
}

TEST(Task, ResizeZeroesEverything) {
  Task t;
  t.Resize(6);
  t.J.setConstant(1.0);
  t.Resize(3);
  EXPECT_EQ(t.J.rows(), 3);
  EXPECT_EQ(t.J.cols(), kNv);
  EXPECT_EQ(MaxAbs(t.J), 0.0);
  EXPECT_EQ(t.Jdot_v.size(), 3);
  EXPECT_EQ(t.xdd.size(), 3);
  EXPECT_EQ(t.error.size(), 3);
  EXPECT_EQ(t.xd.size(), 3);
}

}  // namespace
}  // namespace braver
