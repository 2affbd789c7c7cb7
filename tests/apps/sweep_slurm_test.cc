// `braver sweep --backend slurm` on a real one-node Slurm cluster started by the test: the
// 8-point sweep in array tasks of 3 points gives the results of the local pool, and no daemon
// is left behind.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <thread>

#include "tests/apps/slurm_cluster.h"
#include "tests/apps/sweep_test_util.h"

namespace braver {
namespace {

using namespace sweep_test;

TEST(SweepSlurm, ArrayJobOfChunksGivesTheLocalResults) {
  const std::string d = Fresh("sweep_slurm");
  const auto local = RunBraver({"sweep", EightPointSweep(d), "--out", d + "/local", "--jobs", "2"});
  ASSERT_EQ(local.exit_status, 0) << local.output;
  std::vector<pid_t> daemons;
  std::string conf;
  {
    SlurmCluster cluster;
    ASSERT_EQ(cluster.error(), "");
    conf = cluster.conf();
    daemons = cluster.Pids();
    ASSERT_EQ(daemons.size(), 3u);  // munged, slurmctld, slurmd
    const auto r = RunBraver({"sweep", EightPointSweep(d), "--out", d + "/slurm", "--backend", "slurm", "--chunk", "3"});
    ASSERT_EQ(r.exit_status, 0) << r.output;
    EXPECT_THAT(r.output, testing::HasSubstr("(3 array tasks of up to 3 points)"));
    EXPECT_THAT(ReadFile(d + "/slurm/sweep.sbatch"), testing::HasSubstr("#SBATCH --array=0-2\n"));
    ExpectSameResults(ReadResults(d + "/local"), ReadResults(d + "/slurm"));
    // While an earlier submission of a sweep is still queued, running it again is refused.
    std::ofstream(d + "/sleep.sbatch") << "#!/bin/bash\nsleep 60\n";
    const auto sub = ChildProcess::Capture({"sbatch", "--parsable", "--output=/dev/null", d + "/sleep.sbatch"});
    ASSERT_EQ(sub.exit_status, 0) << sub.output;
    const std::string job = sub.output.substr(0, sub.output.find_first_of(";\n"));
    std::filesystem::create_directories(d + "/busy/slurm");
    std::ofstream(d + "/busy/slurm/job_id") << job << "\n";
    const auto busy = RunBraver({"sweep", EightPointSweep(d), "--out", d + "/busy", "--backend", "slurm"});
    // Positive control of the leftover check below: the running job's slurmstepd is found.
    bool stepd_seen = false;
    for (int i = 0; i < 100 && !stepd_seen; ++i) {
      stepd_seen = !SlurmCluster::Leftovers(conf).empty();
      if (!stepd_seen) std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    EXPECT_TRUE(stepd_seen) << "no process with SLURM_CONF=" << conf << " while job " << job << " runs";
    ChildProcess::Capture({"scancel", job});
    EXPECT_EQ(busy.exit_status, 2);
    EXPECT_THAT(busy.output, testing::HasSubstr("Slurm job " + job + " of an earlier run of this sweep is still queued or running"));
  }
  for (pid_t p : daemons) EXPECT_FALSE(SlurmCluster::Alive(p)) << "daemon " << p << " still runs";
  // Nor a slurmstepd or a job's process (the sleep job above was running when the cluster stopped).
  EXPECT_THAT(SlurmCluster::Leftovers(conf), testing::IsEmpty());
}

}  // namespace
}  // namespace braver
