// SpdInverse<N> against Eigen's LU inverse (an independent algorithm) on seeded random
// symmetric positive definite matrices of the controller's sizes, over a range of condition
// numbers; the result is exactly symmetric; non-positive-definite and non-finite inputs are
// refused without touching the output.
#include "systems/controllers/spd_inverse.h"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <Eigen/QR>
#include <cmath>
#include <limits>
#include <random>

namespace braver {
namespace {

// Q diag(lambda) Q' with Q a random orthogonal matrix and eigenvalues log-spaced over
// [1, cond] times a random scale.
template <int N>
Eigen::Matrix<double, N, N> RandomSpd(std::mt19937& gen, double cond) {
  using Mat = Eigen::Matrix<double, N, N>;
  std::normal_distribution<double> normal;
  Mat X;
  for (int i = 0; i < N; ++i)
    for (int j = 0; j < N; ++j) X(i, j) = normal(gen);
  const Mat Q = Eigen::HouseholderQR<Mat>(X).householderQ();
  Eigen::Matrix<double, N, 1> lambda;
  const double scale = std::exp(std::uniform_real_distribution<double>(-3.0, 3.0)(gen));
  for (int i = 0; i < N; ++i) lambda(i) = scale * std::pow(cond, N > 1 ? double(i) / (N - 1) : 0.0);
  Mat A = Q * lambda.asDiagonal() * Q.transpose();
  return 0.5 * (A + A.transpose());
}

template <int N>
void CheckAgainstLu() {
  using Mat = Eigen::Matrix<double, N, N>;
  for (double cond : {1.0, 1e3, 1e8}) {
    for (unsigned seed = 1; seed <= 20; ++seed) {
      std::mt19937 gen(seed);
      const Mat A = RandomSpd<N>(gen, cond);
      Mat inv;
      ASSERT_TRUE(SpdInverse<N>(A, &inv)) << "N " << N << " seed " << seed;
      const Mat lu = A.fullPivLu().inverse();
      // Both have a relative error of about cond * eps; the margin is 100x that.
      EXPECT_LE((inv - lu).norm(), 100 * cond * 1e-16 * lu.norm()) << "N " << N << " cond " << cond << " seed " << seed;
      EXPECT_LE((A * inv - Mat::Identity()).norm(), 100 * cond * 1e-16 * std::sqrt(double(N)))
          << "N " << N << " cond " << cond << " seed " << seed;
      EXPECT_EQ(inv, inv.transpose());
    }
  }
}

TEST(SpdInverse, MatchesLuInverseAtTheControllersSizes) {
  CheckAgainstLu<3>();
  CheckAgainstLu<6>();
  CheckAgainstLu<12>();
}

TEST(SpdInverse, ClosedFormOfADiagonalAndATwoByTwo) {
  Eigen::Matrix3d D = Eigen::Vector3d(2.0, 4.0, 0.5).asDiagonal(), inv;
  ASSERT_TRUE(SpdInverse<3>(D, &inv));
  EXPECT_LE((inv - Eigen::Matrix3d(Eigen::Vector3d(0.5, 0.25, 2.0).asDiagonal())).norm(), 1e-15);
  Eigen::Matrix2d A, inv2;
  A << 4.0, 1.0, 1.0, 3.0;  // det 11: inverse [3 -1; -1 4] / 11
  ASSERT_TRUE(SpdInverse<2>(A, &inv2));
  Eigen::Matrix2d expected;
  expected << 3.0, -1.0, -1.0, 4.0;
  EXPECT_LE((inv2 - expected / 11.0).norm(), 1e-15);
}

TEST(SpdInverse, RefusesIndefiniteSingularAndNonFiniteMatrices) {
  const Eigen::Matrix3d untouched = Eigen::Matrix3d::Constant(7.0);
  Eigen::Matrix3d inv = untouched;
  Eigen::Matrix3d indefinite = Eigen::Vector3d(1.0, -1.0, 2.0).asDiagonal();
  EXPECT_FALSE(SpdInverse<3>(indefinite, &inv));
  Eigen::Matrix3d singular = Eigen::Matrix3d::Ones();  // rank 1
  EXPECT_FALSE(SpdInverse<3>(singular, &inv));
  Eigen::Matrix3d nan = Eigen::Matrix3d::Identity();
  nan(1, 1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(SpdInverse<3>(nan, &inv));
  EXPECT_EQ(inv, untouched);
}

}  // namespace
}  // namespace braver
