// LogDiff on hand-written logs whose differences are known.
#include "apps/log_diff.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

namespace braver {
namespace {

LogTable Table(const std::string& name, const std::string& text) {
  const std::string path = testing::TempDir() + "/log_diff_" + name + ".csv";
  std::ofstream(path) << text;
  return LogTable::Read(path);
}

const LogDiff::Column& Find(const LogDiff& d, const std::string& name) {
  for (const auto& c : d.columns())
    if (c.name == name) return c;
  throw std::runtime_error("no column " + name);
}

TEST(LogDiff, IdenticalLogsAreEqualEvenWithNaNAndInfinity) {
  const std::string text = "t [s],x [m],f\n0,1.5,nan\n0.002,-2,inf\n";
  const LogDiff d(Table("same_a", text), Table("same_b", text));
  EXPECT_TRUE(d.Equal(0.0));
  EXPECT_TRUE(d.structure().empty());
  ASSERT_EQ(d.columns().size(), 3u);
  for (const auto& c : d.columns()) {
    EXPECT_EQ(c.max_abs, 0.0) << c.name;
    EXPECT_EQ(c.row, -1) << c.name;
  }
  EXPECT_THAT(d.Report(1e-9), testing::HasSubstr("all 3 common columns"));
}

TEST(LogDiff, LargestDifferencePerColumnWithWhereAndRelativeSize) {
  // x differs by 1e-12 at t = 0 (below 1e-9) and by 3e-6 on a value of 300 at t = 0.004
  // (relative 1e-8); y by 0.5 at t = 0.002 on values below 1 (relative = absolute).
  const LogDiff d(Table("a", "t [s],x [m],y\n0,1,0.25\n0.002,2,0.5\n0.004,300,0\n"),
                  Table("b", "t [s],x [m],y\n0,1.000000000001,0.25\n0.002,2,0\n0.004,300.000003,0\n"));
  const auto& x = Find(d, "x");
  EXPECT_NEAR(x.max_abs, 3e-6, 1e-12);
  EXPECT_EQ(x.row, 2);
  EXPECT_EQ(x.time, 0.004);
  EXPECT_NEAR(x.max_rel, 1e-8, 1e-13);
  const auto& y = Find(d, "y");
  EXPECT_EQ(y.max_abs, 0.5);
  EXPECT_EQ(y.max_rel, 0.5);
  EXPECT_EQ(y.time, 0.002);
  EXPECT_EQ(Find(d, "t").max_abs, 0.0);
  EXPECT_FALSE(d.Equal(1e-9));
  EXPECT_FALSE(d.Equal(0.1));
  EXPECT_TRUE(d.Equal(0.5));
  // The report lists the moved columns, largest first, and not the unchanged one.
  const std::string r = d.Report(1e-9);
  EXPECT_THAT(r, testing::HasSubstr("2 of 3 columns"));
  EXPECT_LT(r.find("| y |"), r.find("| x |"));
  EXPECT_EQ(r.find("| t |"), std::string::npos);
}

TEST(LogDiff, NaNAgainstANumberIsAnInfiniteDifference) {
  const LogDiff d(Table("nan_a", "t [s],x\n0,nan\n"), Table("nan_b", "t [s],x\n0,1\n"));
  EXPECT_TRUE(std::isinf(Find(d, "x").max_abs));
  EXPECT_FALSE(d.Equal(1e300));
}

TEST(LogDiff, MissingColumnsUnitsAndRowCountsAreStructuralDifferences) {
  const LogDiff d(Table("s_a", "t [s],x [m],only_a\n0,1,2\n0.002,1,2\n"), Table("s_b", "t [s],x [rad],only_b\n0,1,5\n"));
  EXPECT_FALSE(d.Equal(1e300));
  EXPECT_THAT(d.structure(), testing::UnorderedElementsAre(testing::HasSubstr("row counts differ: 2 and 1"),
                                                           testing::HasSubstr("'only_a' is only in the first log"),
                                                           testing::HasSubstr("'only_b' is only in the second log"),
                                                           testing::HasSubstr("'x' has unit 'm' and 'rad'")));
  EXPECT_EQ(d.columns().size(), 2u);  // t and x, over the common row
  EXPECT_EQ(Find(d, "x").max_abs, 0.0);
}

}  // namespace
}  // namespace braver
