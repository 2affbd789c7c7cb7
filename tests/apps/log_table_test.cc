// LogTable against hand-written CSV text: names and units, columns by name, named errors.
#include "apps/log_table.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "systems/framework/diagram_builder.h"
#include "systems/framework/input_error.h"
#include "systems/framework/log_sink.h"
#include "systems/framework/simulator.h"
#include "systems/primitives/sine_source.h"

namespace braver {
namespace {

std::string Write(const std::string& name, const std::string& text) {
  const std::string path = testing::TempDir() + "/log_table_" + name + ".csv";
  std::ofstream(path) << text;
  return path;
}

TEST(LogTable, ReadsNamesUnitsAndColumns) {
  const LogTable t = LogTable::Read(Write("ok", "t [s],base_x [m],contact_left,tau [N m]\n0,1.5,1,-2e-3\n0.002,nan,0,inf\n"));
  EXPECT_EQ(t.names(), (std::vector<std::string>{"t", "base_x", "contact_left", "tau"}));
  EXPECT_EQ(t.units(), (std::vector<std::string>{"s", "m", "", "N m"}));
  ASSERT_EQ(t.rows(), 2u);
  EXPECT_EQ(t.columns()[0][1], 0.002);
  EXPECT_EQ(t.columns()[3][0], -0.002);
  EXPECT_TRUE(std::isnan(t.columns()[1][1]));
  EXPECT_TRUE(std::isinf(t.columns()[3][1]));
  EXPECT_EQ(t.Find("contact_left"), 2);
  EXPECT_EQ(t.Find("nope"), -1);
}

TEST(LogTable, ColumnsByNameWithoutUnits) {
  const std::string path = Write("by_name", "t [s],base_z [m],contact_left\n0,0.38,1\n0.002,0.379,0\n");
  const LogTable t = LogTable::Read(path);
  EXPECT_EQ(t.rows(), 2u);
  EXPECT_TRUE(t.Has("base_z"));
  EXPECT_FALSE(t.Has("base_z [m]"));
  EXPECT_EQ(t.Column("t"), (std::vector<double>{0.0, 0.002}));
  EXPECT_EQ(t.Column("contact_left"), (std::vector<double>{1.0, 0.0}));
  try {
    t.Column("pitch");
    FAIL() << "no error for a missing column";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), testing::HasSubstr("the log '" + path + "' has no column 'pitch'"));
  }
}

TEST(LogTable, BadFilesAreErrorsNamingFileAndLine) {
  const auto message = [](const std::string& path) {
    try {
      LogTable::Read(path);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_THAT(message("/nonexistent/log.csv"), testing::HasSubstr("cannot read the log '/nonexistent/log.csv'"));
  EXPECT_THAT(message(Write("empty", "")), testing::HasSubstr("is empty"));
  EXPECT_THAT(message(Write("short", "t [s],x\n0,1\n0.1\n")), testing::HasSubstr("line 3: 1 cells for 2 header columns"));
  EXPECT_THAT(message(Write("text", "t [s],x\n0,1x\n")), testing::HasSubstr("line 2, column 'x': '1x' is not a number"));
}

}  // namespace
}  // namespace braver

namespace braver {
namespace {

// A log in memory is the same table as its CSV read back: names, units and every value bit for
// bit (WriteCsv writes the shortest text that reads back exactly), including values such as
// 0.1 and 1/3 that have no short decimal form.
TEST(LogTable, FromLogEqualsTheCsvReadBack) {
  DiagramBuilder b("d");
  auto& src = b.Add<SineSource<2>>("sine", Eigen::Vector2d(1.0 / 3.0, 0.1), Eigen::Vector2d(0.7, 1.3), Eigen::Vector2d::Zero(),
                                    Eigen::Vector2d(0.1, 0.0), 0.002);
  auto& log = b.Add<LogSink>("log", 0.002, 1.0);
  b.Connect(src.y(), log.AddChannel<Eigen::Vector2d>("s", {"a", "b"}, {"N", ""}));
  auto d = b.Build();
  Simulator sim(*d);
  sim.AdvanceTo(0.5);
  const std::string path = testing::TempDir() + "/log_table_from_log.csv";
  log.WriteCsv(sim.context().Of(log), path);
  const LogTable read = LogTable::Read(path), memory = LogTable::FromLog(log, sim.context().Of(log), "the test's log");
  EXPECT_EQ(memory.names(), read.names());
  EXPECT_EQ(memory.units(), read.units());
  ASSERT_EQ(memory.rows(), read.rows());
  EXPECT_GT(memory.rows(), 200u);
  EXPECT_EQ(memory.columns(), read.columns());  // exact equality of every double
  EXPECT_THROW(memory.Column("nosuch"), InputError);
}

}  // namespace
}  // namespace braver
