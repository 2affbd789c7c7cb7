// ParallelBackend: the shell words of jobs.txt read back as the original arguments (checked by
// /bin/sh itself). Running real sweeps with GNU parallel: tests/apps/sweep_command_test.cc.
#include "sweeps/parallel_backend.h"

#include <gtest/gtest.h>

#include "sweeps/child_process.h"
#include "systems/framework/input_error.h"

namespace braver {
namespace {

TEST(ParallelBackend, QuotedWordsSurviveTheShell) {
  for (const std::string s : {"plain", "with space", "it's", "'", "$HOME `x` \"q\" \\ ;|&", ""}) {
    const auto c = ChildProcess::Capture({"/bin/sh", "-c", "printf %s " + ParallelBackend::Quote(s)});
    EXPECT_EQ(c.output, s);
  }
}

TEST(ParallelBackend, JobsMustBePositive) {
  EXPECT_THROW(ParallelBackend(0, 0, "braver", "/tmp", {}), InputError);
}

}  // namespace
}  // namespace braver
