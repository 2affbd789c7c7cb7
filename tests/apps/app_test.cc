// The command-line program's exit statuses and messages, called in process.
#include "apps/app.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "systems/framework/data_path.h"
#include "tests/apps/run_braver.h"
#include "tests/summary_json.h"

namespace braver {
namespace {

using braver::app_testing::RunBraver;

TEST(App, UnknownNamesExitWithStatus2AndListTheValidOnes) {
  testing::internal::CaptureStderr();
  EXPECT_EQ(RunBraver({"nosuch"}), 2);
  EXPECT_THAT(testing::internal::GetCapturedStderr(), testing::HasSubstr("valid commands: demo, run, graph"));
  testing::internal::CaptureStderr();
  EXPECT_EQ(RunBraver({"graph", "nosuch", "-o", "/tmp/x.svg"}), 2);
  EXPECT_THAT(testing::internal::GetCapturedStderr(), testing::HasSubstr("valid names: demo"));
  testing::internal::CaptureStderr();
  EXPECT_EQ(RunBraver({"run", "nosuch"}), 2);
  EXPECT_THAT(testing::internal::GetCapturedStderr(), testing::HasSubstr("valid scenarios: filter-demo"));
}

TEST(App, HelpListsEverySubcommand) {
  testing::internal::CaptureStdout();
  EXPECT_EQ(RunBraver({"--help"}), 0);
  const std::string out = testing::internal::GetCapturedStdout();
  for (const char* c : {"demo", "run", "graph", "blocks", "test", "bench"}) EXPECT_THAT(out, testing::HasSubstr(c));
}

TEST(App, VersionNamesTheCommitGitReports) {
  testing::internal::CaptureStdout();
  EXPECT_EQ(RunBraver({"--version"}), 0);
  const std::string out = testing::internal::GetCapturedStdout();
  EXPECT_THAT(out, testing::StartsWith("braver "));
  // The commit as git itself prints it for the source tree the program was built from.
  const std::string cmd = "git -C '" + DataDir() + "' rev-parse --short=12 HEAD 2>/dev/null";
  std::string commit;
  if (FILE* p = popen(cmd.c_str(), "r")) {
    char buf[64] = {};
    if (fgets(buf, sizeof(buf), p)) commit = buf;
    pclose(p);
  }
  while (!commit.empty() && (commit.back() == '\n' || commit.back() == '\r')) commit.pop_back();
  if (commit.empty()) GTEST_SKIP() << "the source tree is not a git checkout";
  EXPECT_THAT(out, testing::HasSubstr("commit: " + commit));
  EXPECT_THAT(out, testing::HasSubstr("data: " + DataDir()));
}

TEST(App, UnwritableOutputsAreClearErrors) {
  testing::internal::CaptureStderr();
  EXPECT_EQ(RunBraver({"graph", "demo", "-o", "/nonexistent/dir/demo.svg"}), 2);
  EXPECT_EQ(RunBraver({"run", "filter-demo", "--out", "/proc/nope"}), 2);
  EXPECT_THAT(testing::internal::GetCapturedStderr(), testing::HasSubstr("cannot create the output folder '/proc/nope'"));
}

TEST(App, GraphWritesSvgPngAndDot) {
  const std::string dir = testing::TempDir() + "/app_graph";
  std::filesystem::create_directories(dir);
  testing::internal::CaptureStdout();
  for (const char* ext : {"svg", "png", "dot"}) {
    const std::string path = dir + "/demo." + ext;
    EXPECT_EQ(RunBraver({"graph", "demo", "-o", path}), 0);
    EXPECT_GT(std::filesystem::file_size(path), 100u);
  }
  testing::internal::GetCapturedStdout();
}

// Each wiring of the estimators draws: the named variants and any `run walk` flags with --graph
// (which draws and exits without running). The DOT names the blocks of the chosen wiring.
// `run walk --spec FILE` runs the loop a spec wires: the same log as the flags it stands for;
// a wiring flag beside --spec and a duration longer than the spec's log are refused.
TEST(App, RunWalkSpecGivesTheLogOfItsFlags) {
  const std::string dir = testing::TempDir() + "/app_spec";
  testing::internal::CaptureStdout();
  ASSERT_EQ(RunBraver({"run", "walk", "--spec", "walk_lowlag_compensated.yaml", "--duration", "1.5", "--out", dir + "/spec"}), 0);
  ASSERT_EQ(RunBraver({"run", "walk", "--estimator", "lowlag", "--compensation", "on", "--duration", "1.5", "--out", dir + "/flags"}), 0);
  ASSERT_EQ(RunBraver({"compare-logs", dir + "/spec/log.csv", dir + "/flags/log.csv", "--tol", "0"}), 0);
  testing::internal::GetCapturedStdout();
  testing::internal::CaptureStderr();
  EXPECT_EQ(RunBraver({"run", "walk", "--spec", "walk.yaml", "--compensation", "on", "--validate"}), 2);
  EXPECT_THAT(testing::internal::GetCapturedStderr(), testing::HasSubstr("--compensation does not apply with --spec"));
  testing::internal::CaptureStderr();
  EXPECT_EQ(RunBraver({"run", "walk", "--spec", "walk.yaml", "--duration", "31", "--validate"}), 2);
  EXPECT_THAT(testing::internal::GetCapturedStderr(), testing::HasSubstr("longer than the spec's log holds (30"));
  testing::internal::CaptureStderr();
  EXPECT_EQ(RunBraver({"run", "walk", "--spec", "nosuch.yaml", "--validate"}), 2);
  EXPECT_THAT(testing::internal::GetCapturedStderr(), testing::HasSubstr("cannot read diagram spec 'nosuch.yaml'"));
}

TEST(App, EveryEstimatorWiringDraws) {
  const std::string dir = testing::TempDir() + "/app_variants";
  std::filesystem::create_directories(dir);
  testing::internal::CaptureStdout();
  for (const char* name : {"observers", "estimator", "gm-observer", "lowlag-estimator"}) {
    EXPECT_EQ(RunBraver({"graph", name, "-o", dir + "/" + name + ".dot"}), 0) << name;
  }
  const std::string dot = dir + "/gm5.dot";
  EXPECT_EQ(RunBraver({"run", "walk", "--estimator", "gm", "--gm-cutoff", "5", "--compensation", "on", "--out", dir + "/run",
                       "--graph", dot}),
            0);
  const std::string low = dir + "/lowlag.dot";
  EXPECT_EQ(RunBraver({"run", "walk", "--observers", "proposed,lowlag,gm:10", "--estimator", "lowlag", "--compensation", "on",
                       "--graph", low}),
            0);
  testing::internal::GetCapturedStdout();
  std::ifstream low_in(low);
  const std::string low_text((std::istreambuf_iterator<char>(low_in)), std::istreambuf_iterator<char>());
  EXPECT_THAT(low_text, testing::HasSubstr("GaitNoiseCanceller"));
  std::ifstream in(dot);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_THAT(text, testing::HasSubstr("gm5"));
  EXPECT_THAT(text, testing::HasSubstr("MomentumObserver"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/run/log.csv"));  // drawn, not run
}

TEST(App, ObserverComparisonWritesItsTable) {
  const std::string dir = testing::TempDir() + "/app_observers";
  testing::internal::CaptureStdout();
  EXPECT_EQ(RunBraver({"run", "observers", "--runs", "1", "--duration", "3", "--observers", "proposed,gm:10", "--out", dir}), 0);
  const std::string out = testing::internal::GetCapturedStdout();
  EXPECT_THAT(out, testing::HasSubstr("| proposed |"));
  EXPECT_THAT(out, testing::HasSubstr("| gm10 |"));
  std::ifstream csv(dir + "/table.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header, "observer,mse_mean,mse_var,mse_run1");
  testing::internal::CaptureStderr();
  EXPECT_EQ(RunBraver({"run", "observers", "--observers", "proposed,gm:x", "--out", dir}), 2);
  EXPECT_THAT(testing::internal::GetCapturedStderr(), testing::HasSubstr("observer 'gm:x': parameter 'cutoff_hz' must be a number in Hz, got 'x'"));
  testing::internal::CaptureStderr();
  EXPECT_EQ(RunBraver({"run", "observers", "--observers", "proposed,kalman", "--out", dir}), 2);
  EXPECT_THAT(testing::internal::GetCapturedStderr(), testing::HasSubstr("unknown observer 'kalman'; use proposed, lowlag, gm[:cutoff_hz]"));
}

TEST(App, LoadExperimentsWriteTheirTablesAndLogs) {
  for (const char* name : {"drag", "box"}) {
    const std::string dir = testing::TempDir() + "/app_" + name;
    testing::internal::CaptureStdout();
    EXPECT_EQ(RunBraver({"run", name, "--duration", "3", "--from", "1", "--out", dir}), 0) << name;
    EXPECT_THAT(testing::internal::GetCapturedStdout(), testing::HasSubstr("| proposed | no |"));
    for (const char* v : {"off", "gm10", "proposed"}) EXPECT_TRUE(std::filesystem::exists(dir + "/" + v + "/log.csv")) << name << " " << v;
    EXPECT_TRUE(std::filesystem::exists(dir + "/table.md"));
  }
  testing::internal::CaptureStderr();
  EXPECT_EQ(RunBraver({"run", "drag", "--load", "crate", "--out", testing::TempDir() + "/app_bad"}), 2);
  EXPECT_THAT(testing::internal::GetCapturedStderr(), testing::HasSubstr("crate"));
}

// The demo's own settings give way to the caller's flags (one --out, one --duration each).
TEST(App, DemoTakesTheCallersOutAndDuration) {
  const std::string dir = testing::TempDir() + "/app_demo";
  EXPECT_EQ(RunBraver({"demo", "--out", dir, "--duration", "1"}), 0);
  std::ifstream summary(dir + "/summary.json");
  ASSERT_TRUE(summary.good());
  const std::string text((std::istreambuf_iterator<char>(summary)), std::istreambuf_iterator<char>());
  EXPECT_THAT(text, testing::HasSubstr("\"duration_s\": 1"));
}

// A push no robot survives (1e12 N) makes the physics diverge: exit 5 (not an internal error),
// summary.json says when and what.
TEST(App, ADivergingRunExitsWith5AndSaysWhy) {
  const std::string dir = testing::TempDir() + "/app_diverge";
  testing::internal::CaptureStdout();
  EXPECT_EQ(RunBraver({"run", "walk", "--duration", "1", "--disturbance", "force:x:pulse:amp=1e12:start=0.5:duration=0.1", "--out", dir}), 5);
  EXPECT_THAT(testing::internal::GetCapturedStdout(), testing::HasSubstr("the simulation diverged"));
  std::ifstream summary(dir + "/summary.json");
  const std::string text((std::istreambuf_iterator<char>(summary)), std::istreambuf_iterator<char>());
  EXPECT_THAT(text, testing::HasSubstr("\"fell\": false"));
  EXPECT_THAT(text, testing::HasSubstr("\"diverged\": true"));
  EXPECT_THAT(text, testing::HasSubstr("\"reason\": \"diverged: at t = 0.5"));
  EXPECT_THAT(text, testing::HasSubstr("external force |f| = 1e+12 N"));
}

std::string Slurp(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  EXPECT_TRUE(f.good()) << path;
  return std::string((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
}

// The same command twice writes byte-identical tables, logs and summaries (summary.json but its
// two wall-clock lines): a walk with gyro and accelerometer noise (seeded), observers side by
// side and compensation on the estimated state, the load experiments (four walks each) and the
// observer comparison (seeded gyro noise per run).
TEST(App, TheSameCommandTwiceWritesIdenticalFiles) {
  struct Case {
    std::vector<std::string> args;
    std::vector<std::string> files;
  };
  const std::vector<Case> cases = {
      {{"run", "walk", "--duration", "1.5", "--speed", "0.1", "--gyro-noise", "0.5", "--seed", "3", "--observers",
        "proposed,lowlag,gm:10", "--estimator", "lowlag", "--compensation", "on", "--state", "estimated", "--disturbance",
        "force:y:sine:amp=5:period=1"},
       {"log.csv", "summary.json"}},
      {{"run", "drag", "--duration", "1.5", "--from", "0.5"},
       {"table.md", "off/log.csv", "gm10/log.csv", "proposed/log.csv", "lowlag/log.csv", "off/summary.json", "proposed/summary.json"}},
      {{"run", "box", "--duration", "1.5", "--from", "0.5", "--load", "box:mass=2:start=0.5:duration=0.5"},
       {"table.md", "off/log.csv", "proposed/log.csv", "off/summary.json", "proposed/summary.json"}},
      {{"run", "observers", "--runs", "2", "--duration", "1.5", "--from", "0.5", "--gyro-noise", "0.5", "--observers", "proposed,gm:10"},
       {"table.csv", "table.md"}},
  };
  for (const Case& c : cases) {
    std::string out[2];
    for (int i = 0; i < 2; ++i) {
      out[i] = testing::TempDir() + "/app_same_" + c.args[1] + "_" + std::to_string(i);
      std::vector<std::string> args = c.args;
      args.insert(args.end(), {"--out", out[i]});
      testing::internal::CaptureStdout();
      EXPECT_EQ(RunBraver(args), 0) << c.args[1];
      testing::internal::GetCapturedStdout();
    }
    for (const auto& f : c.files) {
      std::string a = Slurp(out[0] + "/" + f), b = Slurp(out[1] + "/" + f);
      EXPECT_GT(a.size(), 50u) << c.args[1] << " " << f;
      if (f.ends_with("summary.json")) {
        EXPECT_NE(a.find("\"wall_time_s\""), std::string::npos) << f;
        a = test::WithoutWallClock(a);
        b = test::WithoutWallClock(b);
      }
      EXPECT_TRUE(a == b) << c.args[1] << ": " << f << " differs between two identical runs";
    }
  }
}

TEST(App, FilterDemoWritesItsLog) {
  const std::string dir = testing::TempDir() + "/app_filter_demo";
  testing::internal::CaptureStdout();
  testing::internal::CaptureStderr();
  EXPECT_EQ(RunBraver({"run", "filter-demo", "--out", dir, "--seed", "3", "--duration", "1"}), 0);
  testing::internal::GetCapturedStdout();
  testing::internal::GetCapturedStderr();
  std::ifstream f(dir + "/log.csv");
  std::string header;
  std::getline(f, header);
  EXPECT_EQ(header, "t [s],clean,noisy,lowpass,moving_average");
}

TEST(App, BadOptionValuesExitWith2) {
  testing::internal::CaptureStderr();
  EXPECT_EQ(RunBraver({"run", "filter-demo", "--duration", "-1"}), 2);
  EXPECT_EQ(RunBraver({"run", "filter-demo", "--seed", "abc"}), 2);
  testing::internal::GetCapturedStderr();
}

}  // namespace
}  // namespace braver
