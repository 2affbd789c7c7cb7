// `braver rt-check`: it paces the number of samples asked for, the busy work shows in the compute
// time, and bad options are input errors.
#include "apps/rt_check_command.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <regex>

#include "systems/framework/input_error.h"

namespace braver {
namespace {

TEST(RtCheckCommand, PacesTheSamplesAskedForOverTheirWallTime) {
  testing::internal::CaptureStdout();
  const auto t0 = std::chrono::steady_clock::now();
  const int rc = RtCheckCommand({"--seconds", "0.2", "--work-us", "300"});
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const std::string out = testing::internal::GetCapturedStdout();
  EXPECT_EQ(rc, 0);
  // 100 samples of 2 ms, paced: the last one starts 0.198 s after the first (a loaded machine
  // only makes it later).
  EXPECT_THAT(out, testing::HasSubstr("real-time: 100 samples of 2.0 ms"));
  EXPECT_GE(wall, 0.198);
  // Every sample spins 300 us, so the compute p99 is at least that.
  std::smatch m;
  ASSERT_TRUE(std::regex_search(out, m, std::regex("compute p99 ([0-9.]+) us"))) << out;
  EXPECT_GE(std::stod(m[1]), 300.0) << out;
}

TEST(RtCheckCommand, BadOptionsAreInputErrors) {
  EXPECT_THROW(RtCheckCommand({"--seconds", "0"}), InputError);
  EXPECT_THROW(RtCheckCommand({"--seconds", "nan"}), InputError);
  EXPECT_THROW(RtCheckCommand({"--period", "0"}), InputError);
  EXPECT_THROW(RtCheckCommand({"--work-us", "2000"}), InputError);  // not below the 2 ms period
  EXPECT_THROW(RtCheckCommand({"--rt-priority", "100"}), InputError);
  EXPECT_EQ(RtCheckCommand({"--no-such-flag"}), 2);
}

}  // namespace
}  // namespace braver
