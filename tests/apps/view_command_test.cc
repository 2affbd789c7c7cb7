// braver view: exit statuses, default output paths, and one page comparing several runs (the
// folders of run drag), checked in headless Chromium.
#include "apps/view_command.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "apps/app.h"
#include "tests/apps/headless_chromium.h"

namespace braver {
namespace {

namespace fs = std::filesystem;
using namespace testing_chromium;

int RunBraver(std::vector<std::string> args, std::string* err = nullptr) {
  args.insert(args.begin(), "braver");
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  testing::internal::CaptureStdout();
  testing::internal::CaptureStderr();
  const int rc = RunApp(static_cast<int>(argv.size()), argv.data());
  testing::internal::GetCapturedStdout();
  const std::string e = testing::internal::GetCapturedStderr();
  if (err) *err = e;
  return rc;
}

std::string Dir(const std::string& name) { return testing::TempDir() + "/view_command_test/" + name; }

TEST(ViewCommand, AFolderWithoutALogExits2NamingTheFile) {
  fs::create_directories(Dir("nolog"));
  std::string err;
  EXPECT_EQ(RunBraver({"view", Dir("nolog")}, &err), 2);
  EXPECT_THAT(err, testing::HasSubstr(Dir("nolog") + "/log.csv does not exist"));
  EXPECT_EQ(RunBraver({"view", Dir("does-not-exist")}, &err), 2);
  EXPECT_THAT(err, testing::HasSubstr("does-not-exist/log.csv does not exist"));
  EXPECT_EQ(RunBraver({"view"}, &err), 2);  // no folder
}

TEST(ViewCommand, ABadLogExits2NamingTheLine) {
  fs::create_directories(Dir("badlog"));
  std::ofstream(Dir("badlog") + "/log.csv") << "t [s],x [m]\n0,1\n0.002,oops\n";
  std::string err;
  EXPECT_EQ(RunBraver({"view", Dir("badlog")}, &err), 2);
  EXPECT_THAT(err, testing::HasSubstr("line 3, column 'x': 'oops' is not a number"));
}

// run drag's folder: the page of each variant, and `view` of the folder compares them all.
TEST(ViewCommand, OnePageComparesTheVariantsOfADragRun) {
  fs::remove_all(Dir("drag"));
  ASSERT_EQ(RunBraver({"run", "drag", "--duration", "1.5", "--from", "0.5", "--out", Dir("drag")}), 0);
  for (const char* v : {"off", "gm10", "proposed"}) EXPECT_TRUE(fs::is_regular_file(Dir("drag") + "/" + v + "/replay.html")) << v;
  fs::remove(Dir("drag") + "/replay.html");
  ASSERT_EQ(RunBraver({"view", Dir("drag")}), 0);
  ASSERT_TRUE(fs::is_regular_file(Dir("drag") + "/replay.html"));
  ASSERT_EQ(RunBraver({"view", Dir("drag") + "/off", Dir("drag") + "/proposed", "-o", Dir("two.html")}), 0);

  const ChromiumRun r = DumpDom(FileUrl(Dir("drag") + "/replay.html", "check=1.2"));
  ASSERT_FALSE(r.timed_out);
  const YAML::Node c = YAML::Load(ElementText(r.out, "braver-check"));
  ASSERT_TRUE(c["ok"].as<bool>());
  // One run per variant folder run drag wrote (off, gm10, proposed and any other), by name.
  std::vector<std::string> variants, names;
  for (const auto& e : fs::directory_iterator(Dir("drag")))
    if (fs::is_regular_file(e.path() / "log.csv")) variants.push_back(e.path().filename().string());
  std::sort(variants.begin(), variants.end());
  EXPECT_THAT(variants, testing::IsSupersetOf({"gm10", "off", "proposed"}));
  ASSERT_EQ(c["runs"].size(), variants.size());
  for (const auto& run : c["runs"]) {
    names.push_back(run["name"].as<std::string>());
    EXPECT_TRUE(run["cart"].as<bool>());
    EXPECT_EQ(run["rows"].as<int>(), 750);
  }
  EXPECT_EQ(names, variants);
  EXPECT_EQ(c["errors"].size(), 0u) << YAML::Dump(c["errors"]);
  // Each plot holds one series per run: the velocity panel 3 columns x the runs.
  EXPECT_EQ(c["plots"][0]["series"].as<std::size_t>(), 3 * variants.size());

  const ChromiumRun two = DumpDom(FileUrl(Dir("two.html")));
  EXPECT_EQ(YAML::Load(ElementText(two.out, "braver-check"))["runs"].size(), 2u);
}

}  // namespace
}  // namespace braver
