// SweepRunner: validation before anything runs, per-point config files, skipping recorded
// points, --retry-failed, dry runs. The executable here is a small shell script that writes a
// summary.json into its --out folder (the real braver: tests/apps/sweep_command_test.cc).
#include "sweeps/sweep_runner.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "sweeps/local_pool.h"
#include "sweeps/sweep_file.h"
#include "systems/framework/input_error.h"

namespace braver {
namespace {

namespace fs = std::filesystem;

// Records each run in a log, fails when an argument is "fail", writes {"n": <argument count>}.
std::string FakeBraver(const std::string& dir) {
  const std::string path = dir + "/fake_braver.sh";
  std::ofstream(path) << "#!/bin/sh\nfor a; do out=$a; [ \"$a\" = fail ] && { echo \"failing as asked\" >&2; exit 1; }; done\n"
                         "echo \"$*\" >> " << dir << "/calls.log\necho \"{\\\"n\\\": $#}\" > \"$out/summary.json\"\n";
  fs::permissions(path, fs::perms::owner_all);
  return path;
}

int Calls(const std::string& dir) {
  std::ifstream f(dir + "/calls.log");
  int n = 0;
  for (std::string l; std::getline(f, l);) ++n;
  return n;
}

struct Fixture {
  std::string dir;
  SweepOptions o;
  Fixture(const std::string& name) {
    dir = testing::TempDir() + "/sweep_runner_" + name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    o.out_dir = dir + "/out";
    o.braver_exe = FakeBraver(dir);
  }
};

const char* kSweep = "scenario: walk\nflags: {--duration: 1}\naxes:\n  - {flag: --mode, values: [a, fail, b]}\n"
                     "  - {config: foot_placement.k_v, values: [0.1, 0.2]}\n";

TEST(SweepRunner, SkipsRecordedPointsAndRetriesOnlyFailedOnes) {
  Fixture f("resume");
  const SweepPlan plan = SweepFile::Parse(kSweep, "t.yaml");
  LocalPool pool(2, 0);
  SweepReport r = SweepRunner(f.o).Run(plan, pool, std::cerr);
  EXPECT_EQ(r.total, 6);
  EXPECT_EQ(r.ran, 6);
  EXPECT_EQ(r.ok, 4);
  EXPECT_EQ(r.failed, 2);
  ASSERT_EQ(r.failures.size(), 2u);
  EXPECT_THAT(r.failures[0], testing::HasSubstr("point 2 (mode=fail, foot_placement.k_v=0.1): exit 1"));
  EXPECT_EQ(Calls(f.dir), 4);
  // The point's own config file holds its key, nested.
  const YAML::Node cfg = YAML::LoadFile(f.o.out_dir + "/runs/" + plan.points[1].id + "/config.yaml");
  EXPECT_EQ(cfg["foot_placement"]["k_v"].as<double>(), 0.2);
  std::ifstream csv(f.o.out_dir + "/results.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header, "point,id,mode,foot_placement.k_v,status,exit_status,n,point_wall_s,run_dir,error");
  // The argv: fixed flags, axis flags, the point's config, its folder (10 arguments after the executable).
  std::string row;
  std::getline(csv, row);
  EXPECT_THAT(row, testing::HasSubstr(",a,0.1,ok,0,10,"));

  r = SweepRunner(f.o).Run(plan, pool, std::cerr);  // the same sweep again: nothing runs
  EXPECT_EQ(r.ran, 0);
  EXPECT_EQ(r.skipped, 6);
  EXPECT_EQ(r.failed, 2);
  EXPECT_EQ(Calls(f.dir), 4);
  f.o.retry_failed = true;
  r = SweepRunner(f.o).Run(plan, pool, std::cerr);  // only the two failed points run again
  EXPECT_EQ(r.ran, 2);
  EXPECT_EQ(r.failed, 2);
  EXPECT_EQ(Calls(f.dir), 4);  // they fail before writing the log again
}

TEST(SweepRunner, ABadPointStopsEverythingBeforeAnythingRuns) {
  Fixture f("validate");
  f.o.validate = [](const std::vector<std::string>& args) -> std::string {
    for (const auto& a : args)
      if (a == "fail") return "--mode: 'fail' is not a mode";
    return "";
  };
  LocalPool pool(1, 0);
  try {
    SweepRunner(f.o).Run(SweepFile::Parse(kSweep, "t.yaml"), pool, std::cerr);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), testing::HasSubstr("point 2 (mode=fail, foot_placement.k_v=0.1): --mode: 'fail' is not a mode"));
  }
  EXPECT_EQ(Calls(f.dir), 0);
  EXPECT_FALSE(fs::exists(f.o.out_dir + "/results.csv"));
}

TEST(SweepRunner, DryRunPrintsThePointsAndRunsNone) {
  Fixture f("dry");
  f.o.dry_run = true;
  LocalPool pool(1, 0);
  testing::internal::CaptureStdout();
  SweepRunner(f.o).Run(SweepFile::Parse(kSweep, "t.yaml"), pool, std::cerr);
  const std::string out = testing::internal::GetCapturedStdout();
  EXPECT_THAT(out, testing::HasSubstr("mode=b, foot_placement.k_v=0.2\t" + f.o.braver_exe + " run walk --duration 1 --mode b --config "));
  EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 6);
  EXPECT_EQ(Calls(f.dir), 0);
}

}  // namespace
}  // namespace braver
