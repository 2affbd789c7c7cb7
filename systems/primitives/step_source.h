#pragma once
// StepSource<N>: y(t) = 0 for t < start_s, amplitude for t >= start_s (per-component amplitude).
// A time within kEdgeTolerance (1 ns) of start_s counts as past it (see source_timing.h).
//
// Ports:
//   output y  Vector<N>  the step (unit of amplitude); no inputs
// Parameters: amplitude (finite), start_s (s, finite), period (s, >= 0).
#include <Eigen/Core>
#include <string>

#include "systems/framework/context.h"
#include "systems/framework/system.h"
#include "systems/primitives/parameter_checks.h"
#include "systems/primitives/source_timing.h"

namespace braver {

template <int N>
class StepSource final : public System {
 public:
  using Vec = Eigen::Matrix<double, N, 1>;

  StepSource(std::string name, const Vec& amplitude, double start_s = 0.0, double period_s = 0.0)
      : System(std::move(name)), amplitude_(amplitude), start_(start_s) {
    CheckFinite(*this, "amplitude", amplitude_);
    CheckFinite(*this, "start_s", start_, "s");
    CheckPeriod(*this, period_s, false);
    DeclarePeriod(period_s);
    y_ = DeclareOutput<Vec>("y", "", &StepSource::CalcY, {}, Vec::Zero());
  }

  std::string kind() const override { return "StepSource<" + std::to_string(N) + ">"; }
  OutputPort<Vec> y() const { return y_; }
  Vec ValueAt(double t) const { return t >= start_ - kEdgeTolerance ? amplitude_ : Vec::Zero(); }

 private:
  void CalcY(const Context& ctx, Vec* y) const { *y = ValueAt(ctx.time()); }

  Vec amplitude_;
  double start_;
  OutputPort<Vec> y_;
};

extern template class StepSource<1>;
extern template class StepSource<2>;
extern template class StepSource<3>;
extern template class StepSource<6>;
extern template class StepSource<12>;

}  // namespace braver
