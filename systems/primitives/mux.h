#pragma once
// Mux<N>: gathers N scalars into one vector, y = (u0, u1, ..., u{N-1}).
//
// Ports:
//   inputs u0 .. u{N-1}  double     the components
//   output y             Vector<N>  y_i = u_i; direct feedthrough from every input
// Parameters: period (s, >= 0).
#include <Eigen/Core>
#include <array>
#include <string>

#include "systems/framework/context.h"
#include "systems/framework/system.h"
#include "systems/primitives/parameter_checks.h"

namespace braver {

template <int N>
class Mux final : public System {
 public:
  using Vec = Eigen::Matrix<double, N, 1>;

  explicit Mux(std::string name, double period_s = 0.0) : System(std::move(name)) {
    CheckPeriod(*this, period_s, false);
    DeclarePeriod(period_s);
    for (int i = 0; i < N; ++i) u_[i] = DeclareInput<double>("u" + std::to_string(i));
    y_ = DeclareOutput<Vec>("y", "", &Mux::CalcY, AllInputs(*this), Vec::Zero());
  }

  std::string kind() const override { return "Mux<" + std::to_string(N) + ">"; }
  InputPort<double> u(int i) const { return u_.at(i); }
  OutputPort<Vec> y() const { return y_; }

 private:
  void CalcY(const Context& ctx, Vec* y) const {
    for (int i = 0; i < N; ++i) (*y)[i] = ctx.input(u_[i]);
  }

  std::array<InputPort<double>, N> u_;
  OutputPort<Vec> y_;
};

extern template class Mux<1>;
extern template class Mux<2>;
extern template class Mux<3>;
extern template class Mux<6>;
extern template class Mux<12>;

}  // namespace braver
