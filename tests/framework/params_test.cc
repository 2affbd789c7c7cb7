#include "systems/framework/params.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "systems/framework/input_error.h"

namespace braver {
namespace {

using ::testing::HasSubstr;

std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(Params, TypedGettersWithDefaults) {
  Params p(YAML::Load("{a: 1.5, n: 3, flag: true, s: hi, v: [1, 2, 3], c: 2}"), "spec:3, block 'x'");
  EXPECT_EQ(p.GetDouble("a"), 1.5);
  EXPECT_EQ(p.GetInt("n"), 3);
  EXPECT_TRUE(p.GetBool("flag", false));
  EXPECT_EQ(p.GetString("s"), "hi");
  EXPECT_EQ(p.GetVector("v", 3), Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(p.GetVector("c", 2), Eigen::Vector2d(2, 2));
  EXPECT_EQ(p.GetDouble("missing", 7.0), 7.0);
  EXPECT_NO_THROW(p.CheckAllUsed());
}

TEST(Params, ErrorsNameBlockAndParameter) {
  Params p(YAML::Load("{a: abc, n: 2.5, v: [1, 2], cutof: 3}"), "spec:3, block 'lpf'");
  EXPECT_THAT(ErrorOf([&] { p.GetDouble("a"); }), HasSubstr("spec:3, block 'lpf': parameter 'a' must be a number, got 'abc'"));
  EXPECT_THAT(ErrorOf([&] { p.GetInt("n"); }), HasSubstr("parameter 'n' must be an integer"));
  EXPECT_THAT(ErrorOf([&] { p.GetVector("v", 3); }), HasSubstr("parameter 'v' must be a number or a list of 3 numbers"));
  EXPECT_THAT(ErrorOf([&] { p.GetDouble("z"); }), HasSubstr("parameter 'z' is required"));
  EXPECT_THAT(ErrorOf([&] { p.CheckAllUsed(); }), HasSubstr("unknown parameter 'cutof'; this block takes: a, n, v, z"));
}

}  // namespace
}  // namespace braver
