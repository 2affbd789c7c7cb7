#pragma once
// LogTraits<T>: how a port value of type T is written as kSize doubles into a log row.
// Provided for double, bool and fixed-size Eigen vectors; a plain struct that should be
// loggable specializes it next to its definition.
#include <Eigen/Core>

namespace braver {

template <class T>
struct LogTraits;

template <>
struct LogTraits<double> {
  static constexpr int kSize = 1;
  static void Write(const double& v, double* out) { out[0] = v; }
};

template <>
struct LogTraits<bool> {
  static constexpr int kSize = 1;
  static void Write(const bool& v, double* out) { out[0] = v ? 1.0 : 0.0; }
};

template <int N>
struct LogTraits<Eigen::Matrix<double, N, 1>> {
  static_assert(N > 0, "only fixed-size vectors can be logged");
  static constexpr int kSize = N;
  static void Write(const Eigen::Matrix<double, N, 1>& v, double* out) {
    for (int i = 0; i < N; ++i) out[i] = v[i];
  }
};

}  // namespace braver
