// LogCsv reads back what LogSink writes: header names without units, numbers, named errors.
#include "apps/log_csv.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include "systems/framework/input_error.h"

namespace braver {
namespace {

std::string Write(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "/" + name;
  std::ofstream(path) << text;
  return path;
}

TEST(LogCsv, ReadsColumnsByNameWithoutUnits) {
  const LogCsv log(Write("ok.csv", "t [s],base_z [m],contact_left\n0,0.38,1\n0.002,0.379,0\n"));
  EXPECT_EQ(log.rows(), 2u);
  EXPECT_TRUE(log.Has("base_z"));
  EXPECT_FALSE(log.Has("base_z [m]"));
  EXPECT_EQ(log.Column("t"), (std::vector<double>{0.0, 0.002}));
  EXPECT_EQ(log.Column("contact_left"), (std::vector<double>{1.0, 0.0}));
}

TEST(LogCsv, BadFilesAreNamedErrors) {
  EXPECT_THROW(LogCsv("/nonexistent/log.csv"), InputError);
  try {
    LogCsv log(Write("bad.csv", "t [s],x\n0,abc\n"));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("column 'x' is not a number"));
  }
  const LogCsv log(Write("short.csv", "t [s]\n0\n"));
  EXPECT_THROW(log.Column("pitch"), InputError);
  EXPECT_THROW(LogCsv(Write("rows.csv", "t,x\n0\n")), InputError);
}

}  // namespace
}  // namespace braver
