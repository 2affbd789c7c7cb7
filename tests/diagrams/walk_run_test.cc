// RunWalk: the same options give byte-identical logs and summaries (every random source is
// seeded; numbers are written in their shortest exact form), and a different seed does not.
#include "diagrams/walk_run.h"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <sstream>

#include "plants/disturbance_spec.h"

namespace braver {
namespace {

struct Outputs {
  std::string csv, summary;
};

std::string Slurp(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
}

// summary.json without its two wall-clock fields (wall_time_s, realtime_factor).
std::string WithoutWallClock(const std::string& json) {
  std::istringstream in(json);
  std::string line, out;
  while (std::getline(in, line))
    if (line.find("\"wall_time_s\"") == std::string::npos && line.find("\"realtime_factor\"") == std::string::npos) out += line + "\n";
  return out;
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
  EXPECT_EQ(WithoutWallClock(a.summary), WithoutWallClock(b.summary));
  EXPECT_NE(a.csv, c.csv) << "the seed does not reach the noise";
  EXPECT_NE(a.summary.find("\"fell\": false"), std::string::npos) << a.summary;
}

}  // namespace
}  // namespace braver
