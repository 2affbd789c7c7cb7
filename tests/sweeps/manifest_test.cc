// Manifest: a point counts as run only when its outcome carries its exact key.
#include "sweeps/manifest.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace braver {
namespace {

TEST(Manifest, RecordedOnlyForTheSameArguments) {
  const std::string dir = testing::TempDir() + "/manifest";
  std::filesystem::remove_all(dir);
  SweepPlan plan;
  plan.scenario = "walk";
  for (const char* speed : {"0", "0.1"}) {
    SweepPoint p;
    p.index = static_cast<int>(plan.points.size());
    p.args = {"run", "walk", "--speed", speed};
    p.Seal();
    plan.points.push_back(p);
  }
  const Manifest m(dir);
  EXPECT_EQ(m.RunDir(plan.points[0]), dir + "/runs/" + plan.points[0].id);
  std::filesystem::create_directories(m.RunDir(plan.points[0]));
  PointOutcome o;
  o.key = plan.points[0].key;
  o.exit_status = 3;
  o.Write(m.RunDir(plan.points[0]) + "/outcome.json");
  ASSERT_TRUE(m.Recorded(plan.points[0]));
  EXPECT_STREQ(m.Recorded(plan.points[0])->StatusName(), "fell");
  EXPECT_FALSE(m.Recorded(plan.points[1]));
  // An outcome in the folder with another key (a hash collision or a hand-edited folder) is not the point's.
  std::filesystem::create_directories(m.RunDir(plan.points[1]));
  o.key = "something else";
  o.Write(m.RunDir(plan.points[1]) + "/outcome.json");
  EXPECT_FALSE(m.Recorded(plan.points[1]));
  m.Write(plan);
  std::ifstream f(dir + "/manifest.tsv");
  std::stringstream s;
  s << f.rdbuf();
  EXPECT_EQ(s.str(), "index\tid\tstatus\targuments\n0\t" + plan.points[0].id + "\tfell\trun walk --speed 0\n1\t" +
                         plan.points[1].id + "\tpending\trun walk --speed 0.1\n");
}

}  // namespace
}  // namespace braver
