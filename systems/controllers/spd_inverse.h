#pragma once
// SpdInverse<N>: the inverse of a symmetric positive definite N x N matrix (M^-1 of the
// whole-body planner, N = 12) on fixed sizes, without
// Eigen's blocked triangular solves (which LLT::solve(Identity) takes even at these sizes, with
// packing: 10 % of a controller tick for M^-1 alone).
//
//   A = L L'                    (Cholesky, column by column; L lower triangular)
//   W = L^-1                    W(i,i) = 1 / L(i,i),  W(i,j) = -sum_{k=j}^{i-1} L(i,k) W(k,j) / L(i,i)
//   A^-1 = W' W                 (A^-1)(i,j) = sum_{k >= max(i,j)} W(k,i) W(k,j), exactly symmetric
//
// Reads only the lower triangle of A. Returns false, leaving *inv untouched, if a pivot is not
// > 0 (A not positive definite, or not finite).
#include <cmath>

#include <Eigen/Core>

namespace braver {

template <int N>
bool SpdInverse(const Eigen::Matrix<double, N, N>& A, Eigen::Matrix<double, N, N>* inv) {
  Eigen::Matrix<double, N, N> L = A;
  for (int j = 0; j < N; ++j) {
    double pivot = L(j, j);
    for (int k = 0; k < j; ++k) pivot -= L(j, k) * L(j, k);
    if (!(pivot > 0.0)) return false;
    const double d = std::sqrt(pivot);
    L(j, j) = d;
    for (int i = j + 1; i < N; ++i) {
      double s = L(i, j);
      for (int k = 0; k < j; ++k) s -= L(i, k) * L(j, k);
      L(i, j) = s / d;
    }
  }
  Eigen::Matrix<double, N, N> W = Eigen::Matrix<double, N, N>::Zero();
  for (int j = 0; j < N; ++j) {
    W(j, j) = 1.0 / L(j, j);
    for (int i = j + 1; i < N; ++i) {
      double s = 0.0;
      for (int k = j; k < i; ++k) s += L(i, k) * W(k, j);
      W(i, j) = -s / L(i, i);
    }
  }
  for (int j = 0; j < N; ++j) {
    for (int i = j; i < N; ++i) {
      double s = 0.0;
      for (int k = i; k < N; ++k) s += W(k, i) * W(k, j);
      (*inv)(i, j) = s;
      (*inv)(j, i) = s;
    }
  }
  return true;
}

}  // namespace braver
