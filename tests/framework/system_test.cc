#include "systems/framework/system.h"

#include <gtest/gtest.h>

#include "tests/framework/test_blocks.h"

namespace braver {
namespace {

TEST(System, DeclaresPortsWithTypesUnitsAndFeedthrough) {
  test::Scale s("scale", 2.0);
  ASSERT_EQ(s.num_inputs(), 1);
  ASSERT_EQ(s.num_outputs(), 1);
  EXPECT_EQ(s.input_info(0).name, "u");
  EXPECT_EQ(s.input_info(0).unit, "m");
  EXPECT_EQ(s.input_info(0).type_name, "double");
  EXPECT_EQ(s.output_info(0).feedthrough, std::vector<int>{0});
  test::Pass<Eigen::Vector3d> p("p");
  EXPECT_EQ(p.output_info(0).type_name, "Vector<3>");
}

TEST(System, GetPortByNameChecksNameAndType) {
  test::Scale s("scale", 2.0);
  EXPECT_EQ(s.GetInput<double>("u").index, 0);
  try {
    s.GetInput<double>("v");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'scale' has no input named 'v'; its inputs are: u"), std::string::npos) << e.what();
  }
  try {
    s.GetOutput<Eigen::Vector3d>("y");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'scale.y' has type double, not Vector<3>"), std::string::npos) << e.what();
  }
}

TEST(System, RejectsBadNamesAndPeriods) {
  EXPECT_THROW(test::Scale("", 1.0), InputError);
  EXPECT_THROW(test::Scale("a.b", 1.0), InputError);
  EXPECT_THROW(test::Clock("c", -1.0), InputError);
  EXPECT_THROW(test::Clock("c", std::nan("")), InputError);
}

TEST(System, StateImpliesUpdate) {
  EXPECT_TRUE(test::Accumulate("a").has_update());
  EXPECT_FALSE(test::Scale("s", 1.0).has_update());
}

}  // namespace
}  // namespace braver
