#pragma once
// PulseSource<N>: a rectangular pulse, y(t) = amplitude for start_s <= t < start_s + duration_s,
// 0 otherwise (per-component amplitude). The interval is half-open so that, sampled every h,
// the pulse lasts duration_s / h samples and its impulse is amplitude * duration_s exactly
// (e.g. a push on the torso). Times within kEdgeTolerance (1 ns) of an edge count as past it.
//
// Ports:
//   output y  Vector<N>  the pulse (unit of amplitude); no inputs
// Parameters: amplitude (finite), start_s (s, finite), duration_s (s, > 0), period (s, >= 0).
#include <Eigen/Core>
#include <string>

#include "systems/framework/context.h"
#include "systems/framework/system.h"
#include "systems/primitives/parameter_checks.h"
#include "systems/primitives/source_timing.h"

namespace braver {

template <int N>
class PulseSource final : public System {
 public:
  using Vec = Eigen::Matrix<double, N, 1>;

  PulseSource(std::string name, const Vec& amplitude, double start_s, double duration_s,
              double period_s = 0.0)
      : System(std::move(name)),
        amplitude_(amplitude),
        start_(start_s),
        end_(start_s + duration_s) {
    CheckFinite(*this, "amplitude", amplitude_);
    CheckFinite(*this, "start_s", start_, "s");
    CheckPositive(*this, "duration_s", duration_s, "s");
    CheckPeriod(*this, period_s, false);
    DeclarePeriod(period_s);
    y_ = DeclareOutput<Vec>("y", "", &PulseSource::CalcY, {}, Vec::Zero());
  }

  std::string kind() const override { return "PulseSource<" + std::to_string(N) + ">"; }
  OutputPort<Vec> y() const { return y_; }
  Vec ValueAt(double t) const {
    const bool on = t >= start_ - kEdgeTolerance && t < end_ - kEdgeTolerance;
    return on ? amplitude_ : Vec::Zero();
  }

 private:
  void CalcY(const Context& ctx, Vec* y) const { *y = ValueAt(ctx.time()); }

  Vec amplitude_;
  double start_, end_;
  OutputPort<Vec> y_;
};

extern template class PulseSource<1>;
extern template class PulseSource<2>;
extern template class PulseSource<3>;
extern template class PulseSource<6>;
extern template class PulseSource<12>;

}  // namespace braver
