#pragma once
// UnitDelay<N>: delays its input by one sample of its own period,
//
//   y_k = u_{k-1},   y_0 = `initial` (default 0)      (z^-1)
//
// The output reads only the state, so it has no direct feedthrough and breaks algebraic loops
// (a loop Gain -> UnitDelay -> Gain builds; Gain -> Gain does not).
//
// Ports:
//   input  u  Vector<N>  the signal (any unit)
//   output y  Vector<N>  the previous sample of u, same unit; no feedthrough
// Parameters: period (s, >= 0; 0: every base step, i.e. a delay of one base step), initial.
// State: the last sampled input (reset to `initial` by Initialize).
#include <Eigen/Core>
#include <string>

#include "systems/framework/context.h"
#include "systems/framework/system.h"
#include "systems/primitives/parameter_checks.h"

namespace braver {

template <int N>
class UnitDelay final : public System {
 public:
  using Vec = Eigen::Matrix<double, N, 1>;

  // period_s: s (>= 0). initial: y_0.
  explicit UnitDelay(std::string name, double period_s = 0.0, const Vec& initial = Vec::Zero())
      : System(std::move(name)), initial_(initial) {
    CheckPeriod(*this, period_s, false);
    CheckFinite(*this, "initial", initial_);
    DeclarePeriod(period_s);
    u_ = DeclareInput<Vec>("u");
    y_ = DeclareOutput<Vec>("y", "", &UnitDelay::CalcY, {}, Vec::Zero());
    held_ = DeclareState<Vec>("held", [v = initial_] { return v; });
  }

  std::string kind() const override { return "UnitDelay<" + std::to_string(N) + ">"; }
  InputPort<Vec> u() const { return u_; }
  OutputPort<Vec> y() const { return y_; }

  void Initialize(Context& ctx) const override { ctx.mutable_state(held_) = initial_; }
  void Update(Context& ctx) const override { ctx.mutable_state(held_) = ctx.input(u_); }

 private:
  void CalcY(const Context& ctx, Vec* y) const { *y = ctx.state(held_); }

  Vec initial_;
  InputPort<Vec> u_;
  OutputPort<Vec> y_;
  StateIndex<Vec> held_;
};

extern template class UnitDelay<1>;
extern template class UnitDelay<2>;
extern template class UnitDelay<3>;
extern template class UnitDelay<6>;
extern template class UnitDelay<12>;

}  // namespace braver
