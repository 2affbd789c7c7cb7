#include "systems/sensors/gaussian_stream.h"

#include <cmath>
#include <numbers>

namespace braver {

double GaussianStream::Next() {
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  constexpr double kTwoPow53 = 9007199254740992.0;
  const double u1 = (static_cast<double>(engine_() >> 11) + 1.0) / kTwoPow53;  // (0, 1]
  const double u2 = static_cast<double>(engine_() >> 11) / kTwoPow53;          // [0, 1)
  const double r = std::sqrt(-2.0 * std::log(u1));
  const double a = 2.0 * std::numbers::pi * u2;
  spare_ = r * std::sin(a);
  has_spare_ = true;
  return r * std::cos(a);
}

}  // namespace braver
