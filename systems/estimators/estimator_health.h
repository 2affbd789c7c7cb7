#pragma once
// EstimatorHealth: the `health` output of every estimator block, for logs and for the
// controller to act on.
//   valid        true when this sample's output is a fresh estimate; false when the block held
//                its last output (a non-finite input, a singular leg, or the first sample of a
//                differencing block)
//   bad_samples  samples so far whose inputs held a NaN or an Inf (the output was held and the
//                block's filters were frozen; it restarts cleanly at the next finite sample)
//   singular     InteractionForceEstimator only: bit i set when stance leg i's Jacobian is near
//                singular at this sample (its force is held); 0 elsewhere
// Logged (LogTraits) as 3 numbers: valid (0/1), bad_samples, singular.
#include "systems/framework/log_traits.h"

namespace braver {

struct EstimatorHealth {
  static constexpr const char* kTypeName = "EstimatorHealth";
  bool valid = false;
  int bad_samples = 0;
  int singular = 0;
};

template <>
struct LogTraits<EstimatorHealth> {
  static constexpr int kSize = 3;
  static void Write(const EstimatorHealth& h, double* out) {
    out[0] = h.valid ? 1.0 : 0.0;
    out[1] = h.bad_samples;
    out[2] = h.singular;
  }
};

}  // namespace braver
