#pragma once
// Helpers for the block tests of primitives and sensors: error-message checks, a harness that
// drives a one-input block without a diagram, and a "[ measured ]" printout.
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
    for (const auto& p : parts)
      EXPECT_NE(what.find(p), std::string::npos) << "'" << p << "' not in: " << what;
  }
}

// Drives a block with one input of type In and a first output of type Out directly, without a
// diagram: Step(u) computes the output at the current sample from u and the state, then runs
// Update (the Simulator's order within one sample). For long runs of a block's own math.
template <class In, class Out>
class Harness {
 public:
  explicit Harness(const System& block) : block_(block), ctx_(block, &time_) {
    ctx_.set_input_source(0, &u_);
    for (int i = 1; i < block.num_inputs(); ++i) ctx_.set_input_source(i, ctx_.default_storage(i));  // defaults, if any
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
  Context& context() { return ctx_; }

 private:
  const System& block_;
  double time_ = 0.0;
  In u_{};
  Context ctx_;
};

// Prints a measured number so that it shows in the test log.
inline void Report(const std::string& what, double value) {
  std::printf("[ measured ] %s = %.3e\n", what.c_str(), value);
  ::testing::Test::RecordProperty(what, std::to_string(value));
}

}  // namespace braver::test
