#pragma once
// Constant<N>: y = value, at all times.
//
// Ports:
//   output y  Vector<N>  the value (its unit is the caller's); no inputs
// Parameters: value (finite), period (s, >= 0; only sets when the output is evaluated).
#include <Eigen/Core>
#include <string>

#include "systems/framework/context.h"
#include "systems/framework/system.h"
#include "systems/primitives/parameter_checks.h"

namespace braver {

template <int N>
class Constant final : public System {
 public:
  using Vec = Eigen::Matrix<double, N, 1>;

  Constant(std::string name, const Vec& value, double period_s = 0.0)
      : System(std::move(name)), value_(value) {
    CheckFinite(*this, "value", value_);
    CheckPeriod(*this, period_s, false);
    DeclarePeriod(period_s);
    y_ = DeclareOutput<Vec>("y", "", &Constant::CalcY, {}, value_);
  }

  std::string kind() const override { return "Constant<" + std::to_string(N) + ">"; }
  OutputPort<Vec> y() const { return y_; }
  const Vec& value() const { return value_; }

 private:
  void CalcY(const Context&, Vec* y) const { *y = value_; }

  Vec value_;
  OutputPort<Vec> y_;
};

extern template class Constant<1>;
extern template class Constant<2>;
extern template class Constant<3>;
extern template class Constant<6>;
extern template class Constant<12>;

}  // namespace braver
