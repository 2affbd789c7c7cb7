// ReplayPage in a real browser: pages made from short runs (1.5 s of walking) opened from
// file:// in headless Chromium. The page's self-check (<pre id="braver-check">, JSON) is read
// with --dump-dom and compared with the CSV and the URDF read here; screenshots are decoded
// with libpng and their pixels counted.
#include "apps/replay_page.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <png.h>
#include <urdf_parser/urdf_parser.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "apps/app.h"
#include "apps/log_table.h"
#include "systems/framework/data_path.h"
#include "systems/framework/input_error.h"
#include "tests/apps/headless_chromium.h"

namespace braver {
namespace {

namespace fs = std::filesystem;
using namespace testing_chromium;

int RunBraver(std::vector<std::string> args) {
  args.insert(args.begin(), "braver");
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  testing::internal::CaptureStdout();
  const int rc = RunApp(static_cast<int>(argv.size()), argv.data());
  testing::internal::GetCapturedStdout();
  return rc;
}

std::string Dir(const std::string& name) { return testing::TempDir() + "/replay_page_test/" + name; }

// The page's self-check, parsed; fails the test when it is absent.
YAML::Node Check(const ChromiumRun& r) {
  const std::string text = ElementText(r.out, "braver-check");
  EXPECT_FALSE(text.empty()) << "no #braver-check in the dumped DOM; stderr:\n" << r.err.substr(0, 4000);
  return text.empty() ? YAML::Node() : YAML::Load(text);
}

std::size_t CsvDataLines(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::size_t n = 0;
  while (std::getline(in, line)) n += !line.empty();
  return n - 1;  // the header
}

// Moving joints of the URDF as urdfdom reads it, sorted.
std::vector<std::string> UrdfMovingJoints(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  const auto model = urdf::parseURDF(s.str());
  std::vector<std::string> names;
  for (const auto& [name, j] : model->joints_)
    if (j->type != urdf::Joint::FIXED) names.push_back(name);
  std::sort(names.begin(), names.end());
  return names;
}

class ReplayPageTest : public testing::Test {
 protected:
  static void SetUpTestSuite() {
    fs::remove_all(Dir(""));
    ASSERT_EQ(RunBraver({"run", "walk", "--duration", "1.5", "--out", Dir("walk"), "--observers", "proposed,gm:10,gm:100",
                         "--disturbance", "force:y:sine:amp=8:period=1", "--disturbance", "torque:x:sine:amp=2:period=1"}),
              0);
  }
};

TEST_F(ReplayPageTest, EveryWalkWritesItsPage) {
  EXPECT_TRUE(fs::is_regular_file(Dir("walk") + "/replay.html"));
  EXPECT_GT(fs::file_size(Dir("walk") + "/replay.html"), 700000u);  // the three.js bundle alone is ~0.7 MB
}

// Rows, URDF joints, WebGL, no console errors, and the pose shown at three times equal to the
// log's to the precision the page stores (float32: relative 6e-8 <= 1e-6; time float64).
TEST_F(ReplayPageTest, PageAppliesTheLogAndTheUrdfInABrowser) {
  const ChromiumRun r = DumpDom(FileUrl(Dir("walk") + "/replay.html", "check=0.3,0.777,1.4"));
  ASSERT_FALSE(r.timed_out);
  const YAML::Node c = Check(r);
  ASSERT_TRUE(c["ok"].as<bool>());
  const std::string csv = Dir("walk") + "/log.csv";
  const LogTable log = LogTable::Read(csv);
  ASSERT_EQ(c["runs"].size(), 1u);
  EXPECT_EQ(c["runs"][0]["rows"].as<std::size_t>(), CsvDataLines(csv));
  EXPECT_EQ(c["runs"][0]["columns"].as<std::size_t>(), log.names().size());
  std::vector<std::string> joints = c["runs"][0]["joint_names"].as<std::vector<std::string>>();
  std::sort(joints.begin(), joints.end());
  EXPECT_EQ(joints, UrdfMovingJoints(DataPath("plants/models/braver.urdf")));
  EXPECT_TRUE(c["webgl"].as<bool>()) << "no WebGL context";
  EXPECT_EQ(c["errors"].size(), 0u) << YAML::Dump(c["errors"]);
  EXPECT_THAT(ConsoleLines(r.err), testing::IsEmpty());
  EXPECT_EQ(c["runs"][0]["missing"].size(), 0u);

  const auto col = [&](const std::string& n) { return log.columns()[log.Find(n)]; };
  const std::vector<double>& t = col("t");
  ASSERT_EQ(c["checks"].size(), 3u);
  for (const auto& k : c["checks"]) {
    const double tc = k["t"].as<double>();
    // The row shown: the last sample at or before tc (sample and hold).
    const std::size_t row = std::upper_bound(t.begin(), t.end(), tc) - t.begin() - 1;
    SCOPED_TRACE("t = " + std::to_string(tc) + " s, row " + std::to_string(row));
    EXPECT_EQ(k["row"].as<std::size_t>(), row);
    EXPECT_EQ(k["t_row"].as<double>(), t[row]);
    const auto near = [](double page, double logged) { return std::fabs(page - logged) <= 1e-6 * std::fabs(logged) + 1e-12; };
    const char* base[] = {"base_x", "base_y", "base_z"};
    const char* rpy[] = {"roll", "pitch", "yaw"};
    for (int i = 0; i < 3; ++i) {
      EXPECT_PRED2(near, k["base"][i].as<double>(), col(base[i])[row]) << base[i];
      EXPECT_PRED2(near, k["rpy"][i].as<double>(), col(rpy[i])[row]) << rpy[i];
    }
    for (const auto& j : UrdfMovingJoints(DataPath("plants/models/braver.urdf")))
      EXPECT_PRED2(near, k["joints"][j].as<double>(), col("q_" + j)[row]) << j;
    // Every arrow draws its logged 3D vector (read back from the arrow's direction and length;
    // float32 data, float32 rotation: 1e-5 of the largest component): the true and estimated
    // ground reaction force per foot, the external force and torque of the truth and each observer.
    const YAML::Node arrows = k["arrows"][0];
    const auto same = [&](const YAML::Node& shown, const std::string& prefix) {
      double scale = 0;
      for (const char* a : {"x", "y", "z"}) scale = std::max(scale, std::fabs(col(prefix + a)[row]));
      for (int i = 0; i < 3; ++i)
        EXPECT_NEAR(shown[i].as<double>(), col(prefix + "xyz"[i])[row], 1e-5 * scale) << prefix << "xyz"[i];
    };
    for (const char* side : {"left", "right"}) {
      if (col(std::string("grf_") + side + "_z")[row] < 1) continue;  // a swing foot: no arrow
      same(arrows["grf"][std::string("true GRF ") + side], std::string("grf_") + side + "_");
      same(arrows["grf"][std::string("estimated GRF ") + side], std::string("grf_est_") + side + "_");
    }
    EXPECT_GT(arrows["grf"].size(), 1u);
    for (const std::string name : {"true", "proposed", "gm10", "gm100"}) {
      SCOPED_TRACE(name);
      ASSERT_TRUE(arrows["torque"][name]) << "no torque arrow";
      same(arrows["force"][name], "f_ext_" + name + "_");
      same(arrows["torque"][name], "tau_ext_" + name + "_");
    }
  }
}

struct Image {
  int w = 0, h = 0;
  std::vector<unsigned char> rgb;
  const unsigned char* at(int x, int y) const { return &rgb[3 * (static_cast<std::size_t>(y) * w + x)]; }
};

Image ReadPng(const std::string& path) {
  png_image img{};
  img.version = PNG_IMAGE_VERSION;
  Image out;
  if (!png_image_begin_read_from_file(&img, path.c_str())) return out;
  img.format = PNG_FORMAT_RGB;
  out.w = img.width;
  out.h = img.height;
  out.rgb.resize(PNG_IMAGE_SIZE(img));
  if (!png_image_finish_read(&img, nullptr, out.rgb.data(), 0, nullptr)) return Image{};
  return out;
}

// The torso's orange (0xf07a1a, lit: red high, blue low) and the legs' blue (0x2c5d9e).
bool Orange(const unsigned char* p) { return p[0] > 90 && p[0] - p[2] > 60 && p[1] < p[0] - 20; }
bool LegBlue(const unsigned char* p) { return p[2] > 70 && p[2] - p[0] > 40 && p[1] < p[2]; }

// The scene is the left 60 % of the page, below the 30 px header and above the timeline; the
// camera follows the torso, so the robot is in the middle of it.
TEST_F(ReplayPageTest, ScreenshotsShowTheRobotAndChangeWithTime) {
  Image shots[2];
  const double times[2] = {0.5, 1.2};
  for (int i = 0; i < 2; ++i) {
    const std::string png = Dir("walk") + "/shot" + std::to_string(i) + ".png";
    const ChromiumRun r = Screenshot(FileUrl(Dir("walk") + "/replay.html", "t=" + std::to_string(times[i])), png);
    ASSERT_FALSE(r.timed_out);
    shots[i] = ReadPng(png);
    ASSERT_EQ(shots[i].w, 1280) << png;
    ASSERT_EQ(shots[i].h, 800) << png;
  }
  const int x0 = 768 / 4, x1 = 3 * 768 / 4, y0 = 30 + 550 / 5, y1 = 30 + 4 * 550 / 5;
  for (int i = 0; i < 2; ++i) {
    int orange_in = 0, orange_scene = 0, blue_in = 0;
    for (int y = 30; y < 580; ++y)
      for (int x = 0; x < 768; ++x) {
        const bool inside = x >= x0 && x < x1 && y >= y0 && y < y1;
        const unsigned char* p = shots[i].at(x, y);
        orange_scene += Orange(p);
        orange_in += inside && Orange(p);
        blue_in += inside && LegBlue(p);
      }
    SCOPED_TRACE("t = " + std::to_string(times[i]) + " s");
    EXPECT_GT(orange_in, 3000) << "torso pixels in the middle of the scene";
    EXPECT_GT(blue_in, 1000) << "leg pixels in the middle of the scene";
    EXPECT_GT(orange_in, 0.95 * orange_scene) << "torso-coloured pixels outside the expected region";
  }
  int changed = 0;
  for (int y = 30; y < 580; ++y)
    for (int x = 0; x < 768; ++x) {
      const unsigned char *a = shots[0].at(x, y), *b = shots[1].at(x, y);
      changed += std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) + std::abs(a[2] - b[2]) > 60;
    }
  EXPECT_GT(changed, 2000) << "the scene did not change between t = 0.5 s and 1.2 s";
}

// A log without roll, pitch and yaw: the page says which columns are missing and what they were
// for, and still shows the rest (plots, WebGL, no exception).
TEST_F(ReplayPageTest, MissingColumnsAreNamedOnThePage) {
  const std::string dir = Dir("no_attitude");
  fs::create_directories(dir);
  std::ifstream in(Dir("walk") + "/log.csv");
  std::ofstream out(dir + "/log.csv");
  const LogTable log = LogTable::Read(Dir("walk") + "/log.csv");
  std::vector<bool> keep;
  for (const auto& n : log.names()) keep.push_back(n != "roll" && n != "pitch" && n != "yaw");
  std::string line;
  while (std::getline(in, line)) {
    std::stringstream cells(line);
    std::string cell, kept;
    for (std::size_t i = 0; std::getline(cells, cell, ','); ++i)
      if (keep[i]) kept += (kept.empty() ? "" : ",") + cell;
    out << kept << "\n";
  }
  out.close();
  const std::string page = ReplayPage::WriteForRun(dir, "");
  const ChromiumRun r = DumpDom(FileUrl(page));
  const YAML::Node c = Check(r);
  ASSERT_TRUE(c["ok"].as<bool>());
  const std::string shown = ElementText(r.out, "braver-errors");
  EXPECT_THAT(shown, testing::HasSubstr("lacks roll, pitch, yaw"));
  EXPECT_THAT(shown, testing::HasSubstr("the torso pose of the 3D robot"));
  EXPECT_GE(c["plots"].size(), 5u);
  EXPECT_TRUE(c["webgl"].as<bool>());
  EXPECT_EQ(c["errors"].size(), 0u) << YAML::Dump(c["errors"]);
}

// Dragging the cart with three observers logged: the page draws the cart and, at t = 1.4 s,
// the true external force and the three estimates as arrows.
TEST_F(ReplayPageTest, DragRunShowsTheCartAndThreeObserversArrows) {
  ASSERT_EQ(RunBraver({"run", "walk", "--duration", "1.5", "--out", Dir("drag"), "--load", "cart", "--observers",
                       "proposed,gm:10,gm:100"}),
            0);
  const ChromiumRun r = DumpDom(FileUrl(Dir("drag") + "/replay.html", "check=1.4"));
  const YAML::Node c = Check(r);
  ASSERT_TRUE(c["ok"].as<bool>());
  EXPECT_TRUE(c["runs"][0]["cart"].as<bool>());
  EXPECT_EQ(c["runs"][0]["observers"].as<std::vector<std::string>>(), (std::vector<std::string>{"proposed", "gm10", "gm100"}));
  std::vector<std::string> arrows;
  for (const auto& a : c["checks"][0]["external_arrows"][0]) {
    arrows.push_back(a["name"].as<std::string>());
    EXPECT_GT(a["newtons"].as<double>(), 1.0) << a["name"];
  }
  EXPECT_THAT(arrows, testing::UnorderedElementsAre("true", "proposed", "gm10", "gm100"));
}

// A 300 N lateral push from 0.6 s for 0.2 s topples the robot (summary.json: fell, fall_time_s,
// reason): the timeline marks the push from the dist_* columns and the fall with its reason.
TEST_F(ReplayPageTest, TimelineMarksTheDisturbanceWindowAndTheFall) {
  EXPECT_EQ(RunBraver({"run", "walk", "--duration", "1.5", "--out", Dir("fall"), "--disturbance",
                       "force:y:pulse:amp=300:start=0.6:duration=0.2"}),
            3);
  std::ifstream in(Dir("fall") + "/summary.json");
  const YAML::Node summary = YAML::Load(in);
  ASSERT_TRUE(summary["fell"].as<bool>());
  const ChromiumRun r = DumpDom(FileUrl(Dir("fall") + "/replay.html"));
  const YAML::Node c = Check(r);
  ASSERT_TRUE(c["ok"].as<bool>());
  const auto marks = c["marks"].as<std::vector<std::string>>();
  char fall[64];
  std::snprintf(fall, sizeof fall, "fall: fell at %g s: ", summary["fall_time_s"].as<double>());
  EXPECT_THAT(marks, testing::Contains(testing::StartsWith("fall: disturbance 0.60-")));
  EXPECT_THAT(marks, testing::Contains(std::string(fall) + summary["reason"].as<std::string>()));
  EXPECT_THAT(ElementText(r.out, "falls"), testing::HasSubstr(summary["reason"].as<std::string>()));
  // The mark on the track: at fall_time_s along the slider's span, titled with the reason.
  const LogTable log = LogTable::Read(Dir("fall") + "/log.csv");
  const std::vector<double>& t = log.columns()[0];
  const std::string tag = "<div class=\"mark fall\" title=\"" + std::string(fall) + summary["reason"].as<std::string>() + "\"";
  const auto at = r.out.find(tag);
  ASSERT_NE(at, std::string::npos) << "no fall mark element";
  const auto left = r.out.find("left: ", at);
  ASSERT_NE(left, std::string::npos);
  EXPECT_NEAR(std::stod(r.out.substr(left + 6)), 100 * (summary["fall_time_s"].as<double>() - t.front()) / (t.back() - t.front()), 1e-3);
}

// The drop scenario writes its page too; its log has no foot or estimate columns, and the page
// shows it without errors.
TEST_F(ReplayPageTest, DropRunWritesAWorkingPage) {
  ASSERT_EQ(RunBraver({"run", "drop", "--duration", "0.5", "--out", Dir("drop")}), 0);
  const ChromiumRun r = DumpDom(FileUrl(Dir("drop") + "/replay.html", "check=0.4"));
  const YAML::Node c = Check(r);
  ASSERT_TRUE(c["ok"].as<bool>());
  EXPECT_EQ(c["runs"][0]["rows"].as<std::size_t>(), CsvDataLines(Dir("drop") + "/log.csv"));
  EXPECT_EQ(c["runs"][0]["missing"].size(), 0u);
  EXPECT_TRUE(c["webgl"].as<bool>());
  EXPECT_EQ(c["errors"].size(), 0u) << YAML::Dump(c["errors"]);
  const LogTable log = LogTable::Read(Dir("drop") + "/log.csv");
  const std::size_t row = c["checks"][0]["row"].as<std::size_t>();
  EXPECT_NEAR(c["checks"][0]["base"][2].as<double>(), log.columns()[log.Find("base_z")][row], 1e-6 * 0.4);
}

TEST(ReplayPage, AFolderWithoutALogIsAnErrorNamingTheFile) {
  const std::string dir = Dir("empty");
  fs::create_directories(dir);
  ReplayPage page;
  try {
    page.AddRun(dir, "empty", "");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), testing::HasSubstr(dir + "/log.csv does not exist"));
  }
  EXPECT_THROW(page.Html(), InputError);
}

TEST(ReplayPage, RunNamesAreTheFolderNames) {
  EXPECT_EQ(ReplayPage::RunName("out/drag/gm10"), "gm10");
  EXPECT_EQ(ReplayPage::RunName("out/drag/gm10/"), "gm10");
}

}  // namespace
}  // namespace braver
