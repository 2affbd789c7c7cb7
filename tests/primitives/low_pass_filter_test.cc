#include "systems/primitives/low_pass_filter.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "systems/framework/diagram_builder.h"
#include "systems/framework/simulator.h"
#include "systems/primitives/constant.h"
#include "tests/block_test_util.h"

namespace braver {
namespace {

using test::ExpectInputError;
using V1 = Eigen::Matrix<double, 1, 1>;
using V3 = Eigen::Vector3d;

TEST(LowPassFilter, PoleFromCutoffInHz) {
  // f_c = 1/(2 pi) Hz is lambda = 1 rad/s; with dt = 1 s the pole is exp(-1).
  LowPassFilter<1> a("a", 1.0 / (2.0 * std::numbers::pi), 1.0);
  EXPECT_NEAR(a.pole(), std::exp(-1.0), 1e-15);
  LowPassFilter<1> b("b", 5.0, 0.002);
  EXPECT_NEAR(b.pole(), std::exp(-2.0 * std::numbers::pi * 5.0 * 0.002), 1e-15);
  EXPECT_EQ(b.period(), 0.002);
  EXPECT_EQ(b.kind(), "LowPassFilter<1>");
}

TEST(LowPassFilter, DeclaresFeedthroughFromU) {
  LowPassFilter<3> f("f", 5.0, 0.002);
  ASSERT_EQ(f.num_inputs(), 1);
  ASSERT_EQ(f.num_outputs(), 1);
  EXPECT_EQ(f.output_info(0).feedthrough, std::vector<int>{0});
  EXPECT_EQ(f.input_info(0).type_name, "Vector<3>");
}

// Unit step from y_{-1} = 0 at 500 Hz inside a diagram with a 0.5 ms base step: at the filter's
// k-th sample (t = k * 2 ms) y_k = 1 - g^(k+1); between samples y holds.
TEST(LowPassFilter, StepResponseMatchesClosedForm) {
  DiagramBuilder b;
  auto& one = b.Add<Constant<3>>("one", V3::Ones());
  auto& lpf = b.Add<LowPassFilter<3>>("lpf", 5.0, 0.002);
  b.Connect(one.y(), lpf.u());
  auto diagram = b.Build();
  Simulator sim(*diagram);
  const double g = lpf.pole();
  double max_err = 0.0;
  for (long tick = 0; tick <= 4000; ++tick) {  // 2 s, 1000 filter samples
    sim.AdvanceTo(tick * 0.5e-3);
    const long k = tick / 4;  // the last filter sample at or before this tick
    const double expected = 1.0 - std::pow(g, static_cast<double>(k + 1));
    const V3 y = sim.context().Get(lpf.y());
    for (int i = 0; i < 3; ++i) max_err = std::max(max_err, std::abs(y[i] - expected));
  }
  test::Report("low-pass step response max error", max_err);
  EXPECT_LT(max_err, 1e-12);
}

TEST(LowPassFilter, InitialValueIsTheOutputBeforeTheFirstSample) {
  // y_{-1} = y0, u = 1: y_k = 1 - (1 - y0) g^(k+1); u == y0 keeps y at y0.
  LowPassFilter<1> f("f", 2.0, 0.01, V1(0.25));
  test::Harness<V1, V1> h(f);
  const double g = f.pole();
  for (int k = 0; k < 200; ++k) {
    EXPECT_NEAR(h.Step(V1(1.0))[0], 1.0 - 0.75 * std::pow(g, k + 1), 1e-12) << "k = " << k;
  }
  LowPassFilter<1> c("c", 2.0, 0.01, V1(-3.0));
  test::Harness<V1, V1> hc(c);
  for (int k = 0; k < 10; ++k) EXPECT_DOUBLE_EQ(hc.Step(V1(-3.0))[0], -3.0);
}

TEST(LowPassFilter, FreshRunRepeats) {
  DiagramBuilder b;
  auto& one = b.Add<Constant<1>>("one", V1(2.0));
  auto& lpf = b.Add<LowPassFilter<1>>("lpf", 3.0, 0.002, V1(1.0));
  b.Connect(one.y(), lpf.u());
  auto diagram = b.Build();
  Simulator first(*diagram);
  first.AdvanceTo(0.1);
  Simulator second(*diagram);
  second.AdvanceTo(0.1);
  EXPECT_EQ(first.context().Get(lpf.y())[0], second.context().Get(lpf.y())[0]);
  first.Initialize();  // Initialize resets the state to `initial`
  first.AdvanceTo(0.1);
  EXPECT_EQ(first.context().Get(lpf.y())[0], second.context().Get(lpf.y())[0]);
}

TEST(LowPassFilter, RejectsBadParameters) {
  const double nan = std::nan("");
  for (double c : {0.0, -1.0, nan, HUGE_VAL}) {
    ExpectInputError([&] { LowPassFilter<1>("lpf", c, 0.002); },
                     {"LowPassFilter<1> 'lpf'", "'cutoff_hz'", "Hz"});
  }
  for (double p : {0.0, -0.002, nan}) {
    ExpectInputError([&] { LowPassFilter<1>("lpf", 5.0, p); }, {"'lpf'", "'period'"});
  }
  ExpectInputError([&] { LowPassFilter<3>("lpf", 5.0, 0.002, V3(0, nan, 0)); },
                   {"'lpf'", "'initial'"});
}

}  // namespace
}  // namespace braver
