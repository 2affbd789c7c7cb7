#include "systems/primitives/unit_delay.h"

#include <gtest/gtest.h>

#include <cmath>

#include "systems/framework/diagram_builder.h"
#include "systems/framework/simulator.h"
#include "systems/primitives/gain.h"
#include "systems/primitives/sine_source.h"
#include "tests/block_test_util.h"

namespace braver {
namespace {

using V1 = Eigen::Matrix<double, 1, 1>;
using V3 = Eigen::Vector3d;

TEST(UnitDelay, HasNoFeedthrough) {
  UnitDelay<3> d("d");
  EXPECT_TRUE(d.output_info(0).feedthrough.empty());
  EXPECT_TRUE(d.has_update());
}

// At its own period (here 2 ms, the source runs every 0.5 ms): y at sample k is u at sample k-1.
TEST(UnitDelay, DelaysByOneSample) {
  const double h = 0.5e-3, period = 2e-3;
  DiagramBuilder b;
  auto& src = b.Add<SineSource<3>>("src", V3(1, 2, 3), V3(3, 5, 11));
  auto& d = b.Add<UnitDelay<3>>("d", period, V3(-1, -2, -3));
  b.Connect(src.y(), d.u());
  auto diagram = b.Build();
  Simulator sim(*diagram);
  for (long tick = 0; tick <= 400; ++tick) {
    sim.AdvanceTo(tick * h);
    const long k = tick / 4;  // the delay's current sample
    const V3 expected = k == 0 ? V3(-1, -2, -3) : src.ValueAt((k - 1) * period);
    EXPECT_EQ(sim.context().Get(d.y()), expected) << "tick " << tick;
  }
}

// g1 -> delay -> g2 -> g1: a loop broken by the delay builds and runs, x_k = (a b)^k x_0.
TEST(UnitDelay, BreaksAnAlgebraicLoop) {
  DiagramBuilder b;
  auto& g1 = b.Add<Gain<1>>("g1", 0.5);
  auto& d = b.Add<UnitDelay<1>>("delay", 0.0, V1(1.0));
  auto& g2 = b.Add<Gain<1>>("g2", -1.5);
  b.Connect(g1.y(), d.u());
  b.Connect(d.y(), g2.u());
  b.Connect(g2.y(), g1.u());
  auto diagram = b.Build();
  Simulator sim(*diagram);
  for (int k = 0; k <= 30; ++k) {
    sim.AdvanceTo(k * diagram->base_step());
    EXPECT_NEAR(sim.context().Get(d.y())[0], std::pow(-0.75, k), 1e-15) << "k " << k;
  }
}

TEST(UnitDelay, GainGainLoopIsRejected) {
  DiagramBuilder b;
  auto& g1 = b.Add<Gain<1>>("g1", 0.5);
  auto& g2 = b.Add<Gain<1>>("g2", 2.0);
  b.Connect(g1.y(), g2.u());
  b.Connect(g2.y(), g1.u());
  test::ExpectInputError([&] { b.Build(); }, {"algebraic loop", "g1.y", "g2.u", "g2.y", "g1.u"});
}

TEST(UnitDelay, RejectsBadParameters) {
  test::ExpectInputError([&] { UnitDelay<1>("d", -0.002); }, {"UnitDelay<1> 'd'", "'period'"});
  test::ExpectInputError([&] { UnitDelay<1>("d", 0.0, V1(NAN)); }, {"'d'", "'initial'"});
}

}  // namespace
}  // namespace braver
