// `braver sweep push-map` end to end: a small push (2 N s: 0.23 m/s of the 8.6 kg robot) is
// survived and recovered from, a huge one (30 N s: 3.5 m/s) is not, forward and backward; the
// envelope says 2 N s for both directions and the plots are drawn.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include "tests/apps/sweep_test_util.h"

namespace braver {
namespace {

using namespace sweep_test;

TEST(PushMapCommand, EnvelopeIsTheLargestImpulseSurvived) {
  const std::string d = Fresh("push_map");
  const auto r = RunBraver({"sweep", "push-map", "--out", d, "--directions", "2", "--impulses", "2,30", "--phases", "1",
                            "--push-at", "1.3", "--after", "2.5", "--jobs", "2"});
  ASSERT_EQ(r.exit_status, 0) << r.output;  // falls are results
  EXPECT_THAT(r.output, testing::HasSubstr("4 points (4 run now, 0 already done): 2 ok, 2 fell, 0 failed"));
  EXPECT_EQ(ReadFile(d + "/envelope.csv"),
            "direction_deg,phase,max_impulse_survived_ns,max_impulse_recovered_ns\n0,0,2,2\n180,0,2,2\n");
  const std::string points = ReadFile(d + "/push_map.csv");
  std::istringstream lines(points);
  std::string line;
  std::getline(lines, line);
  EXPECT_EQ(line, "direction_deg,impulse_ns,phase,survived,recovery_s,peak_dv_mps");
  int rows = 0;
  while (std::getline(lines, line)) {
    ++rows;
    std::vector<std::string> c;
    std::stringstream s(line);
    for (std::string x; std::getline(s, x, ',');) c.push_back(x);
    if (line.back() == ',') c.push_back("");
    ASSERT_EQ(c.size(), 6u) << line;
    if (c[1] == "2") {
      EXPECT_EQ(c[3], "1") << line;
      const double rec = std::stod(c[4]), dv = std::stod(c[5]);
      EXPECT_GE(rec, 0.0) << line;
      EXPECT_LE(rec, 1.9) << line;  // the log holds 1.9 s after the push: 1 s hold + at most 0.9 s
      // The push's own velocity change is 2 N s / 8.6 kg = 0.23 m/s; the gait's swing adds to it.
      EXPECT_GT(dv, 0.1) << line;
      EXPECT_LT(dv, 0.6) << line;
    } else {
      EXPECT_EQ(c[3], "0") << line;
    }
  }
  EXPECT_EQ(rows, 4);
  EXPECT_TRUE(std::filesystem::exists(d + "/envelope.png"));
  EXPECT_TRUE(std::filesystem::exists(d + "/heatmap_180.png"));
  EXPECT_THAT(ReadFile(d + "/envelope.md"), testing::HasSubstr("| 180 | 2 (2) | 2 |"));
}

TEST(PushMapCommand, BadImpulsesExit2) {
  const auto r = RunBraver({"sweep", "push-map", "--out", Fresh("push_map_bad"), "--impulses", "2,x"});
  EXPECT_EQ(r.exit_status, 2);
  EXPECT_THAT(r.output, testing::HasSubstr("--impulses: 'x' is not a positive number of N s"));
}

// Without --push-at / --cycle the pushes follow the gait the points walk: the first cycle
// boundary at or after 4 s (start_s + k cycle_s) and cycle_s, of the shipped config or of the
// file passed with --walk-arg=--config=FILE.
TEST(PushMapCommand, PushTimesFollowTheGaitConfig) {
  const std::string d = Fresh("push_map_gait");
  const auto shipped = RunBraver({"sweep", "push-map", "--out", d + "/a", "--directions", "1", "--impulses", "2",
                                  "--phases", "2", "--dry-run"});
  ASSERT_EQ(shipped.exit_status, 0) << shipped.output;
  EXPECT_THAT(shipped.output, testing::HasSubstr(":start=4.3:duration=0.1"));  // 0.3 + 10 x 0.4
  EXPECT_THAT(shipped.output, testing::HasSubstr(":start=4.5:duration=0.1"));  // half a cycle later
  EXPECT_THAT(shipped.output, testing::HasSubstr("--duration 7.8"));           // 4.3 + 0.4 + 0.1 + 3
  std::ofstream(d + "/gait.yaml") << "gait:\n  cycle_s: 0.44\n  start_s: 0.1\n";
  const auto slow = RunBraver({"sweep", "push-map", "--out", d + "/b", "--directions", "1", "--impulses", "2",
                               "--phases", "2", "--walk-arg=--config=" + d + "/gait.yaml", "--dry-run"});
  ASSERT_EQ(slow.exit_status, 0) << slow.output;
  EXPECT_THAT(slow.output, testing::HasSubstr(":start=4.06:duration=0.1"));  // 0.1 + 9 x 0.44
  EXPECT_THAT(slow.output, testing::HasSubstr(":start=4.28:duration=0.1"));
  std::ofstream(d + "/bad.yaml") << "gait:\n  cycle_s: 0\n";
  const auto bad = RunBraver({"sweep", "push-map", "--out", d + "/c", "--walk-arg=--config=" + d + "/bad.yaml", "--dry-run"});
  EXPECT_EQ(bad.exit_status, 2) << bad.output;
  EXPECT_THAT(bad.output, testing::HasSubstr("cycle_s"));
}

}  // namespace
}  // namespace braver
