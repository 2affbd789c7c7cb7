#pragma once
// Demux<N>: splits a vector into its N scalar components, y_i = u_i.
//
// Ports:
//   input  u             Vector<N>  the vector
//   outputs y0 .. y{N-1} double     its components; each has direct feedthrough from u
// Parameters: period (s, >= 0).
#include <Eigen/Core>
#include <array>
#include <string>

#include "systems/framework/context.h"
#include "systems/framework/system.h"
#include "systems/primitives/parameter_checks.h"

namespace braver {

template <int N>
class Demux final : public System {
 public:
  using Vec = Eigen::Matrix<double, N, 1>;

  explicit Demux(std::string name, double period_s = 0.0) : System(std::move(name)) {
    CheckPeriod(*this, period_s, false);
    DeclarePeriod(period_s);
    u_ = DeclareInput<Vec>("u");
    for (int i = 0; i < N; ++i) {
      // Output i's calc is CalcComponent<i>: one member function per component, no captures.
      y_[i] = DeclareComponent(i, std::make_integer_sequence<int, N>{});
    }
  }

  std::string kind() const override { return "Demux<" + std::to_string(N) + ">"; }
  InputPort<Vec> u() const { return u_; }
  OutputPort<double> y(int i) const { return y_.at(i); }

 private:
  template <int I>
  void CalcComponent(const Context& ctx, double* y) const {
    *y = ctx.input(u_)[I];
  }

  template <int... I>
  OutputPort<double> DeclareComponent(int i, std::integer_sequence<int, I...>) {
    using Calc = void (Demux::*)(const Context&, double*) const;
    static constexpr Calc kCalcs[] = {&Demux::CalcComponent<I>...};
    return DeclareOutput<double>("y" + std::to_string(i), "", kCalcs[i], {u_.index}, 0.0);
  }

  InputPort<Vec> u_;
  std::array<OutputPort<double>, N> y_;
};

extern template class Demux<1>;
extern template class Demux<2>;
extern template class Demux<3>;
extern template class Demux<6>;
extern template class Demux<12>;

}  // namespace braver
