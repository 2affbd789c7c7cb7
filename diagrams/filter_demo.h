#pragma once
// The filter demo (the framework's first diagram): a 0.5 Hz sine source -> seeded Gaussian noise
// -> the paper's first-order low-pass (eq. 4) -> the moving-average filter (eq. 18) -> a log.
// Built in C++ here and as the text spec diagrams/specs/filter_demo.yaml; both give the same
// diagram (tests/diagrams/filter_demo_test.cc).
#include <cstdint>
#include <memory>

#include "systems/framework/diagram.h"
#include "systems/framework/log_sink.h"

namespace braver {

struct FilterDemoOptions {
  std::uint64_t seed = 1;
  double duration_s = 10.0;     // the log holds this long a run
  double amplitude = 1.0;       // sine amplitude (unitless signal)
  double frequency_hz = 0.5;    // sine frequency
  double noise_stddev = 0.2;    // Gaussian noise standard deviation
  double cutoff_hz = 5.0;       // low-pass cut-off (lambda = 2 pi cutoff_hz rad/s)
  int window = 25;              // moving-average window, samples at 500 Hz (50 ms)
};

struct FilterDemo {
  std::unique_ptr<Diagram> diagram;
  const LogSink* log = nullptr;  // owned by the diagram
};

FilterDemo BuildFilterDemo(const FilterDemoOptions& options = {});

}  // namespace braver
