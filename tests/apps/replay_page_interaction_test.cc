// The replay page's controls in a real browser (headless Chromium in real time, driven by
// tests/apps/replay_page_driver.mjs): the page's "#act=" test hook fires the DOM events a user's
// keys, clicks and menu choices fire, and the test compares the replay's state after each step
// with what the step must do: space plays and pauses, arrows step 0.1 s (shift 1 s) and change
// the speed through 0.1x..4x, playing advances the replay time by speed x the frames' time, the
// scrub slider and a click on a plot seek, the column picker adds a plot of the column. The
// summary table (summary.json) is read from the dumped DOM.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "apps/log_table.h"
#include "systems/framework/data_path.h"
#include "tests/apps/headless_chromium.h"
#include "tests/apps/run_braver.h"

namespace braver {
namespace {

namespace fs = std::filesystem;
using namespace testing_chromium;

int RunBraver(const std::vector<std::string>& args) {
  testing::internal::CaptureStdout();
  const int rc = app_testing::RunBraver(args);
  testing::internal::GetCapturedStdout();
  return rc;
}

std::string Dir(const std::string& name) { return testing::TempDir() + "/replay_page_interaction_test/" + name; }

class ReplayPageInteractionTest : public testing::Test {
 protected:
  static void SetUpTestSuite() {
    fs::remove_all(Dir(""));
    ASSERT_EQ(RunBraver({"run", "walk", "--duration", "3", "--out", Dir("walk")}), 0);
  }
};

// The steps and, after each, the state it must leave (t in s, relative to the log's times).
TEST_F(ReplayPageInteractionTest, KeysSpeedScrubClickAndPickerDriveTheReplay) {
  const LogTable log = LogTable::Read(Dir("walk") + "/log.csv");
  const std::vector<double>& time = log.columns()[0];
  const double t0 = time.front(), t1 = time.back();
  const std::string steps =
      "key:Space,frames:4,key:Space,key:ArrowRight,key:ArrowLeft,key:Shift+ArrowRight,key:Home,"
      "key:ArrowUp,key:ArrowUp,key:ArrowUp,key:Space,frames:1,key:Space,key:Home,speed:0.1,key:ArrowDown,"
      "key:Space,frames:10,key:Space,speed:0.25,scrub:0.9,click:0:0.25,pick:tau_left_hip_joint,key:End";
  const ChromiumRun r = DriveReplayPage(DataDir(), Dir("walk") + "/replay.html", "act=" + steps);
  ASSERT_FALSE(r.timed_out) << r.err;
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const YAML::Node c = YAML::Load(r.out);
  ASSERT_TRUE(c["ok"].as<bool>()) << r.out.substr(0, 2000);
  EXPECT_EQ(c["errors"].size(), 0u) << YAML::Dump(c["errors"]);
  const YAML::Node a = c["actions"];
  ASSERT_EQ(a.size(), 24u) << YAML::Dump(a);
  for (const auto& s : a) EXPECT_FALSE(s["error"]) << s["step"].as<std::string>() << ": " << s["error"].as<std::string>();
  const auto t = [&](int i) { return a[i]["t"].as<double>(); };
  const auto playing = [&](int i) { return a[i]["playing"].as<bool>(); };
  const auto speed = [&](int i) { return a[i]["speed"].as<double>(); };
  for (std::size_t i = 0; i < a.size(); ++i) {
    SCOPED_TRACE(a[i]["step"].as<std::string>());
    EXPECT_EQ(a[i]["speed_menu"].as<double>(), a[i]["speed"].as<double>()) << "the menu shows the speed";
    EXPECT_NEAR(a[i]["scrub"].as<double>(), t(i), 0.002) << "the slider follows the time (0.002 s steps)";
  }
  // Space plays; while playing, each frame advances t by speed x the frame's interval, so over
  // the frames waited t grows by speed x their time (clamped at the end); space pauses. (Few
  // frames each, so that even at 2 frames/s on a loaded machine the 3 s log does not run out.)
  for (int i : {1, 11, 17}) {
    SCOPED_TRACE(a[i]["step"].as<std::string>() + " at " + std::to_string(speed(i)) + "x");
    EXPECT_TRUE(playing(i - 1));
    const double frame_s = a[i]["frame_ms"].as<double>() / 1000;
    EXPECT_GT(frame_s, 0.01) << "the frames took no time";
    EXPECT_NEAR(t(i), std::min(t1, t(i - 1) + speed(i) * frame_s), 0.05 * speed(i));
    EXPECT_FALSE(playing(i + 1));
    EXPECT_EQ(t(i + 1), t(i)) << "paused: the time stays";
  }
  EXPECT_GT(t(1), t(0) + 0.05) << "playing at 1x moved the replay";
  EXPECT_NEAR(t(3), t(2) + 0.1, 1e-9);             // ArrowRight
  EXPECT_NEAR(t(4), t(2), 1e-9);                   // ArrowLeft
  EXPECT_NEAR(t(5), std::min(t1, t(4) + 1), 1e-9); // Shift+ArrowRight
  EXPECT_EQ(t(6), t0);                             // Home
  EXPECT_EQ(speed(6), 1);
  EXPECT_EQ(speed(7), 2);                          // ArrowUp
  EXPECT_EQ(speed(8), 4);
  EXPECT_EQ(speed(9), 4) << "4x is the fastest";
  EXPECT_EQ(speed(14), 0.1);                       // the menu
  EXPECT_EQ(speed(15), 0.1) << "0.1x is the slowest";
  EXPECT_EQ(speed(19), 0.25);
  EXPECT_NEAR(t(20), 0.9, 1e-9);                   // scrub
  EXPECT_THAT(a[20]["time_text"].as<std::string>(), testing::HasSubstr("t = 0.900 s"));
  // The click at a quarter of the plot's width seeks to the time there: the plot spans the log.
  const double left = a[21]["click_x_range"][0].as<double>(), right = a[21]["click_x_range"][1].as<double>();
  EXPECT_NEAR(left, t0, 1e-6);
  EXPECT_NEAR(right, t1, 1e-6);
  EXPECT_NEAR(t(21), t0 + 0.25 * (t1 - t0), (t1 - t0) / 300) << "within one pixel of a >= 300 px plot";
  // The picker's column: a new panel on top, drawn, with every row.
  EXPECT_EQ(a[22]["panels"][0].as<std::string>(), "tau_left_hip_joint");
  EXPECT_EQ(a[22]["panels"].size(), a[21]["panels"].size() + 1);
  EXPECT_EQ(c["plots"][0]["title"].as<std::string>(), "tau_left_hip_joint");
  EXPECT_TRUE(c["plots"][0]["drawn"].as<bool>());
  EXPECT_EQ(c["plots"][0]["points"].as<std::size_t>(), time.size());
  EXPECT_EQ(t(23), t1);                            // End
}

TEST_F(ReplayPageInteractionTest, AnUnknownStepIsReportedNamingIt) {
  const ChromiumRun r = DriveReplayPage(DataDir(), Dir("walk") + "/replay.html", "act=key:Space,jump:3");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const YAML::Node a = YAML::Load(r.out)["actions"];
  ASSERT_EQ(a.size(), 2u);
  EXPECT_THAT(a[1]["error"].as<std::string>(), testing::HasSubstr("unknown test step 'jump:3'"));
}

// summary.json as a table: every field's name and value on the page.
TEST_F(ReplayPageInteractionTest, TheSummaryIsShownAsATable) {
  const ChromiumRun r = DumpDom(FileUrl(Dir("walk") + "/replay.html"));
  ASSERT_FALSE(r.timed_out);
  const std::string table = ElementText(r.out, "summary");
  std::ifstream in(Dir("walk") + "/summary.json");
  const YAML::Node summary = YAML::Load(in);
  ASSERT_GT(summary.size(), 10u);
  for (const auto& kv : summary) {
    const std::string key = kv.first.as<std::string>();
    EXPECT_THAT(table, testing::HasSubstr("<th>" + key + "</th>")) << key;
  }
  EXPECT_THAT(table, testing::HasSubstr("<th>fell</th><td>false</td>"));
  EXPECT_THAT(table, testing::HasSubstr("<th>engine</th><td>" + summary["engine"].as<std::string>() + "</td>"));
}

}  // namespace
}  // namespace braver
