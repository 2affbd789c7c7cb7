// ResultsWriter: one row per point, the union of the summary fields, statuses and quoting.
#include "sweeps/results_writer.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace braver {
namespace {

std::string Read(const std::string& path) {
  std::ifstream f(path);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

TEST(ResultsWriter, OneRowPerPointWithEverySummaryField) {
  const std::string dir = testing::TempDir() + "/results_writer";
  std::filesystem::remove_all(dir);
  SweepPlan plan;
  plan.scenario = "walk";
  plan.axis_names = {"speed"};
  std::vector<std::optional<PointOutcome>> outcomes;
  const char* summaries[] = {"{\"fell\": false, \"reason\": \"\", \"mean_speed_x\": 0.1}",
                             "{\"fell\": true, \"reason\": \"pitch, roll\", \"extra\": [1, 2]}", nullptr};
  for (int i = 0; i < 3; ++i) {
    SweepPoint p;
    p.index = i;
    p.axis_values = {{"speed", std::to_string(i)}};
    p.args = {"run", "walk", std::to_string(i)};
    p.Seal();
    std::filesystem::create_directories(dir + "/runs/" + p.id);
    if (summaries[i]) std::ofstream(dir + "/runs/" + p.id + "/summary.json") << summaries[i];
    PointOutcome o;
    o.key = p.key;
    o.exit_status = i == 0 ? 0 : i == 1 ? 3 : 1;
    o.wall_s = 0.5;
    o.stderr_tail = i == 2 ? "bad \"thing\"\nsecond line" : "";
    outcomes.push_back(o);
    plan.points.push_back(p);
  }
  outcomes.push_back(std::nullopt);
  SweepPoint never;
  never.index = 3;
  never.axis_values = {{"speed", "3"}};
  never.Seal();
  plan.points.push_back(never);
  ResultsWriter::Write(dir, plan, outcomes);
  const std::string csv = Read(dir + "/results.csv");
  std::istringstream lines(csv);
  std::string header, r0, r1, r2, r3;
  std::getline(lines, header);
  std::getline(lines, r0);
  std::getline(lines, r1);
  std::getline(lines, r2);
  std::getline(lines, r3);
  EXPECT_EQ(header, "point,id,speed,status,exit_status,fell,reason,mean_speed_x,extra_0,extra_1,point_wall_s,run_dir,error");
  EXPECT_EQ(r0, "0," + plan.points[0].id + ",0,ok,0,false,,0.1,,,0.5,runs/" + plan.points[0].id + ",");
  EXPECT_EQ(r1, "1," + plan.points[1].id + ",1,fell,3,true,\"pitch, roll\",,1,2,0.5,runs/" + plan.points[1].id + ",");
  EXPECT_EQ(r2, "2," + plan.points[2].id + ",2,failed,1,,,,,,0.5,runs/" + plan.points[2].id +
                    ",\"exit 1: bad \"\"thing\"\" | second line\"");
  EXPECT_EQ(r3, "3," + never.id + ",3,pending,,,,,,,,runs/" + never.id + ",");
  EXPECT_THAT(Read(dir + "/results.md"), testing::HasSubstr("4 points, 1 ok, 1 fell, 1 failed, 1 not run"));
}

// An --engine axis and the summary's own `engine` field: two columns, the field's headed
// summary.engine, each holding its own value.
TEST(ResultsWriter, ASummaryFieldNamedLikeAnAxisGetsItsOwnColumn) {
  const std::string dir = testing::TempDir() + "/results_writer_clash";
  std::filesystem::remove_all(dir);
  SweepPlan plan;
  plan.scenario = "walk";
  plan.axis_names = {"engine"};
  std::vector<std::optional<PointOutcome>> outcomes;
  SweepPoint p;
  p.index = 0;
  p.axis_values = {{"engine", "mujoco"}};
  p.args = {"run", "walk", "--engine", "mujoco"};
  p.Seal();
  std::filesystem::create_directories(dir + "/runs/" + p.id);
  std::ofstream(dir + "/runs/" + p.id + "/summary.json") << "{\"engine\": \"recorded\", \"fell\": false}";
  PointOutcome o;
  o.key = p.key;
  o.exit_status = 0;
  o.wall_s = 0.5;
  outcomes.push_back(o);
  plan.points.push_back(p);
  ResultsWriter::Write(dir, plan, outcomes);
  std::istringstream lines(Read(dir + "/results.csv"));
  std::string header, row;
  std::getline(lines, header);
  std::getline(lines, row);
  EXPECT_EQ(header, "point,id,engine,status,exit_status,summary.engine,fell,point_wall_s,run_dir,error");
  EXPECT_EQ(row, "0," + p.id + ",mujoco,ok,0,recorded,false,0.5,runs/" + p.id + ",");
}

// With table columns, results.md shows those summary fields per point (numbers to 4 digits,
// '|' in text replaced so the table holds) for every point.
TEST(ResultsWriter, TableColumnsShowSummaryFieldsInResultsMd) {
  const std::string dir = testing::TempDir() + "/results_writer_table";
  std::filesystem::remove_all(dir);
  SweepPlan plan;
  plan.scenario = "walk";
  plan.axis_names = {"fault"};
  plan.table_columns = {"reason", "drift_x_m", "missing"};
  std::vector<std::optional<PointOutcome>> outcomes;
  for (int i = 0; i < 60; ++i) {
    SweepPoint p;
    p.index = i;
    p.axis_values = {{"fault", "f" + std::to_string(i)}};
    p.args = {"run", "walk", std::to_string(i)};
    p.Seal();
    std::filesystem::create_directories(dir + "/runs/" + p.id);
    std::ofstream(dir + "/runs/" + p.id + "/summary.json") << "{\"reason\": \"a|b\", \"drift_x_m\": 0.0123456789}";
    PointOutcome o;
    o.key = p.key;
    o.exit_status = 0;
    outcomes.push_back(o);
    plan.points.push_back(p);
  }
  ResultsWriter::Write(dir, plan, outcomes);
  const std::string md = Read(dir + "/results.md");
  EXPECT_THAT(md, testing::HasSubstr("| point | fault | status | reason | drift_x_m | missing | wall s | run |"));
  EXPECT_THAT(md, testing::HasSubstr("| 59 | f59 | ok | a/b | 0.01235 |  |"));  // all 60 rows
  EXPECT_THAT(md, testing::Not(testing::HasSubstr("more rows")));
}

}  // namespace
}  // namespace braver
