#pragma once
// Saturation<N>: clamps each component to its limits, y_i = min(max(u_i, lower_i), upper_i).
// A NaN input component passes through as NaN (so that stop conditions can see it).
//
// Ports:
//   input  u  Vector<N>  the signal
//   output y  Vector<N>  the clamped signal, same unit; direct feedthrough from u
// Parameters: lower, upper (per component, finite, lower <= upper; unit of u), period (s, >= 0).
#include <Eigen/Core>
#include <string>

#include "systems/framework/context.h"
#include "systems/framework/system.h"
#include "systems/primitives/parameter_checks.h"

namespace braver {

template <int N>
class Saturation final : public System {
 public:
  using Vec = Eigen::Matrix<double, N, 1>;

  Saturation(std::string name, double lower, double upper, double period_s = 0.0)
      : Saturation(std::move(name), Vec::Constant(lower), Vec::Constant(upper), period_s) {}
  Saturation(std::string name, const Vec& lower, const Vec& upper, double period_s = 0.0)
      : System(std::move(name)), lower_(lower), upper_(upper) {
    CheckFinite(*this, "lower", lower_);
    CheckFinite(*this, "upper", upper_);
    for (int i = 0; i < N; ++i) {
      if (lower_[i] > upper_[i]) {
        ThrowParameterError(*this, "lower", "be <= 'upper' in every component",
                            "lower " + FormatValue(lower_[i]) + " > upper " +
                                FormatValue(upper_[i]) + " in component " + std::to_string(i));
      }
    }
    CheckPeriod(*this, period_s, false);
    DeclarePeriod(period_s);
    u_ = DeclareInput<Vec>("u");
    y_ = DeclareOutput<Vec>("y", "", &Saturation::CalcY, {u_.index}, Vec::Zero());
  }

  std::string kind() const override { return "Saturation<" + std::to_string(N) + ">"; }
  InputPort<Vec> u() const { return u_; }
  OutputPort<Vec> y() const { return y_; }

 private:
  void CalcY(const Context& ctx, Vec* y) const {
    const Vec& u = ctx.input(u_);
    for (int i = 0; i < N; ++i)
      (*y)[i] = u[i] < lower_[i] ? lower_[i] : (u[i] > upper_[i] ? upper_[i] : u[i]);
  }

  Vec lower_, upper_;
  InputPort<Vec> u_;
  OutputPort<Vec> y_;
};

extern template class Saturation<1>;
extern template class Saturation<2>;
extern template class Saturation<3>;
extern template class Saturation<6>;
extern template class Saturation<12>;

}  // namespace braver
