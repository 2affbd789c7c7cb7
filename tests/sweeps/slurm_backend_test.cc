// SlurmBackend: the array job's size and chunks, and its script run by bash as a task would be.
// The real one-node cluster: tests/apps/sweep_slurm_test.cc.
#include "sweeps/slurm_backend.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "sweeps/child_process.h"
#include "systems/framework/input_error.h"

namespace braver {
namespace {

TEST(SlurmBackend, ScriptHasOneTaskPerChunk) {
  SlurmOptions o;
  o.chunk = 3;
  o.partition = "debug";
  o.time = "00:10:00";
  o.sbatch_args = {"--mem=1G"};
  const std::string s = SlurmBackend(o, 2.5, "/opt/braver", "/data/sweep").Script(8);
  EXPECT_THAT(s, testing::HasSubstr("#SBATCH --array=0-2\n"));  // 3 + 3 + 2 points
  EXPECT_THAT(s, testing::HasSubstr("#SBATCH --partition=debug\n#SBATCH --time=00:10:00\n#SBATCH --mem=1G\n"));
  EXPECT_THAT(s, testing::HasSubstr("#SBATCH --output=/data/sweep/slurm/task_%A_%a.out\n"));
  EXPECT_THAT(s, testing::HasSubstr("'/opt/braver' sweep --exec-point \"$run\" --point-timeout 2.5"));
  EXPECT_EQ(SlurmBackend(o, 0, "b", "/d").Script(9).find("--array=0-2\n") != std::string::npos, true);
  EXPECT_EQ(SlurmBackend(o, 0, "b", "/d").Script(10).find("--array=0-3\n") != std::string::npos, true);
}

// Task 2 of chunk 3 over 8 points takes lines 7 and 8 (bash runs the script with `echo` as braver).
TEST(SlurmBackend, EachTaskTakesItsChunkOfPoints) {
  const std::string dir = testing::TempDir() + "/slurm_script";
  std::filesystem::create_directories(dir + "/slurm");
  std::ofstream p(dir + "/slurm/points.txt");
  for (int i = 1; i <= 8; ++i) p << "/runs/p" << i << "\n";
  p.close();
  SlurmOptions o;
  o.chunk = 3;
  std::ofstream(dir + "/sweep.sbatch") << SlurmBackend(o, 0, "echo", dir).Script(8);
  for (const auto& [task, want] : std::vector<std::pair<std::string, std::string>>{
           {"0", "p1 p2 p3"}, {"2", "p7 p8"}}) {
    const auto c = ChildProcess::Capture({"/usr/bin/env", "SLURM_ARRAY_TASK_ID=" + task, "bash", dir + "/sweep.sbatch"});
    std::string got;
    for (size_t at = 0; (at = c.output.find("/runs/", at)) != std::string::npos; at += 6)
      got += (got.empty() ? "" : " ") + c.output.substr(at + 6, c.output.find(' ', at) - at - 6);
    EXPECT_EQ(got, want) << c.output;
  }
}

TEST(SlurmBackend, BadOptionsAreInputErrors) {
  SlurmOptions o;
  o.chunk = 0;
  EXPECT_THROW(SlurmBackend(o, 0, "b", "/d"), InputError);
  o.chunk = 1;
  o.sbatch_args = {"mem=1G"};
  EXPECT_THROW(SlurmBackend(o, 0, "b", "/d"), InputError);
}

}  // namespace
}  // namespace braver
