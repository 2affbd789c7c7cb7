#pragma once
// NormalSampler: standard normal numbers from a seed, the same on every standard library.
//
// std::mt19937_64's sequence is fixed by the C++ standard, but std::normal_distribution's
// algorithm is not (libstdc++, libc++ and MSVC give different numbers), so the transform is ours:
// Box-Muller on two 53-bit uniforms,
//   u1 in (0, 1], u2 in [0, 1),  r = sqrt(-2 ln u1),  z0 = r cos(2 pi u2),  z1 = r sin(2 pi u2),
// z1 kept for the next call. (Across C libraries log/cos/sin may differ in the last ulp.)
// A plain value (no heap memory): copying it copies the stream's position.
#include <cstdint>
#include <random>

namespace braver {

class NormalSampler {
 public:
  explicit NormalSampler(std::uint64_t seed = 0) : engine_(seed) {}
  // The next N(0, 1) number.
  double Next();

 private:
  std::mt19937_64 engine_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace braver
