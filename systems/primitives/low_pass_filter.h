#pragma once
// LowPassFilter<N>: first-order discrete low-pass filter, the paper's eq. 4,
//
//   Y(z) = (1 - g) / (1 - g z^-1) U(z),   g = exp(-lambda dt),   lambda = 2 pi f_c,
//
// i.e. per component, at the block's k-th sample (k = 0, 1, ...):
//
//   y_k = g y_{k-1} + (1 - g) u_k,        y_{-1} = `initial` (default 0).
//
// Units: cutoff in Hz, lambda in rad/s. The parameter `cutoff_hz` is f_c in Hz and the filter
// uses lambda = 2 pi f_c rad/s; dt is the block's own sample period (`period`, s, required > 0).
// (The paper's Fig. 6 "cut-off 500 Hz" at 500 Hz gives g = exp(-2 pi) = 0.0019: nearly y = u.)
// A unit step u_k = 1 from y_{-1} = 0 gives y_k = 1 - g^(k+1). Feeding u == `initial` keeps y
// constant from the first sample.
//
// Ports:
//   input  u  Vector<N>  the signal (any unit)
//   output y  Vector<N>  the filtered signal, same unit; direct feedthrough from u (y_k uses u_k)
// State: y_{k-1}, the output of the previous sample (reset to `initial` by Initialize).
#include <Eigen/Core>
#include <cmath>
#include <numbers>
#include <string>

#include "systems/framework/context.h"
#include "systems/framework/system.h"
#include "systems/primitives/parameter_checks.h"

namespace braver {

template <int N>
class LowPassFilter final : public System {
 public:
  using Vec = Eigen::Matrix<double, N, 1>;

  // cutoff_hz: f_c, Hz (> 0). period_s: dt, s (> 0). initial: y_{-1}.
  LowPassFilter(std::string name, double cutoff_hz, double period_s,
                const Vec& initial = Vec::Zero())
      : System(std::move(name)), cutoff_hz_(cutoff_hz), initial_(initial) {
    CheckPositive(*this, "cutoff_hz", cutoff_hz, "Hz");
    CheckPeriod(*this, period_s, true);
    CheckFinite(*this, "initial", initial_);
    DeclarePeriod(period_s);
    g_ = std::exp(-2.0 * std::numbers::pi * cutoff_hz * period_s);
    u_ = DeclareInput<Vec>("u");
    y_ = DeclareOutput<Vec>("y", "", &LowPassFilter::CalcY, {u_.index}, Vec::Zero());
    y_prev_ = DeclareState<Vec>("y_prev", [v = initial_] { return v; });
  }

  std::string kind() const override { return "LowPassFilter<" + std::to_string(N) + ">"; }
  InputPort<Vec> u() const { return u_; }
  OutputPort<Vec> y() const { return y_; }
  double cutoff_hz() const { return cutoff_hz_; }
  // The pole g = exp(-2 pi f_c dt).
  double pole() const { return g_; }

  void Initialize(Context& ctx) const override { ctx.mutable_state(y_prev_) = initial_; }
  void Update(Context& ctx) const override { Step(ctx, &ctx.mutable_state(y_prev_)); }

 private:
  void CalcY(const Context& ctx, Vec* y) const { Step(ctx, y); }
  // y = g y_prev + (1 - g) u; `out` may alias the state (each component is read before written).
  void Step(const Context& ctx, Vec* out) const {
    *out = g_ * ctx.state(y_prev_) + (1.0 - g_) * ctx.input(u_);
  }

  double cutoff_hz_;
  double g_ = 0.0;
  Vec initial_;
  InputPort<Vec> u_;
  OutputPort<Vec> y_;
  StateIndex<Vec> y_prev_;
};

extern template class LowPassFilter<1>;
extern template class LowPassFilter<2>;
extern template class LowPassFilter<3>;
extern template class LowPassFilter<6>;
extern template class LowPassFilter<12>;

}  // namespace braver
