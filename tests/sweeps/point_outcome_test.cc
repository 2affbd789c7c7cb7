// PointOutcome: the status of an exit, and outcome.json read back exactly.
#include "sweeps/point_outcome.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace braver {
namespace {

TEST(PointOutcome, ExitThreeIsAFallNotAFailure) {
  PointOutcome o;
  o.exit_status = 0;
  EXPECT_STREQ(o.StatusName(), "ok");
  o.exit_status = 3;
  EXPECT_STREQ(o.StatusName(), "fell");
  o.exit_status = 2;
  EXPECT_STREQ(o.StatusName(), "failed");
  o.exit_status = -1;
  o.signal = 11;
  EXPECT_STREQ(o.StatusName(), "failed");
  EXPECT_EQ(o.Describe().rfind("signal 11 (", 0), 0u);
  o.signal = 0;
  o.exit_status = 0;
  o.timed_out = true;
  EXPECT_STREQ(o.StatusName(), "failed");
}

TEST(PointOutcome, JsonRoundTripKeepsControlCharactersAndQuotes) {
  const std::string dir = testing::TempDir() + "/point_outcome";
  std::filesystem::create_directories(dir);
  PointOutcome o;
  o.key = "run\x1fwalk\x1f--x\x1f\"q\"\\";
  o.exit_status = 1;
  o.wall_s = 1.25;
  o.stderr_tail = "line 1\nline\t2 \x1b[0m";
  o.note = "n";
  o.Write(dir + "/outcome.json");
  const auto r = PointOutcome::Read(dir + "/outcome.json");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->key, o.key);
  EXPECT_EQ(r->exit_status, 1);
  EXPECT_DOUBLE_EQ(r->wall_s, 1.25);
  EXPECT_EQ(r->stderr_tail, o.stderr_tail);
  EXPECT_EQ(r->note, "n");
  EXPECT_FALSE(PointOutcome::Read(dir + "/missing.json"));
  std::ofstream(dir + "/partial.json") << "{\n  \"key\": \"x\",\n  \"stat";
  EXPECT_FALSE(PointOutcome::Read(dir + "/partial.json"));
}

}  // namespace
}  // namespace braver
