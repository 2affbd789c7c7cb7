// Progress: a redrawn bar on a terminal, one line per ~5 % otherwise.
#include "sweeps/progress.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>

namespace braver {
namespace {

TEST(Progress, OneLinePerFivePercentWhenNotATerminal) {
  std::ostringstream s;
  Progress p(s, false, 200);
  PointOutcome ok, fell, failed;
  ok.exit_status = 0;
  fell.exit_status = 3;
  failed.exit_status = 1;
  for (int i = 0; i < 200; ++i) p.Add(i % 10 == 0 ? fell : i % 50 == 1 ? failed : ok);
  p.Finish();
  const std::string out = s.str();
  EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 20);
  EXPECT_THAT(out, testing::HasSubstr("[####################] 200/200  falls 20  failed 4  ETA 0m00s\n"));
  EXPECT_THAT(out, testing::HasSubstr("] 10/200 "));
  EXPECT_EQ(out.find('\r'), std::string::npos);
}

TEST(Progress, RedrawnBarOnATerminal) {
  std::ostringstream s;
  Progress p(s, true, 4);
  PointOutcome ok;
  ok.exit_status = 0;
  for (int i = 0; i < 4; ++i) p.Add(ok);
  p.Finish();
  const std::string out = s.str();
  EXPECT_EQ(std::count(out.begin(), out.end(), '\r'), 4);
  EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 1);
  EXPECT_THAT(out, testing::HasSubstr("\r[##########----------] 2/4  falls 0  failed 0"));
}

}  // namespace
}  // namespace braver
