#pragma once
// GaussianStream: a seeded stream of standard normal numbers for the sensor models, the same on
// every standard library. The same algorithm as systems/primitives/NormalSampler (kept here
// because the sensors layer depends on the framework and the plants only, not on primitives):
// std::mt19937_64 (whose sequence the C++ standard fixes) and Box-Muller on two 53-bit
// uniforms,
//   u1 in (0, 1], u2 in [0, 1),  r = sqrt(-2 ln u1),  z0 = r cos(2 pi u2),  z1 = r sin(2 pi u2),
// z1 kept for the next call. A plain value without heap memory: copying it copies the position
// in the stream, so it can live in a Context as discrete state.
#include <cstdint>
#include <random>

namespace braver {

class GaussianStream {
 public:
  explicit GaussianStream(std::uint64_t seed = 0) : engine_(seed) {}
  // The next N(0, 1) number.
  double Next();

 private:
  std::mt19937_64 engine_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace braver
