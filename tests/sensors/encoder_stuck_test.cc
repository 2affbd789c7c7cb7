// EncoderStuck: joint j repeats its last reading before the window inside it, then follows the
// input again; other joints are untouched.
#include "systems/sensors/encoder_stuck.h"

#include <gtest/gtest.h>

#include "tests/block_test_util.h"

namespace braver {
namespace {

JointSample Reading(int k) {
  JointSample s;
  for (int j = 0; j < 6; ++j) {
    s.q[j] = 0.01 * k + j;
    s.qd[j] = -0.02 * k + j;
  }
  return s;
}

TEST(EncoderStuck, HoldsTheLastReadingBeforeTheWindow) {
  EncoderStuck e("stuck", 2, 0.1, 0.05, 2e-3);  // samples 50..74 stuck at sample 49's reading
  test::Harness<JointSample, JointSample> h(e);
  for (int k = 0; k < 120; ++k) {
    const JointSample y = h.Step(Reading(k));
    const bool stuck = k >= 50 && k < 75;
    const JointSample expect = Reading(k);
    for (int j = 0; j < 6; ++j) {
      if (j == 2 && stuck) {
        EXPECT_EQ(y.q[j], Reading(49).q[j]) << k;
        EXPECT_EQ(y.qd[j], Reading(49).qd[j]) << k;
      } else {
        EXPECT_EQ(y.q[j], expect.q[j]) << k << " " << j;
        EXPECT_EQ(y.qd[j], expect.qd[j]) << k << " " << j;
      }
    }
  }
}

TEST(EncoderStuck, RejectsBadJointAndWindowNamingThem) {
  test::ExpectInputError([] { EncoderStuck("s", 6, 1, 1); }, {"'s'", "joint"});
  test::ExpectInputError([] { EncoderStuck("s", 0, -1, 1); }, {"start"});
  test::ExpectInputError([] { EncoderStuck("s", 0, 1, -1); }, {"duration"});
}

}  // namespace
}  // namespace braver
