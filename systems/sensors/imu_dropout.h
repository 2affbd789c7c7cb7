#pragma once
// ImuDropout: IMU samples lost during a window (fault injection). Inside [start, start +
// duration) (s, sample time) every field of the sample is NaN (f, omega and R: what a reader of a
// lost packet sees); outside it the sample passes unchanged. Consumers must cope: the
// estimators hold their outputs and count the samples in EstimatorHealth::bad_samples, the
// attitude filter holds its attitude.
//
// Ports:
//   input  in   ImuSample  the IMU's sample
//   output out  ImuSample  the same, or all NaN inside the window; feedthrough from `in`
#include <string>

#include "systems/framework/context.h"
#include "systems/framework/system.h"
#include "systems/sensors/imu_sample.h"

namespace braver {

class ImuDropout final : public System {
 public:
  // start_s >= 0, duration_s >= 0, period_s > 0 (s). Throws InputError naming the parameter.
  ImuDropout(std::string name, double start_s, double duration_s, double period_s = 2e-3);
  std::string kind() const override { return "ImuDropout"; }
  InputPort<ImuSample> in() const { return in_; }
  OutputPort<ImuSample> out() const { return out_; }
  // Whether sample time t is inside the window.
  bool Lost(double t) const { return t >= start_ - 1e-9 && t < end_ - 1e-9; }

 private:
  void Calc(const Context& c, ImuSample* out) const;
  double start_, end_;
  InputPort<ImuSample> in_;
  OutputPort<ImuSample> out_;
};

}  // namespace braver
