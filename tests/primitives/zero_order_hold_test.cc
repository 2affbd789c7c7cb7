#include "systems/primitives/zero_order_hold.h"

#include <gtest/gtest.h>

#include <cmath>

#include "systems/framework/diagram_builder.h"
#include "systems/framework/simulator.h"
#include "systems/primitives/sine_source.h"
#include "tests/block_test_util.h"

namespace braver {
namespace {

using V1 = Eigen::Matrix<double, 1, 1>;
using V2 = Eigen::Vector2d;

// A 500 Hz hold fed by a sine source evaluated every 0.5 ms base step (2 kHz): at every tick the
// hold shows the source's value at the last multiple of 2 ms.
TEST(ZeroOrderHold, HoldsTheSampleOfTheLastSampleTime) {
  const double h = 0.5e-3, period = 2e-3;
  DiagramBuilder b;
  b.SetBaseStep(h);
  auto& src = b.Add<SineSource<2>>("src", V2(1.0, 3.0), V2(7.0, 31.0), V2(0.2, 0.0), V2(0.0, 1.0));
  auto& zoh = b.Add<ZeroOrderHold<2>>("zoh", period);
  b.Connect(src.y(), zoh.u());
  auto diagram = b.Build();
  Simulator sim(*diagram);
  int changes = 0;
  V2 last = V2::Constant(NAN);
  for (long tick = 0; tick <= 2000; ++tick) {
    sim.AdvanceTo(tick * h);
    const long sample_tick = (tick / 4) * 4;
    const V2 y = sim.context().Get(zoh.y());
    EXPECT_EQ(y, src.ValueAt(sample_tick * h)) << "tick " << tick;
    EXPECT_EQ(sim.context().Get(src.y()), src.ValueAt(tick * h));
    if (!(y == last)) ++changes;
    last = y;
  }
  EXPECT_EQ(changes, 2000 / 4 + 1);  // the output changes only at the hold's sample times
}

TEST(ZeroOrderHold, HasFeedthroughAndItsPeriod) {
  ZeroOrderHold<1> z("zoh", 0.002);
  EXPECT_EQ(z.output_info(0).feedthrough, std::vector<int>{0});
  EXPECT_EQ(z.period(), 0.002);
  EXPECT_FALSE(z.has_update());
}

TEST(ZeroOrderHold, RejectsBadPeriod) {
  for (double p : {0.0, -0.002, std::nan("")}) {
    test::ExpectInputError([&] { ZeroOrderHold<1>("zoh", p); },
                           {"ZeroOrderHold<1> 'zoh'", "'period'"});
  }
}

}  // namespace
}  // namespace braver
