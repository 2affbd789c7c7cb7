#pragma once
// ZeroOrderHold<N>: samples its input every `period` P seconds and holds it in between,
//
//   y(t) = u(t_k)  for t_k <= t < t_k + P,   t_k = k P.
//
// The block is evaluated only at its sample times and the framework holds outputs between
// samples, so the output is simply the input at the sample (no state). Use it to bring a fast
// signal (e.g. the plant's, every base step) to a slower rate (the 500 Hz controller).
//
// Ports:
//   input  u  Vector<N>  the signal (any unit)
//   output y  Vector<N>  the held sample, same unit; direct feedthrough from u (at the sample
//                        times). Being feedthrough, a hold does not break an algebraic loop: use
//                        UnitDelay for that.
// Parameters: period P (s, > 0).
#include <Eigen/Core>
#include <string>

#include "systems/framework/context.h"
#include "systems/framework/system.h"
#include "systems/primitives/parameter_checks.h"

namespace braver {

template <int N>
class ZeroOrderHold final : public System {
 public:
  using Vec = Eigen::Matrix<double, N, 1>;

  // period_s: P, s (> 0).
  ZeroOrderHold(std::string name, double period_s) : System(std::move(name)) {
    CheckPeriod(*this, period_s, true);
    DeclarePeriod(period_s);
    u_ = DeclareInput<Vec>("u");
    y_ = DeclareOutput<Vec>("y", "", &ZeroOrderHold::CalcY, {u_.index}, Vec::Zero());
  }

  std::string kind() const override { return "ZeroOrderHold<" + std::to_string(N) + ">"; }
  InputPort<Vec> u() const { return u_; }
  OutputPort<Vec> y() const { return y_; }

 private:
  void CalcY(const Context& ctx, Vec* y) const { *y = ctx.input(u_); }

  InputPort<Vec> u_;
  OutputPort<Vec> y_;
};

extern template class ZeroOrderHold<1>;
extern template class ZeroOrderHold<2>;
extern template class ZeroOrderHold<3>;
extern template class ZeroOrderHold<6>;
extern template class ZeroOrderHold<12>;

}  // namespace braver
