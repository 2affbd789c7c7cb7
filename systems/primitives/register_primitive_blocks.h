#pragma once
// RegisterPrimitiveBlocks: makes the primitive blocks available to text specs, each under its
// class name: LowPassFilter, MovingAverage, ZeroOrderHold, UnitDelay, Gain, Saturation,
// Constant, Adder, SineSource, StepSource, PulseSource, SquareSource, GaussianNoise, Mux, Demux.
//
// Parameters common to all:
//   size    N, the vector size (default 1), one of kPrimitiveSizes (the instantiated ones)
//   period  sample period, s (default 0: every base step); required (> 0) for LowPassFilter,
//           MovingAverage and ZeroOrderHold
// and per type (a vector parameter is a number, broadcast to all components, or a list of N):
//   LowPassFilter  cutoff_hz (Hz, required), initial (y_{-1}, default 0)
//   MovingAverage  window (samples, required), enabled (default true)
//   UnitDelay      initial (default 0)
//   Gain           k (required)
//   Saturation     lower, upper (required)
//   Constant       value (required)
//   Adder          num_inputs (default 2), signs (list of +1/-1, default all +1)
//   SineSource     amplitude, frequency_hz (Hz) (required), phase_rad (rad, default 0),
//                  offset (default 0)
//   StepSource     amplitude (required), start_s (s, default 0)
//   PulseSource    amplitude, duration_s (s) (required), start_s (s, default 0)
//   SquareSource   amplitude, frequency_hz (Hz) (required), start_s (s, default 0)
//   GaussianNoise  stddev (required), seed (integer in [0, 2^64), default 0)
// Ports: inputs u (Adder: u0..u{K-1}; Mux: scalars u0..u{N-1}), outputs y (Demux: y0..y{N-1}).
#include <array>

#include "systems/framework/block_registry.h"

namespace braver {

inline constexpr std::array<int, 5> kPrimitiveSizes = {1, 2, 3, 6, 12};

void RegisterPrimitiveBlocks(BlockRegistry& registry);

}  // namespace braver
