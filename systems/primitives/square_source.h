#pragma once
// SquareSource<N>: a square wave of frequency f starting at start_s,
//
//   y(t) = 0                                    for t < start_s,
//   y(t) = +amplitude  if floor((t - start_s) 2 f) is even   (first half of each cycle),
//          -amplitude  otherwise                              (second half),
//
// per-component amplitude. Times within kEdgeTolerance (1 ns) of an edge count as past it.
//
// Ports:
//   output y  Vector<N>  the wave (unit of amplitude); no inputs
// Parameters: amplitude (finite), frequency_hz (Hz, > 0), start_s (s, finite), period (s, >= 0).
#include <Eigen/Core>
#include <cmath>
#include <string>

#include "systems/framework/context.h"
#include "systems/framework/system.h"
#include "systems/primitives/parameter_checks.h"
#include "systems/primitives/source_timing.h"

namespace braver {

template <int N>
class SquareSource final : public System {
 public:
  using Vec = Eigen::Matrix<double, N, 1>;

  SquareSource(std::string name, const Vec& amplitude, double frequency_hz, double start_s = 0.0,
               double period_s = 0.0)
      : System(std::move(name)), amplitude_(amplitude), frequency_(frequency_hz), start_(start_s) {
    CheckFinite(*this, "amplitude", amplitude_);
    CheckPositive(*this, "frequency_hz", frequency_hz, "Hz");
    CheckFinite(*this, "start_s", start_, "s");
    CheckPeriod(*this, period_s, false);
    DeclarePeriod(period_s);
    y_ = DeclareOutput<Vec>("y", "", &SquareSource::CalcY, {}, Vec::Zero());
  }

  std::string kind() const override { return "SquareSource<" + std::to_string(N) + ">"; }
  OutputPort<Vec> y() const { return y_; }
  Vec ValueAt(double t) const {
    const double since = t - start_ + kEdgeTolerance;
    if (since < 0.0) return Vec::Zero();
    const double half_cycles = std::floor(since * 2.0 * frequency_);
    return std::fmod(half_cycles, 2.0) == 0.0 ? amplitude_ : Vec(-amplitude_);
  }

 private:
  void CalcY(const Context& ctx, Vec* y) const { *y = ValueAt(ctx.time()); }

  Vec amplitude_;
  double frequency_, start_;
  OutputPort<Vec> y_;
};

extern template class SquareSource<1>;
extern template class SquareSource<2>;
extern template class SquareSource<3>;
extern template class SquareSource<6>;
extern template class SquareSource<12>;

}  // namespace braver
