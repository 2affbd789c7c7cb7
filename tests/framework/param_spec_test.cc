// ParamSpec: the one format of a parameter's range error, parsing and description.
#include "systems/framework/param_spec.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "systems/framework/input_error.h"

namespace braver {
namespace {

std::string ErrorOf(const ParamSpec& p, double v) {
  try {
    p.Check(v, "block 'lpf' (LowPassFilter)");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

const ParamSpec kCutoff{.name = "cutoff_hz", .unit = "Hz", .default_value = 10.0, .min = 0.0, .max = 250.0,
                        .doc = "f_c, below the Nyquist rate", .min_exclusive = true};

TEST(ParamSpec, RangesShowTheirBoundsAndUnit) {
  EXPECT_EQ(kCutoff.Range(), "(0, 250] Hz");
  EXPECT_EQ((ParamSpec{.name = "k", .min = 1.0, .max = 99.0}.Range()), "[1, 99]");
  EXPECT_EQ((ParamSpec{.name = "k"}.Range()), "(-inf, inf)");
  EXPECT_EQ(kCutoff.Describe(), "cutoff_hz (Hz, default 10, range (0, 250] Hz): f_c, below the Nyquist rate");
}

TEST(ParamSpec, CheckAcceptsTheRangeAndItsClosedEnds) {
  EXPECT_EQ(ErrorOf(kCutoff, 250.0), "(no error)");
  EXPECT_EQ(ErrorOf(kCutoff, 1e-9), "(no error)");
  EXPECT_EQ((ErrorOf(ParamSpec{.name = "k", .min = 1.0, .max = 99.0}, 1.0)), "(no error)");
}

TEST(ParamSpec, CheckRefusesOutsideTheRangeAndNonFinite) {
  EXPECT_EQ(ErrorOf(kCutoff, 0.0),
            "block 'lpf' (LowPassFilter): parameter 'cutoff_hz' = 0 Hz is out of range (0, 250] Hz: f_c, below the Nyquist rate");
  EXPECT_THAT(ErrorOf(kCutoff, 250.5), testing::HasSubstr("= 250.5 Hz is out of range"));
  EXPECT_THAT(ErrorOf(kCutoff, std::nan("")), testing::HasSubstr("= nan Hz is out of range"));
  EXPECT_THAT(ErrorOf(kCutoff, INFINITY), testing::HasSubstr("= inf Hz is out of range"));
}

TEST(ParamSpec, ParseReadsWholeNumbersOnly) {
  EXPECT_DOUBLE_EQ(kCutoff.Parse("10", "x"), 10.0);
  EXPECT_DOUBLE_EQ(kCutoff.Parse("1e2", "x"), 100.0);
  EXPECT_THROW(kCutoff.Parse("10Hz", "x"), InputError);
  EXPECT_THROW(kCutoff.Parse("", "x"), InputError);
  EXPECT_THROW(kCutoff.Parse("ten", "x"), InputError);
  EXPECT_THROW(kCutoff.Parse("300", "x"), InputError);
}

TEST(ParamSpec, DescribeParamsGivesOneLineEach) {
  EXPECT_EQ((DescribeParams({kCutoff, ParamSpec{.name = "n", .default_value = 3.0, .min = 1.0, .max = 9.0, .doc = "count"}}, "- ")),
            "- cutoff_hz (Hz, default 10, range (0, 250] Hz): f_c, below the Nyquist rate\n"
            "- n (default 3, range [1, 9]): count\n");
}

}  // namespace
}  // namespace braver
