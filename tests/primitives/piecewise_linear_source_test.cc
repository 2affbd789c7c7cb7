#include "systems/primitives/piecewise_linear_source.h"

#include <gtest/gtest.h>

#include <cmath>

#include "systems/framework/diagram_builder.h"
#include "systems/framework/simulator.h"
#include "tests/block_test_util.h"

namespace braver {
namespace {

using V1 = Eigen::Matrix<double, 1, 1>;
using V3 = Eigen::Vector3d;

V1 S(double v) { return V1(v); }

// 0 until 1 s, up to 0.8 by 3 s, back down to -0.4 by 4 s, held: checked against the closed form.
TEST(PiecewiseLinearSource, InterpolatesBetweenKnotsAndHoldsOutside) {
  const PiecewiseLinearSource<1> p("p", {1.0, 3.0, 4.0}, {S(0.0), S(0.8), S(-0.4)});
  for (double t = -1.0; t < 6.0; t += 0.01) {
    const double expected = t < 1.0 ? 0.0 : t < 3.0 ? 0.4 * (t - 1.0) : t < 4.0 ? 0.8 - 1.2 * (t - 3.0) : -0.4;
    EXPECT_NEAR(p.ValueAt(t)[0], expected, 1e-12) << t;
  }
  EXPECT_EQ(p.ValueAt(3.0)[0], 0.8);  // at a knot: its value
}

TEST(PiecewiseLinearSource, OneKnotIsAConstant) {
  const PiecewiseLinearSource<3> p("p", {2.0}, {V3(1, -2, 3)});
  EXPECT_EQ(p.ValueAt(0.0), V3(1, -2, 3));
  EXPECT_EQ(p.ValueAt(10.0), V3(1, -2, 3));
}

TEST(PiecewiseLinearSource, OutputPortGivesTheValueAtTheSampleTime) {
  DiagramBuilder b;
  auto& p = b.Add<PiecewiseLinearSource<3>>("p", std::vector<double>{0.0, 1.0}, std::vector<V3>{V3::Zero(), V3(1, 2, -1)}, 2e-3);
  auto diagram = b.Build();
  Simulator sim(*diagram);
  for (double t : {0.0, 0.25, 0.5, 1.0, 1.5}) {
    sim.AdvanceTo(t);
    EXPECT_LT((sim.context().Get(p.y()) - std::min(t, 1.0) * V3(1, 2, -1)).norm(), 1e-12) << t;
  }
}

TEST(PiecewiseLinearSource, RejectsBadKnots) {
  test::ExpectInputError([] { PiecewiseLinearSource<1>("p", {}, {}); }, {"'p'", "'times'"});
  test::ExpectInputError([] { PiecewiseLinearSource<1>("p", {0.0, 1.0}, {S(1.0)}); }, {"'p'", "'times'", "2 times and 1 values"});
  test::ExpectInputError([] { PiecewiseLinearSource<1>("p", {0.0, 0.0}, {S(1.0), S(2.0)}); }, {"'p'", "'times'", "increase"});
  test::ExpectInputError([] { PiecewiseLinearSource<1>("p", {1.0, 0.5}, {S(1.0), S(2.0)}); }, {"'p'", "'times'"});
  test::ExpectInputError([] { PiecewiseLinearSource<1>("p", {NAN}, {S(1.0)}); }, {"'p'", "'times'"});
  test::ExpectInputError([] { PiecewiseLinearSource<1>("p", {0.0}, {S(NAN)}); }, {"'p'", "'values'"});
  test::ExpectInputError([] { PiecewiseLinearSource<1>("p", {0.0}, {S(1.0)}, -1.0); }, {"'p'", "'period'"});
}

}  // namespace
}  // namespace braver
