#pragma once
// Adder<N>: signed sum of K inputs, y = sum_{i<K} s_i u_i, with s_i = +1 or -1 (default all +1).
//
// Ports:
//   inputs u0 .. u{K-1}  Vector<N>  the terms (one unit for all)
//   output y             Vector<N>  their signed sum; direct feedthrough from every input
// Parameters: num_inputs K (>= 1), signs (K values, each +1 or -1; empty: all +1),
//             period (s, >= 0).
#include <Eigen/Core>
#include <string>
#include <vector>

#include "systems/framework/context.h"
#include "systems/framework/system.h"
#include "systems/primitives/parameter_checks.h"

namespace braver {

template <int N>
class Adder final : public System {
 public:
  using Vec = Eigen::Matrix<double, N, 1>;

  Adder(std::string name, int num_inputs, std::vector<double> signs = {}, double period_s = 0.0)
      : System(std::move(name)), signs_(std::move(signs)) {
    if (num_inputs < 1) {
      ThrowParameterError(*this, "num_inputs", "be an integer >= 1", std::to_string(num_inputs));
    }
    if (signs_.empty()) signs_.assign(num_inputs, 1.0);
    const Eigen::Map<const Eigen::VectorXd> s(signs_.data(),
                                              static_cast<Eigen::Index>(signs_.size()));
    if (static_cast<int>(signs_.size()) != num_inputs) {
      ThrowParameterError(*this, "signs",
                          "have one entry per input (" + std::to_string(num_inputs) + ")",
                          FormatValue(s));
    }
    for (double v : signs_) {
      if (v != 1.0 && v != -1.0)
        ThrowParameterError(*this, "signs", "contain only +1 and -1", FormatValue(s));
    }
    CheckPeriod(*this, period_s, false);
    DeclarePeriod(period_s);
    for (int i = 0; i < num_inputs; ++i) u_.push_back(DeclareInput<Vec>("u" + std::to_string(i)));
    y_ = DeclareOutput<Vec>("y", "", &Adder::CalcY, AllInputs(*this), Vec::Zero());
  }

  std::string kind() const override { return "Adder<" + std::to_string(N) + ">"; }
  int num_terms() const { return static_cast<int>(u_.size()); }
  InputPort<Vec> u(int i) const { return u_.at(i); }
  OutputPort<Vec> y() const { return y_; }
  const std::vector<double>& signs() const { return signs_; }

 private:
  void CalcY(const Context& ctx, Vec* y) const {
    y->setZero();
    for (size_t i = 0; i < u_.size(); ++i) {
      if (signs_[i] > 0) {
        *y += ctx.input(u_[i]);
      } else {
        *y -= ctx.input(u_[i]);
      }
    }
  }

  std::vector<double> signs_;
  std::vector<InputPort<Vec>> u_;
  OutputPort<Vec> y_;
};

extern template class Adder<1>;
extern template class Adder<2>;
extern template class Adder<3>;
extern template class Adder<6>;
extern template class Adder<12>;

}  // namespace braver
