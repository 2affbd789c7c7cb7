#pragma once
// Helpers for the sensor block tests.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

#include "systems/framework/context.h"
#include "systems/framework/input_error.h"
#include "systems/framework/system.h"

namespace braver::test {

// Expects `f()` to throw InputError whose message contains every one of `parts`.
template <class F>
void ExpectInputError(F f, const std::vector<std::string>& parts) {
  try {
    f();
    ADD_FAILURE() << "no InputError thrown; expected one mentioning '" << parts.front() << "'";
  } catch (const InputError& e) {
    const std::string what = e.what();
    for (const auto& p : parts) EXPECT_NE(what.find(p), std::string::npos) << "'" << p << "' not in: " << what;
  }
}

// Drives a one-input block directly, without a diagram: Step(u) computes output 0 at the current
// sample from u and the state, then runs Update (the Simulator's order within one sample).
template <class In, class Out>
class SensorHarness {
 public:
  explicit SensorHarness(const System& block) : block_(block), ctx_(block, &time_) {
    ctx_.set_input_source(0, &u_);
    block_.Initialize(ctx_);
  }
  Out Step(const In& u) {
    u_ = u;
    Out y;
    block_.output_info(0).calc(ctx_, &y);
    block_.Update(ctx_);
    time_ += block_.period();
    return y;
  }

 private:
  const System& block_;
  double time_ = 0.0;
  In u_{};
  Context ctx_;
};

// Prints a measured number so that it shows in the test log.
inline void Report(const std::string& what, double value) {
  std::printf("[ measured ] %s = %.6g\n", what.c_str(), value);
  ::testing::Test::RecordProperty(what, std::to_string(value));
}

}  // namespace braver::test
