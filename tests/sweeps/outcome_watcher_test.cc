// OutcomeWatcher: each outcome reported once, only with the job's key; MarkMissing fills the rest.
#include "sweeps/outcome_watcher.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <map>

namespace braver {
namespace {

TEST(OutcomeWatcher, ReportsEachOutcomeOnceAndMarksTheMissing) {
  std::vector<PointJob> jobs(3);
  for (int i = 0; i < 3; ++i) {
    jobs[i].id = std::to_string(i);
    jobs[i].key = "k" + std::to_string(i);
    jobs[i].run_dir = testing::TempDir() + "/watch/" + jobs[i].id;
    std::filesystem::remove_all(jobs[i].run_dir);
    std::filesystem::create_directories(jobs[i].run_dir);
  }
  std::map<std::string, int> calls;
  std::map<std::string, std::string> status;
  const OnPointDone done = [&](const PointJob& j, const PointOutcome& o) {
    ++calls[j.id];
    status[j.id] = o.StatusName();
  };
  OutcomeWatcher w(jobs, done);
  EXPECT_EQ(w.Poll(), 3u);
  PointOutcome o;
  o.key = "k0";
  o.exit_status = 0;
  o.Write(jobs[0].OutcomePath());
  o.key = "stale";  // an old run's outcome in job 1's folder does not count
  o.Write(jobs[1].OutcomePath());
  EXPECT_EQ(w.Poll(), 2u);
  EXPECT_EQ(w.Poll(), 2u);
  EXPECT_EQ(calls["0"], 1);
  w.MarkMissing("never reported");
  EXPECT_EQ(w.Poll(), 0u);
  EXPECT_EQ(calls["1"], 1);
  EXPECT_EQ(calls["2"], 1);
  EXPECT_EQ(status["2"], "failed");
  const auto m = PointOutcome::Read(jobs[2].OutcomePath());
  ASSERT_TRUE(m);
  EXPECT_EQ(m->key, "k2");
  EXPECT_EQ(m->note, "never reported");
}

}  // namespace
}  // namespace braver
