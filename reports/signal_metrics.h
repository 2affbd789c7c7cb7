#pragma once
// Figures of merit of a sampled signal against a reference, for the reproduction report:
//   FitSine:  least squares y_k ~ a sin(w t_k) + b cos(w t_k) + c at the known angular frequency
//             w = 2 pi / period; amplitude = sqrt(a^2 + b^2), residual_rms = the RMS of what the
//             sine does not explain (the noise a filter let through), both in the signal's unit.
//   BestLag:  the delay d in [0, max_lag] (a whole number of samples) that maximises the
//             normalised correlation of y(t) with x(t - d): how late an estimate follows the truth.
// Samples with t < t0 are left out. Uniform sampling is assumed for BestLag.
#include <vector>

namespace braver {

struct SineFit {
  double amplitude = 0.0;     // same unit as the signal
  double offset = 0.0;        // c
  double residual_rms = 0.0;  // same unit
};

struct Lag {
  double delay_s = 0.0;
  double correlation = 0.0;  // in [-1, 1] at that delay
};

SineFit FitSine(const std::vector<double>& t, const std::vector<double>& y, double period_s, double t0_s);
Lag BestLag(const std::vector<double>& t, const std::vector<double>& x, const std::vector<double>& y, double t0_s,
            double max_lag_s);

}  // namespace braver
