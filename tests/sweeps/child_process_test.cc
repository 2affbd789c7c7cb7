// ChildProcess: output to files, exit statuses, a command that cannot start, kill of the group.
#include "sweeps/child_process.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <sstream>

namespace braver {
namespace {

TEST(ChildProcess, CapturesOutputAndExitStatus) {
  const auto c = ChildProcess::Capture({"/bin/sh", "-c", "echo out; echo err >&2; exit 7"});
  EXPECT_EQ(c.exit_status, 7);
  EXPECT_THAT(c.output, testing::HasSubstr("out\n"));
  EXPECT_THAT(c.output, testing::HasSubstr("err\n"));
  const auto missing = ChildProcess::Capture({"/nonexistent/program"});
  EXPECT_EQ(missing.exit_status, 127);
  EXPECT_THAT(missing.output, testing::HasSubstr("cannot execute /nonexistent/program"));
}

TEST(ChildProcess, KillEndsTheWholeProcessGroup) {
  const std::string dir = testing::TempDir();
  const std::string pidfile = dir + "/grandchild.pid";
  std::remove(pidfile.c_str());
  ChildProcess p({"/bin/sh", "-c", "sleep 30 & echo $! > " + pidfile + "; wait"}, dir + "/kill.out", dir + "/kill.out");
  pid_t grandchild = 0;
  for (int i = 0; i < 500 && grandchild == 0; ++i) {  // up to 5 s for the shell to start it
    std::ifstream f(pidfile);
    f >> grandchild;
    if (grandchild == 0) usleep(10000);
  }
  ASSERT_GT(grandchild, 0);
  EXPECT_FALSE(p.Poll());
  p.Kill();
  const int st = p.Wait();
  EXPECT_TRUE(WIFSIGNALED(st));
  EXPECT_EQ(WTERMSIG(st), SIGKILL);
  bool gone = false;
  for (int i = 0; i < 500 && !gone; ++i) {  // the orphaned sleep is reaped by init
    gone = kill(grandchild, 0) != 0;
    if (!gone) usleep(10000);
  }
  EXPECT_TRUE(gone) << "the sleep started by the killed shell still runs";
}

}  // namespace
}  // namespace braver
