#include "systems/framework/system.h"

#include <gtest/gtest.h>

#include "systems/framework/diagram_builder.h"
#include "systems/framework/simulator.h"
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

// Outputs whose calc is a callable made at run time (as the Python module's blocks declare them):
// one output per offset, each y_i = u + i.
class Offsets : public System {
 public:
  Offsets(std::string name, int n) : System(std::move(name)) {
    u = DeclareInput<double>("u", "m");
    for (int i = 0; i < n; ++i) {
      DeclareOutput<double>("y" + std::to_string(i), "m",
                            [this, i](const Context& c, double* y) { *y = c.input(u) + i; }, {u.index});
    }
  }
  InputPort<double> u;
};

TEST(System, DeclaresOutputsComputedByCallables) {
  DiagramBuilder b("top");
  auto& clock = b.Add<test::Clock>("clock");
  auto& o = b.Add<Offsets>("offsets", 3);
  b.Connect(clock.y, o.u);
  auto d = b.Build();
  EXPECT_EQ(o.output_info(2).feedthrough, std::vector<int>{0});
  EXPECT_EQ(o.output_info(2).type_name, "double");
  Simulator sim(*d);
  sim.AdvanceTo(0.25);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(sim.context().Get(o.GetOutput<double>("y" + std::to_string(i))), 0.25 + i);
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
