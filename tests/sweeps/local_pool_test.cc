// LocalPool: jobs run concurrently up to --jobs; a crash, a timeout and an error exit are
// recorded with the tail of stderr; every job gets outcome.json.
#include "sweeps/local_pool.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>

#include <filesystem>
#include <map>

#include "systems/framework/input_error.h"

namespace braver {
namespace {

PointJob ShellJob(const std::string& name, const std::string& script) {
  PointJob j;
  j.id = name;
  j.key = "key-" + name;
  j.run_dir = testing::TempDir() + "/local_pool/" + name;
  std::filesystem::create_directories(j.run_dir);
  j.argv = {"/bin/sh", "-c", script};
  return j;
}

TEST(LocalPool, RecordsCrashesTimeoutsAndErrorsWithTheirStderr) {
  std::vector<PointJob> jobs = {
      ShellJob("ok", "echo fine"),
      ShellJob("fell", "exit 3"),
      ShellJob("error", "echo first >&2; echo 'the last words' >&2; exit 1"),
      ShellJob("crash", "echo before the crash >&2; kill -SEGV $$"),
      ShellJob("hang", "echo hanging >&2; exec sleep 30"),
  };
  std::map<std::string, PointOutcome> got;
  LocalPool pool(2, 1.0);
  pool.Run(jobs, [&](const PointJob& j, const PointOutcome& o) { got[j.id] = o; });
  ASSERT_EQ(got.size(), 5u);
  EXPECT_STREQ(got["ok"].StatusName(), "ok");
  EXPECT_STREQ(got["fell"].StatusName(), "fell");
  EXPECT_EQ(got["error"].exit_status, 1);
  EXPECT_EQ(got["error"].stderr_tail, "first\nthe last words");
  EXPECT_EQ(got["crash"].signal, SIGSEGV);
  EXPECT_THAT(got["crash"].stderr_tail, testing::HasSubstr("before the crash"));
  EXPECT_TRUE(got["hang"].timed_out);
  EXPECT_GE(got["hang"].wall_s, 1.0);
  EXPECT_LT(got["hang"].wall_s, 25.0);  // killed, not waited for
  EXPECT_STREQ(got["hang"].StatusName(), "failed");
  for (const auto& j : jobs) {
    const auto o = PointOutcome::Read(j.OutcomePath());
    ASSERT_TRUE(o) << j.id;
    EXPECT_EQ(o->key, j.key);
    EXPECT_STREQ(o->StatusName(), got[j.id].StatusName());
  }
  EXPECT_EQ(LocalPool::Tail(jobs[0].StdoutPath()), "fine");
}

// Two jobs that each wait for the other's file finish only if they run at the same time.
TEST(LocalPool, RunsUpToJobsProcessesAtOnce) {
  const std::string d = testing::TempDir() + "/local_pool/rendezvous";
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  auto meet = [&](const std::string& me, const std::string& other) {
    return "touch " + d + "/" + me + "; i=0; while [ ! -e " + d + "/" + other + " ]; do sleep 0.05; i=$((i+1)); [ $i -gt 60 ] && exit 9; done; exit 0";
  };
  int ok = 0;
  LocalPool(2, 0).Run({ShellJob("a", meet("a", "b")), ShellJob("b", meet("b", "a"))},
                      [&](const PointJob&, const PointOutcome& o) { ok += o.exit_status == 0; });
  EXPECT_EQ(ok, 2);
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  int waited_out = 0;
  LocalPool(1, 0).Run({ShellJob("a", meet("a", "b")), ShellJob("b", meet("b", "a"))},
                      [&](const PointJob&, const PointOutcome& o) { waited_out += o.exit_status == 9; });
  EXPECT_EQ(waited_out, 1);  // one at a time: the first gives up, the second finds its file
}

TEST(LocalPool, BadSettingsAreInputErrors) {
  EXPECT_THROW(LocalPool(0, 0), InputError);
  EXPECT_THROW(LocalPool(1, -1), InputError);
}

}  // namespace
}  // namespace braver
