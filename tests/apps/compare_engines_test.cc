// `braver run compare-engines`: the same walk on both engines, their summaries, the table and the
// comparison log; and `braver graph plant --engine mujoco`. Called in process.
#include "apps/compare_engines.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "apps/log_table.h"
#include "tests/apps/run_braver.h"

namespace braver {
namespace {

using braver::app_testing::RunBraver;

std::string Read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(CompareEngines, RunsTheSameWalkOnBothEnginesSideBySide) {
  const std::string dir = ::testing::TempDir() + "/compare_engines";
  testing::internal::CaptureStdout();
  const int rc = RunBraver({"run", "compare-engines", "--out", dir, "--duration", "2.5", "--speed", "0.1",
                            "--observers", "proposed,gm:10", "--disturbance", "force:y:step:amp=5"});
  testing::internal::GetCapturedStdout();
  ASSERT_EQ(rc, 0);
  EXPECT_THAT(Read(dir + "/simbody/summary.json"), ::testing::HasSubstr("\"engine\": \"simbody\""));
  EXPECT_THAT(Read(dir + "/mujoco/summary.json"), ::testing::HasSubstr("\"engine\": \"mujoco\""));
  const std::string table = Read(dir + "/table.md");
  EXPECT_THAT(table, ::testing::HasSubstr("| mean_speed_x |"));
  EXPECT_THAT(table, ::testing::HasSubstr("| proposed | f_y |"));
  EXPECT_THAT(table, ::testing::HasSubstr("| gm10 | tau_x |"));
  // The comparison log holds both runs: the same start, then each engine's own motion.
  const LogTable cmp = LogTable::Read(dir + "/compare.csv");
  const LogTable s = LogTable::Read(dir + "/simbody/log.csv"), m = LogTable::Read(dir + "/mujoco/log.csv");
  ASSERT_EQ(cmp.rows(), s.rows());
  EXPECT_EQ(cmp.Column("pitch_simbody"), s.Column("pitch"));
  EXPECT_EQ(cmp.Column("base_z_mujoco"), m.Column("base_z"));
  EXPECT_NE(cmp.Column("base_z_mujoco").back(), cmp.Column("base_z_simbody").back());
  EXPECT_DOUBLE_EQ(cmp.Column("grf_z_mujoco")[100], m.Column("grf_left_z")[100] + m.Column("grf_right_z")[100]);
  // Both stand on the same weight: the mean vertical contact force over the run is m g.
  for (const char* c : {"grf_z_simbody", "grf_z_mujoco"}) {
    double sum = 0.0;
    for (double f : cmp.Column(c)) sum += f;
    EXPECT_NEAR(sum / cmp.rows(), 8.599 * 9.81, 0.05 * 8.599 * 9.81) << c;
  }
}

TEST(CompareEngines, EngineAndGraphFlagsAreRejected) {
  testing::internal::CaptureStderr();
  EXPECT_EQ(RunBraver({"run", "compare-engines", "--engine", "mujoco"}), 2);
  EXPECT_EQ(RunBraver({"run", "walk", "--engine", "bullet"}), 2);
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_THAT(err, ::testing::HasSubstr("drop --engine"));
  EXPECT_THAT(err, ::testing::HasSubstr("--engine"));
}

TEST(CompareEngines, GraphDrawsThePlantOnMujoco) {
  const std::string dot = ::testing::TempDir() + "/plant_mujoco.dot";
  testing::internal::CaptureStdout();
  ASSERT_EQ(RunBraver({"graph", "plant", "--engine", "mujoco", "-o", dot}), 0);
  testing::internal::GetCapturedStdout();
  EXPECT_THAT(Read(dot), ::testing::HasSubstr("BraverPlant (MuJoCo)"));
  testing::internal::CaptureStderr();
  EXPECT_EQ(RunBraver({"graph", "estimator", "--engine", "mujoco", "-o", dot}), 2);
  EXPECT_THAT(testing::internal::GetCapturedStderr(), ::testing::HasSubstr("has no plant"));
}

}  // namespace
}  // namespace braver
