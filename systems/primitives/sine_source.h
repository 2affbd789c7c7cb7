#pragma once
// SineSource<N>: y_i(t) = offset_i + amplitude_i sin(2 pi frequency_hz_i t + phase_rad_i).
// Every parameter is per component (the registry broadcasts a single number).
//
// Ports:
//   output y  Vector<N>  the sinusoid (unit of amplitude and offset); no inputs
// Parameters: amplitude, frequency_hz (Hz, >= 0), phase_rad (rad), offset (all finite),
//             period (s, >= 0; the output is evaluated at the block's sample times).
#include <Eigen/Core>
#include <cmath>
#include <numbers>
#include <string>

#include "systems/framework/context.h"
#include "systems/framework/system.h"
#include "systems/primitives/parameter_checks.h"

namespace braver {

template <int N>
class SineSource final : public System {
 public:
  using Vec = Eigen::Matrix<double, N, 1>;

  SineSource(std::string name, const Vec& amplitude, const Vec& frequency_hz,
             const Vec& phase_rad = Vec::Zero(), const Vec& offset = Vec::Zero(),
             double period_s = 0.0)
      : System(std::move(name)),
        amplitude_(amplitude),
        omega_(2.0 * std::numbers::pi * frequency_hz),
        phase_(phase_rad),
        offset_(offset) {
    CheckFinite(*this, "amplitude", amplitude_);
    CheckNonNegative(*this, "frequency_hz", frequency_hz, "Hz");
    CheckFinite(*this, "phase_rad", phase_, "rad");
    CheckFinite(*this, "offset", offset_);
    CheckPeriod(*this, period_s, false);
    DeclarePeriod(period_s);
    y_ = DeclareOutput<Vec>("y", "", &SineSource::CalcY, {}, Vec::Zero());
  }

  std::string kind() const override { return "SineSource<" + std::to_string(N) + ">"; }
  OutputPort<Vec> y() const { return y_; }
  // The formula, for any time t (s).
  Vec ValueAt(double t) const {
    Vec y;
    for (int i = 0; i < N; ++i)
      y[i] = offset_[i] + amplitude_[i] * std::sin(omega_[i] * t + phase_[i]);
    return y;
  }

 private:
  void CalcY(const Context& ctx, Vec* y) const { *y = ValueAt(ctx.time()); }

  Vec amplitude_, omega_, phase_, offset_;
  OutputPort<Vec> y_;
};

extern template class SineSource<1>;
extern template class SineSource<2>;
extern template class SineSource<3>;
extern template class SineSource<6>;
extern template class SineSource<12>;

}  // namespace braver
