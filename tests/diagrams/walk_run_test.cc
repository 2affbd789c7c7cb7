// RunWalk: the same options give byte-identical logs and summaries (every random source is
// seeded; numbers are written in their shortest exact form), and a different seed does not.
#include "diagrams/walk_run.h"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <sstream>

#include "plants/disturbance_spec.h"
#include "tests/block_test_util.h"
#include "tests/summary_json.h"

namespace braver {
namespace {

struct Outputs {
  std::string csv, summary;
};

std::string Slurp(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
}

Outputs RunSeeded(unsigned long seed, const std::string& name) {
  WalkOptions o;
  o.duration_s = 2.0;
  o.speed = 0.1;
  o.imu.gyro_noise_stddev.setConstant(0.5);
  o.imu.accel_noise_stddev.setConstant(0.2);
  o.imu.seed = seed;
  o.observers = {"proposed", "gm:10", "gm:1"};
  o.compensation = true;
  o.estimated_state = true;
  o.disturbances = DisturbanceSpec::ParseAll({"force:y:sine:amp=5:period=2", "force:x:pulse:amp=30:start=1:duration=0.1"});
  const WalkResult r = RunWalk(o);
  const std::string path = testing::TempDir() + "/walk_run_" + name + ".csv";
  r.loop.log->WriteCsv(r.log_context(), path);
  return {Slurp(path), ToJson(r.summary)};
}

TEST(WalkRun, TheSameSeedGivesByteIdenticalLogsAndSummaries) {
  const Outputs a = RunSeeded(7, "a"), b = RunSeeded(7, "b"), c = RunSeeded(8, "c");
  ASSERT_GT(a.csv.size(), 100000u);  // 1000 rows of about 100 columns
  EXPECT_TRUE(a.csv == b.csv) << "log.csv differs between two runs with seed 7";
  EXPECT_EQ(test::WithoutWallClock(a.summary), test::WithoutWallClock(b.summary));
  EXPECT_NE(a.csv, c.csv) << "the seed does not reach the noise";
  EXPECT_NE(a.summary.find("\"fell\": false"), std::string::npos) << a.summary;
}

// Speed profiles (issue 13): the commanded distance in closed form and the parser.
TEST(CommandedDistance, ConstantSpeedIsSpeedTimesTime) {
  WalkOptions o;
  o.speed = 0.3;
  EXPECT_NEAR(CommandedDistance(o, 20.0), 6.0, 1e-12);
}

// 0.2 m/s held until 1 s, ramp to 0.6 by 3 s, held: 0.2 + (0.2 + 0.6) / 2 * 2 + 0.6 (t - 3).
TEST(CommandedDistance, ProfileIsTheAreaUnderThePiecewiseLinearSpeed) {
  WalkOptions o;
  o.speed = 5.0;  // ignored with a profile
  o.speed_profile = {{1.0, 0.2}, {3.0, 0.6}};
  EXPECT_NEAR(CommandedDistance(o, 0.5), 0.1, 1e-12);
  EXPECT_NEAR(CommandedDistance(o, 2.0), 0.2 + 0.5 * (0.2 + 0.4) * 1.0, 1e-12);
  EXPECT_NEAR(CommandedDistance(o, 3.0), 0.2 + 0.8, 1e-12);
  EXPECT_NEAR(CommandedDistance(o, 10.0), 1.0 + 0.6 * 7.0, 1e-12);
}

TEST(ParseSpeedProfile, ReadsKnots) {
  const auto k = ParseSpeedProfile("0:0,2.5:0.5,10:-0.25", -0.7, 0.7);
  ASSERT_EQ(k.size(), 3u);
  EXPECT_EQ(k[1], Eigen::Vector2d(2.5, 0.5));
  EXPECT_EQ(k[2], Eigen::Vector2d(10.0, -0.25));
}

TEST(ParseSpeedProfile, BadTextNamesTheEntry) {
  test::ExpectInputError([] { ParseSpeedProfile("", -1, 1); }, {"--speed-profile", "empty"});
  test::ExpectInputError([] { ParseSpeedProfile("0:0,1", -1, 1); }, {"--speed-profile", "'1'", "t0:v0"});
  test::ExpectInputError([] { ParseSpeedProfile("0:0,1:x", -1, 1); }, {"'1:x'"});
  test::ExpectInputError([] { ParseSpeedProfile("0:0,,1:0", -1, 1); }, {"bad entry ''"});
  test::ExpectInputError([] { ParseSpeedProfile("0:0,1:nan", -1, 1); }, {"'1:nan'"});
  test::ExpectInputError([] { ParseSpeedProfile("1:0,1:0.2", -1, 1); }, {"increase strictly", "'1:0.2'"});
  test::ExpectInputError([] { ParseSpeedProfile("-1:0", -1, 1); }, {">= 0", "'-1:0'"});
  test::ExpectInputError([] { ParseSpeedProfile("0:0,1:0.9", -0.7, 0.7); }, {"0.9 m/s", "'1:0.9'", "[-0.7, 0.7]"});
}

}  // namespace
}  // namespace braver
