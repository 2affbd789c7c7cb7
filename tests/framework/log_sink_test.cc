#include "systems/framework/log_sink.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "systems/framework/diagram_builder.h"
#include "systems/framework/simulator.h"
#include "tests/framework/test_blocks.h"

namespace braver {
namespace {

std::string ReadFile(const std::string& path) {
  std::ifstream f(path);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

TEST(LogSink, RecordsAtItsPeriodAndWritesCsvWithUnits) {
  DiagramBuilder b("top");
  auto& clock = b.Add<test::Clock>("clock");
  auto& vc = b.Add<test::VectorClock<3>>("vc");
  auto& log = b.Add<LogSink>("log", 0.1, 1.0);
  b.Connect(clock.y, log.AddChannel<double>("clock", {"clk"}, {"s"}));
  b.Connect(vc.y, log.AddChannel<Eigen::Vector3d>("v", {"vx", "vy", "vz"}, {"m/s", "m/s", "m/s"}));
  auto d = b.Build();
  Simulator sim(*d);
  sim.AdvanceTo(0.5);
  const Context& c = sim.context().Of(log);
  ASSERT_EQ(log.num_rows(c), 5);
  const std::vector<double> vy = log.Series(c, "vy");
  for (int k = 0; k < 5; ++k) EXPECT_EQ(vy[k], 200 * k * 0.5e-3) << k;  // t = tick * base step
  const std::string path = ::testing::TempDir() + "/log_sink_test.csv";
  log.WriteCsv(c, path);
  const std::string csv = ReadFile(path);
  EXPECT_THAT(csv, ::testing::StartsWith("t [s],clk [s],vx [m/s],vy [m/s],vz [m/s]\n0,0,0,0,0\n0.1,0.1,0.1,0.1,0.1\n"));
}

TEST(LogSink, CountsRowsBeyondCapacity) {
  DiagramBuilder b("top");
  auto& clock = b.Add<test::Clock>("clock");
  auto& log = b.Add<LogSink>("log", 0.1, 0.2);  // room for 0.2 / 0.1 + 2 = 4 rows
  b.Connect(clock.y, log.AddChannel<double>("clock", {"clk"}));
  auto d = b.Build();
  Simulator sim(*d);
  sim.AdvanceTo(1.0);
  EXPECT_EQ(log.num_rows(sim.context().Of(log)), 4);
  EXPECT_EQ(log.dropped_rows(sim.context().Of(log)), 6);
}

TEST(LogSink, ErrorsNameTheProblem) {
  LogSink log("log", 0.1, 1.0);
  EXPECT_THROW(log.AddChannel<Eigen::Vector3d>("v", {"a", "b"}), InputError);
  log.AddChannel<double>("a", {"a"});
  EXPECT_THROW(log.AddChannel<double>("b", {"a"}), InputError);
  EXPECT_THROW(LogSink("bad", 0.0, 1.0), InputError);
  try {
    log.Column("nope");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("no column 'nope'; columns: t, a"));
  }
}

TEST(LogSink, UnwritablePathIsAClearError) {
  DiagramBuilder b("top");
  auto& clock = b.Add<test::Clock>("clock");
  auto& log = b.Add<LogSink>("log", 0.1, 1.0);
  b.Connect(clock.y, log.AddChannel<double>("clock", {"clk"}));
  auto d = b.Build();
  Simulator sim(*d);
  sim.AdvanceTo(0.3);
  try {
    log.WriteCsv(sim.context().Of(log), "/nonexistent/dir/log.csv");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("cannot write the log to '/nonexistent/dir/log.csv'"));
  }
}

}  // namespace
}  // namespace braver
