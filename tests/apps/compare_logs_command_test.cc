// `braver compare-logs`: its exit statuses and its errors.
#include "apps/compare_logs_command.h"

#include <gtest/gtest.h>

#include <fstream>

#include "systems/framework/input_error.h"

namespace braver {
namespace {

std::string Write(const std::string& name, const std::string& text) {
  const std::string path = testing::TempDir() + "/compare_logs_" + name + ".csv";
  std::ofstream(path) << text;
  return path;
}

TEST(CompareLogsCommand, ZeroWhenEqualOneWhenNot) {
  const std::string a = Write("a", "t [s],x [m]\n0,1\n0.002,2\n");
  const std::string b = Write("b", "t [s],x [m]\n0,1\n0.002,2.000001\n");
  EXPECT_EQ(CompareLogsCommand({a, a}), 0);
  EXPECT_EQ(CompareLogsCommand({a, b}), 1);                       // 5e-7 relative > 1e-9
  EXPECT_EQ(CompareLogsCommand({a, b, "--tol", "1e-6"}), 0);      // within 1e-6
}

TEST(CompareLogsCommand, BadInputsAreInputErrors) {
  const std::string a = Write("ok", "t [s],x [m]\n0,1\n");
  EXPECT_THROW(CompareLogsCommand({a, testing::TempDir() + "/no_such_log.csv"}), InputError);
  EXPECT_THROW(CompareLogsCommand({a, a, "--tol", "-1"}), InputError);
  EXPECT_EQ(CompareLogsCommand({a}), 2);  // a missing argument: the parser's usage error
}

}  // namespace
}  // namespace braver
