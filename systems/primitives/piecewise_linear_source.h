#pragma once
// PiecewiseLinearSource<N>: y(t) interpolated linearly between knots (t_k, y_k), t_0 < t_1 < ...:
//   y(t) = y_k + (t - t_k) / (t_{k+1} - t_k) (y_{k+1} - y_k)   for t_k <= t < t_{k+1},
//   y(t) = y_0 before t_0 and y_last after the last knot (held).
// One knot is a constant. Used for a commanded-speed profile (`run walk --speed-profile`).
//
// Ports:
//   output y  Vector<N>  (unit of the knot values); no inputs
// Parameters: times (s, finite, strictly increasing, at least one), values (finite, one per
// time), period (s, >= 0). The knots are copied at construction; evaluation allocates nothing.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "systems/framework/context.h"
#include "systems/framework/system.h"
#include "systems/primitives/parameter_checks.h"

namespace braver {

template <int N>
class PiecewiseLinearSource final : public System {
 public:
  using Vec = Eigen::Matrix<double, N, 1>;

  PiecewiseLinearSource(std::string name, std::vector<double> times, std::vector<Vec> values, double period_s = 0.0)
      : System(std::move(name)), times_(std::move(times)), values_(std::move(values)) {
    if (times_.empty() || times_.size() != values_.size()) {
      ThrowParameterError(*this, "times", "have at least one knot and one value per time",
                          std::to_string(times_.size()) + " times and " + std::to_string(values_.size()) + " values");
    }
    for (std::size_t k = 0; k < times_.size(); ++k) {
      CheckFinite(*this, "times", times_[k], "s");
      CheckFinite(*this, "values", values_[k]);
      if (k > 0 && !(times_[k] > times_[k - 1])) {
        ThrowParameterError(*this, "times", "increase strictly",
                            FormatValue(times_[k]) + " s after " + FormatValue(times_[k - 1]) + " s");
      }
    }
    CheckPeriod(*this, period_s, false);
    DeclarePeriod(period_s);
    y_ = DeclareOutput<Vec>("y", "", &PiecewiseLinearSource::CalcY, {}, values_.front());
  }

  std::string kind() const override { return "PiecewiseLinearSource<" + std::to_string(N) + ">"; }
  OutputPort<Vec> y() const { return y_; }
  Vec ValueAt(double t) const {
    if (t <= times_.front()) return values_.front();
    for (std::size_t k = 1; k < times_.size(); ++k) {
      if (t < times_[k]) {
        const double s = (t - times_[k - 1]) / (times_[k] - times_[k - 1]);
        return values_[k - 1] + s * (values_[k] - values_[k - 1]);
      }
    }
    return values_.back();
  }

 private:
  void CalcY(const Context& ctx, Vec* y) const { *y = ValueAt(ctx.time()); }

  std::vector<double> times_;
  std::vector<Vec> values_;
  OutputPort<Vec> y_;
};

extern template class PiecewiseLinearSource<1>;
extern template class PiecewiseLinearSource<3>;

}  // namespace braver
