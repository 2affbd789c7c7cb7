// `braver sweep` end to end with the real executable: each point's summary equals the point run
// alone; a killed sweep resumes without rerunning finished points; GNU parallel gives the same
// results as the local pool; failures (a bad run, a timeout) are recorded and retried on
// request; bad sweeps exit 2 before anything runs; --engine as an axis and as a fixed flag;
// `run observers --jobs` gives the same table.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>

#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <set>
#include <thread>

#include "tests/apps/sweep_test_util.h"
#include "sweeps/point_outcome.h"
#include "tests/summary_json.h"

namespace braver {
namespace {

using namespace sweep_test;
using testing::HasSubstr;
namespace fs = std::filesystem;

// The local sweep, run once for the tests that compare with it.
const std::string& LocalSweep() {
  static const std::string dir = [] {
    const std::string d = Fresh("sweep_local");
    const auto r = RunBraver({"sweep", EightPointSweep(d), "--out", d + "/out", "--jobs", "2"});
    EXPECT_EQ(r.exit_status, 0) << r.output;
    EXPECT_THAT(r.output, HasSubstr("8 points (8 run now, 0 already done): 8 ok, 0 fell, 0 failed"));
    return d + "/out";
  }();
  return dir;
}

TEST(SweepCommand, EachPointGivesTheSummaryOfRunningItAlone) {
  const std::vector<Row> rows = ReadResults(LocalSweep());
  ASSERT_EQ(rows.size(), 8u);
  const std::string d = Fresh("sweep_alone");
  std::set<std::string> seen;
  for (const Row& row : rows) {
    EXPECT_EQ(row.at("status"), "ok");
    // The point by hand: its own config file and flags, from the axis values only.
    const std::string cfg = d + "/k_v.yaml", out = d + "/run";
    std::ofstream(cfg) << "foot_placement:\n  k_v: " << row.at("foot_placement.k_v") << "\n";
    const auto r = RunBraver({"run", "walk", "--duration", "1", "--disturbance",
                              "force:y:step:amp=" + row.at("amp") + ":start=0.5", "--speed", row.at("speed"), "--config",
                              cfg, "--out", out});
    ASSERT_EQ(r.exit_status, 0) << r.output;
    seen.insert(row.at("speed") + "/" + row.at("foot_placement.k_v") + "/" + row.at("amp"));
    std::map<std::string, std::string> alone;
    const std::string json = ReadFile(out + "/summary.json");
    int compared = 0;
    for (const auto& [k, v] : row) {
      if (k == "wall_time_s" || k == "realtime_factor") continue;
      const size_t at = json.find("\"" + k + "\": ");
      if (at == std::string::npos) continue;  // a sweep column, not a summary field
      std::string value = json.substr(at + k.size() + 4, json.find_first_of(",\n", at) - at - k.size() - 4);
      if (value == "null" || value == "\"\"") value = "";
      if (value.size() >= 2 && value.front() == '"' && value.back() == '"') value = value.substr(1, value.size() - 2);
      EXPECT_EQ(v, value) << "point " << row.at("point") << ": " << k;
      ++compared;
    }
    // The point's own files, written by a `--jobs 2` pool, are the run alone's: log.csv byte for
    // byte, summary.json but its two wall-clock lines.
    const std::string in_sweep = LocalSweep() + "/" + row.at("run_dir");
    const std::string log = ReadFile(in_sweep + "/log.csv");
    EXPECT_GT(log.size(), 10000u) << in_sweep;  // 500 rows of about 100 columns
    EXPECT_TRUE(log == ReadFile(out + "/log.csv")) << "point " << row.at("point") << ": log.csv differs from the run alone";
    EXPECT_EQ(test::WithoutWallClock(ReadFile(in_sweep + "/summary.json")), test::WithoutWallClock(json)) << "point " << row.at("point");
    // Every summary field but the two wall-clock ones.
    int fields = 0;
    for (size_t at = json.find("\": "); at != std::string::npos; at = json.find("\": ", at + 1)) ++fields;
    EXPECT_EQ(compared, fields - 2);
    EXPECT_GE(compared, 14);
  }
  EXPECT_EQ(seen.size(), 8u);  // 8 different points
  // A plot per axis (each takes two values), with the axis's name in the file's.
  for (const char* axis : {"speed", "foot_placement.k_v", "amp"})
    EXPECT_GT(std::filesystem::file_size(LocalSweep() + "/plot_" + axis + ".png"), 10000u) << axis;
}

TEST(SweepCommand, AKilledSweepResumesWithoutRerunningFinishedPoints) {
  const std::string d = Fresh("sweep_resume");
  const std::string out = d + "/out";
  {
    ChildProcess sweep({Braver(), "sweep", EightPointSweep(d), "--out", out, "--jobs", "1"}, d + "/first.log", d + "/first.log");
    for (int i = 0; i < 3000; ++i) {  // up to 60 s for 3 points to finish
      int done = 0;
      if (fs::exists(out + "/runs"))
        for (const auto& e : fs::directory_iterator(out + "/runs")) done += fs::exists(e.path() / "outcome.json");
      if (done >= 3 || sweep.Poll()) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    ASSERT_FALSE(sweep.Poll()) << "the sweep ended before it could be killed: " << ReadFile(d + "/first.log");
    sweep.Kill();
    sweep.Wait();
  }
  std::map<std::string, std::string> finished;  // outcome.json text of the points done before the kill
  for (const auto& e : fs::directory_iterator(out + "/runs"))
    if (fs::exists(e.path() / "outcome.json")) finished[e.path().string()] = ReadFile((e.path() / "outcome.json").string());
  ASSERT_GE(finished.size(), 3u);
  ASSERT_LT(finished.size(), 8u);
  const auto r = RunBraver({"sweep", EightPointSweep(d), "--out", out, "--jobs", "2"});
  ASSERT_EQ(r.exit_status, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("8 points (" + std::to_string(8 - finished.size()) + " run now, " +
                                  std::to_string(finished.size()) + " already done): 8 ok"));
  for (const auto& [dir, text] : finished) EXPECT_EQ(ReadFile(dir + "/outcome.json"), text) << dir << " ran again";
  ExpectSameResults(ReadResults(LocalSweep()), ReadResults(out));
  // A third time: nothing runs.
  const auto again = RunBraver({"sweep", EightPointSweep(d), "--out", out});
  EXPECT_THAT(again.output, HasSubstr("8 points (0 run now, 8 already done)"));
}

TEST(SweepCommand, GnuParallelGivesTheSameResults) {
  const std::string d = Fresh("sweep_parallel");
  const auto r = RunBraver({"sweep", EightPointSweep(d), "--out", d + "/out", "--jobs", "2", "--backend", "parallel"});
  ASSERT_EQ(r.exit_status, 0) << r.output;
  ExpectSameResults(ReadResults(LocalSweep()), ReadResults(d + "/out"));
  EXPECT_THAT(ReadFile(d + "/out/jobs.txt"), HasSubstr("sweep --exec-point '" + d + "/out/runs/"));
  const std::string joblog = ReadFile(d + "/out/parallel.joblog");
  EXPECT_EQ(std::count(joblog.begin(), joblog.end(), '\n'), 9);  // header + 8 jobs
}

TEST(SweepCommand, FailuresAreRecordedAndRetriedOnRequest) {
  const std::string d = Fresh("sweep_failures");
  std::ofstream(d + "/f.yaml") << "scenario: walk\naxes:\n  - {flag: --duration, values: [0.5, 120]}\n"
                                  "  - {flag: --urdf, values: [\"" << d << "/missing.urdf\", \"\"]}\n";
  // (--urdf "" is the default model.) Point 0 cannot load its model, point 1 runs, point 2 too
  // long for the timeout.
  const auto r = RunBraver({"sweep", d + "/f.yaml", "--out", d + "/out", "--jobs", "2", "--point-timeout", "3"});
  EXPECT_EQ(r.exit_status, 4) << r.output;
  EXPECT_THAT(r.output, HasSubstr("4 points (4 run now, 0 already done): 1 ok, 0 fell, 3 failed"));
  EXPECT_THAT(r.output, HasSubstr("failed: point 0 (duration=0.5, urdf=" + d + "/missing.urdf): exit 2; stderr: "));
  const std::vector<Row> rows = ReadResults(d + "/out");
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[1].at("status"), "ok");
  EXPECT_EQ(rows[0].at("status"), "failed");
  EXPECT_THAT(rows[0].at("error"), HasSubstr("missing.urdf"));  // the tail of its stderr
  EXPECT_THAT(rows[3].at("error"), HasSubstr("timed out after 3"));
  const std::string ok_outcome = ReadFile(d + "/out/" + rows[1].at("run_dir") + "/outcome.json");
  const auto again = RunBraver({"sweep", d + "/f.yaml", "--out", d + "/out", "--point-timeout", "3", "--retry-failed"});
  EXPECT_EQ(again.exit_status, 4);
  EXPECT_THAT(again.output, HasSubstr("4 points (3 run now, 1 already done)"));
  EXPECT_EQ(ReadFile(d + "/out/" + rows[1].at("run_dir") + "/outcome.json"), ok_outcome);
}

// The pid of the process whose command line holds `needle` (scanning /proc), 0 if none.
pid_t FindProcess(const std::string& needle) {
  for (const auto& e : fs::directory_iterator("/proc")) {
    const std::string name = e.path().filename();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::string cmd = ReadFile(e.path().string() + "/cmdline");
    std::replace(cmd.begin(), cmd.end(), '\0', ' ');
    if (cmd.find(needle) != std::string::npos && cmd.find(" run walk ") != std::string::npos) return std::stoi(name);
  }
  return 0;
}

// A point process that dies of a signal (here SIGSEGV sent to it, as a crash would) is recorded
// with the signal and does not stop the sweep.
TEST(SweepCommand, ACrashedPointIsRecordedAndTheSweepGoesOn) {
  const std::string d = Fresh("sweep_crash");
  std::ofstream(d + "/c.yaml") << "scenario: walk\naxes:\n  - {flag: --duration, values: [600, 0.5]}\n";
  ChildProcess sweep({Braver(), "sweep", d + "/c.yaml", "--out", d + "/out", "--jobs", "1", "--point-timeout", "120"},
                     d + "/sweep.log", d + "/sweep.log");
  pid_t victim = 0;
  for (int i = 0; i < 1500 && victim == 0 && !sweep.Poll(); ++i) {  // up to 30 s for the 600 s walk to start
    victim = FindProcess("--duration 600 --out " + d + "/out/runs/");
    if (victim == 0) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ASSERT_GT(victim, 0) << ReadFile(d + "/sweep.log");
  kill(victim, SIGSEGV);
  const int st = sweep.Wait();
  EXPECT_EQ(WEXITSTATUS(st), 4) << ReadFile(d + "/sweep.log");
  const std::vector<Row> rows = ReadResults(d + "/out");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].at("status"), "failed");
  EXPECT_THAT(rows[0].at("error"), HasSubstr("signal 11"));
  EXPECT_EQ(rows[1].at("status"), "ok");  // the next point still ran
}

TEST(SweepCommand, BadSweepsExit2NamingThePointAndFlagAndRunNothing) {
  const std::string d = Fresh("sweep_bad");
  // The output of `braver sweep` on a file holding `text`, which must exit 2.
  auto rejected = [&](const std::string& name, const std::string& text, std::vector<std::string> extra = {}) {
    std::ofstream(d + "/" + name + ".yaml") << text;
    std::vector<std::string> args = {"sweep", d + "/" + name + ".yaml", "--out", d + "/out"};
    args.insert(args.end(), extra.begin(), extra.end());
    const auto r = RunBraver(args);
    EXPECT_EQ(r.exit_status, 2) << name << ": " << r.output;
    EXPECT_FALSE(fs::exists(d + "/out/results.csv")) << name;
    if (fs::exists(d + "/out/runs")) {  // at most the points' config files: no run started
      for (const auto& e : fs::recursive_directory_iterator(d + "/out/runs")) {
        EXPECT_TRUE(e.is_directory() || e.path().filename() == "config.yaml") << name << ": " << e.path();
      }
    }
    return r.output;
  };
  const std::string speed = "scenario: walk\nflags: {--duration: 1}\naxes:\n  - {flag: --speed, values: [0, 5]}\n";
  EXPECT_THAT(rejected("speed", speed), HasSubstr("point 1 (speed=5): --speed: Value 5 not in range"));
  EXPECT_THAT(rejected("flag", "scenario: walk\naxes:\n  - {flag: --spede, values: [0]}\n"),
              HasSubstr("point 0 (spede=0): The following arguments were not expected: 0 --spede"));
  const std::string key = rejected("key", "scenario: walk\naxes:\n  - {config: trunk.nokey, values: [1]}\n");
  EXPECT_THAT(key, HasSubstr("point 0 (trunk.nokey=1): "));
  EXPECT_THAT(key, HasSubstr("unknown parameter 'nokey'"));
  EXPECT_THAT(rejected("scenario", "scenario: filter-demo\n"),
              HasSubstr("scenario 'filter-demo' cannot be swept; valid scenarios: walk, drop, observers"));
  EXPECT_THAT(rejected("yaml", "scenario: walk\naxes: [\n"), HasSubstr("not valid YAML"));
  EXPECT_THAT(rejected("backend", speed, {"--backend", "pbs"}), HasSubstr("--backend"));
}

// --engine as an axis: each point runs on its engine (the summary's engine, in the column
// summary.engine, is the axis value; the engines' physics differ) and gives the summary of running
// it alone; as a fixed flag on `run walk` and `run drop`, every point runs on MuJoCo; a bad engine
// exits 2 naming the point.
TEST(SweepCommand, EngineIsAnAxisOrAFixedFlag) {
  const std::string d = Fresh("sweep_engine");
  std::ofstream(d + "/axis.yaml") << "scenario: walk\nflags: {--duration: 0.6}\n"
                                     "axes:\n  - {flag: --engine, values: [simbody, mujoco]}\n";
  auto r = RunBraver({"sweep", d + "/axis.yaml", "--out", d + "/axis", "--jobs", "2"});
  ASSERT_EQ(r.exit_status, 0) << r.output;
  const std::vector<Row> axis = ReadResults(d + "/axis");
  ASSERT_EQ(axis.size(), 2u);
  for (const Row& row : axis) {
    EXPECT_EQ(row.at("summary.engine"), row.at("engine"));
    const auto alone = RunBraver({"run", "walk", "--duration", "0.6", "--engine", row.at("engine"), "--out", d + "/alone"});
    ASSERT_EQ(alone.exit_status, 0) << alone.output;
    const std::string json = ReadFile(d + "/alone/summary.json");
    EXPECT_THAT(json, HasSubstr("\"engine\": \"" + row.at("engine") + "\""));
    for (const char* k : {"height_min", "drift_x_m", "max_abs_pitch", "mean_speed_x"}) {
      EXPECT_THAT(json, HasSubstr("\"" + std::string(k) + "\": " + row.at(k) + ",")) << row.at("engine") << ": " << k;
    }
  }
  EXPECT_EQ(axis[0].at("engine"), "simbody");
  EXPECT_EQ(axis[1].at("engine"), "mujoco");
  // Different contact models: the torso's lowest point differs by far more than round-off.
  EXPECT_GT(std::abs(std::stod(axis[0].at("height_min")) - std::stod(axis[1].at("height_min"))), 1e-5);

  std::ofstream(d + "/fixed.yaml") << "scenario: walk\nflags: {--duration: 0.6, --engine: mujoco}\n"
                                      "axes:\n  - {flag: --speed, values: [0.05, 0.1]}\n";
  r = RunBraver({"sweep", d + "/fixed.yaml", "--out", d + "/fixed", "--jobs", "2"});
  ASSERT_EQ(r.exit_status, 0) << r.output;
  const std::vector<Row> fixed = ReadResults(d + "/fixed");
  ASSERT_EQ(fixed.size(), 2u);
  for (const Row& row : fixed) EXPECT_EQ(row.at("engine"), "mujoco");
  // The default speed (0.05 m/s) on MuJoCo is the axis sweep's MuJoCo point.
  for (const char* k : {"height_min", "height_max", "drift_x_m", "lateral_drift_m", "max_abs_roll", "max_abs_pitch"}) {
    EXPECT_EQ(fixed[0].at(k), axis[1].at(k)) << k;
  }
  std::ofstream(d + "/drop.yaml") << "scenario: drop\nflags: {--duration: 0.3, --engine: mujoco}\n";
  r = RunBraver({"sweep", d + "/drop.yaml", "--out", d + "/drop"});
  ASSERT_EQ(r.exit_status, 0) << r.output;
  EXPECT_EQ(ReadResults(d + "/drop").at(0).at("engine"), "mujoco");

  std::ofstream(d + "/bad.yaml") << "scenario: walk\naxes:\n  - {flag: --engine, values: [mujoco, bullet]}\n";
  r = RunBraver({"sweep", d + "/bad.yaml", "--out", d + "/bad"});
  EXPECT_EQ(r.exit_status, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("point 1 (engine=bullet): --engine: "));
  EXPECT_FALSE(fs::exists(d + "/bad/results.csv"));
}

TEST(SweepCommand, DryRunPrintsEveryPointAndRunsNone) {
  const std::string d = Fresh("sweep_dry");
  const auto r = RunBraver({"sweep", EightPointSweep(d), "--out", d + "/out", "--dry-run"});
  EXPECT_EQ(r.exit_status, 0) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 8);
  EXPECT_THAT(r.output, HasSubstr("speed=0.1, foot_placement.k_v=0.14, amp=6\t" + Braver() +
                                  " run walk --duration 1 --disturbance force:y:step:amp=6:start=0.5 --speed 0.1 --config "));
  EXPECT_FALSE(fs::exists(d + "/out/results.csv"));
}

TEST(SweepCommand, ObserversWithJobsGiveTheSameTable) {
  const std::string d = Fresh("observers_jobs");
  const std::vector<std::string> flags = {"run", "observers", "--runs", "2", "--duration", "1", "--from", "0.5", "--observers", "proposed,gm:10"};
  auto a = flags, b = flags;
  a.insert(a.end(), {"--out", d + "/in_process"});
  b.insert(b.end(), {"--out", d + "/pool", "--jobs", "2"});
  ASSERT_EQ(RunBraver(a).exit_status, 0);
  const auto r = RunBraver(b);
  ASSERT_EQ(r.exit_status, 0) << r.output;
  const std::string table = ReadFile(d + "/in_process/table.csv");
  EXPECT_THAT(table, HasSubstr("\ngm10,"));
  EXPECT_EQ(ReadFile(d + "/pool/table.csv"), table);
  EXPECT_TRUE(fs::exists(d + "/pool/runs/seed2/table.csv"));
}

}  // namespace
}  // namespace braver
