#pragma once
// Gain<N>: y = k u, with k a scalar or one gain per component (y_i = k_i u_i).
//
// Ports:
//   input  u  Vector<N>  the signal
//   output y  Vector<N>  the scaled signal; direct feedthrough from u
// Parameters: k (finite; the unit of y is the unit of k times that of u), period (s, >= 0).
#include <Eigen/Core>
#include <string>

#include "systems/framework/context.h"
#include "systems/framework/system.h"
#include "systems/primitives/parameter_checks.h"

namespace braver {

template <int N>
class Gain final : public System {
 public:
  using Vec = Eigen::Matrix<double, N, 1>;

  Gain(std::string name, double k, double period_s = 0.0)
      : Gain(std::move(name), Vec::Constant(k), period_s) {}
  Gain(std::string name, const Vec& k, double period_s = 0.0) : System(std::move(name)), k_(k) {
    CheckFinite(*this, "k", k_);
    CheckPeriod(*this, period_s, false);
    DeclarePeriod(period_s);
    u_ = DeclareInput<Vec>("u");
    y_ = DeclareOutput<Vec>("y", "", &Gain::CalcY, {u_.index}, Vec::Zero());
  }

  std::string kind() const override { return "Gain<" + std::to_string(N) + ">"; }
  InputPort<Vec> u() const { return u_; }
  OutputPort<Vec> y() const { return y_; }
  const Vec& k() const { return k_; }

 private:
  void CalcY(const Context& ctx, Vec* y) const { *y = k_.cwiseProduct(ctx.input(u_)); }

  Vec k_;
  InputPort<Vec> u_;
  OutputPort<Vec> y_;
};

extern template class Gain<1>;
extern template class Gain<2>;
extern template class Gain<3>;
extern template class Gain<6>;
extern template class Gain<12>;

}  // namespace braver
