// Ticking a diagram made of every primitive block allocates nothing on the heap: malloc and its
// relatives (so operator new and Eigen too) are counted around AdvanceTo (tests/allocation_counter.h).
#include <gtest/gtest.h>

#include "tests/allocation_counter.h"

#include <cstdlib>
#include <new>

#include "systems/framework/diagram_builder.h"
#include "systems/framework/simulator.h"
#include "systems/primitives/adder.h"
#include "systems/primitives/constant.h"
#include "systems/primitives/demux.h"
#include "systems/primitives/gain.h"
#include "systems/primitives/gaussian_noise.h"
#include "systems/primitives/low_pass_filter.h"
#include "systems/primitives/moving_average.h"
#include "systems/primitives/mux.h"
#include "systems/primitives/pulse_source.h"
#include "systems/primitives/saturation.h"
#include "systems/primitives/sine_source.h"
#include "systems/primitives/square_source.h"
#include "systems/primitives/step_source.h"
#include "systems/primitives/unit_delay.h"
#include "systems/primitives/zero_order_hold.h"


namespace braver {
namespace {

using V3 = Eigen::Vector3d;

TEST(Primitives, TicksAllocateNothing) {
  test::ExpectCounterSeesEveryAllocator();  // the counter sees malloc & co., new and Eigen
  DiagramBuilder b;
  auto& sine = b.Add<SineSource<3>>("sine", V3(1, 2, 3), V3(2.5, 2.5, 2.5));
  auto& step = b.Add<StepSource<3>>("step", V3::Ones(), 0.1);
  auto& pulse = b.Add<PulseSource<3>>("pulse", V3::Ones(), 0.2, 0.1);
  auto& square = b.Add<SquareSource<3>>("square", V3::Ones(), 3.0);
  auto& bias = b.Add<Constant<3>>("bias", V3(0.1, 0.2, 0.3));
  auto& sum = b.Add<Adder<3>>("sum", 5, std::vector<double>{1, 1, -1, 1, 1});
  auto& noise = b.Add<GaussianNoise<3>>("noise", 0.1, 1);
  auto& zoh = b.Add<ZeroOrderHold<3>>("zoh", 0.002);
  auto& lpf = b.Add<LowPassFilter<3>>("lpf", 50.0, 0.002);
  auto& maf = b.Add<MovingAverage<3>>("maf", 200, 0.002);
  auto& gain = b.Add<Gain<3>>("gain", V3(1, -1, 2));
  auto& sat = b.Add<Saturation<3>>("sat", -1.0, 1.0);
  auto& delay = b.Add<UnitDelay<3>>("delay", 0.002);
  auto& split = b.Add<Demux<3>>("split");
  auto& mux = b.Add<Mux<3>>("mux");
  b.Connect(sine.y(), sum.u(0));
  b.Connect(step.y(), sum.u(1));
  b.Connect(pulse.y(), sum.u(2));
  b.Connect(square.y(), sum.u(3));
  b.Connect(bias.y(), sum.u(4));
  b.Connect(sum.y(), noise.u());
  b.Connect(noise.y(), zoh.u());
  b.Connect(zoh.y(), lpf.u());
  b.Connect(lpf.y(), maf.u());
  b.Connect(maf.y(), gain.u());
  b.Connect(gain.y(), sat.u());
  b.Connect(sat.y(), delay.u());
  b.Connect(delay.y(), split.u());
  b.Connect(split.y(0), mux.u(1));
  b.Connect(split.y(1), mux.u(2));
  b.Connect(split.y(2), mux.u(0));
  auto diagram = b.Build();
  Simulator sim(*diagram);
  sim.Initialize();
  sim.AdvanceTo(0.01);
  const long before = test::AllocationCount();
  EXPECT_GT(before, 0);  // the counter sees the allocations of Build and the Context
  sim.AdvanceTo(5.0);    // 10^4 ticks, past every edge of the sources and many wraps of the ring
  EXPECT_EQ(test::AllocationCount() - before, 0);
  EXPECT_TRUE(sim.context().Get(mux.y()).allFinite());
}

}  // namespace
}  // namespace braver
