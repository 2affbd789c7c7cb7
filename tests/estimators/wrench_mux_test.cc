// WrenchMux: w = [f; tau].
#include "systems/estimators/wrench_mux.h"

#include <gtest/gtest.h>

#include "systems/framework/diagram_builder.h"
#include "systems/framework/simulator.h"
#include "tests/estimators/estimator_test_util.h"

namespace braver {
namespace {

using namespace test;

TEST(WrenchMuxTest, JoinsForceAndTorque) {
  DiagramBuilder b("mux");
  auto& f = b.Add<FunctionSource<V3>>("f", [](double) { return V3(1, 2, 3); });
  auto& t = b.Add<FunctionSource<V3>>("t", [](double) { return V3(4, 5, 6); });
  auto& m = b.Add<WrenchMux>("w", kDt);
  b.Connect(f.y(), m.force());
  b.Connect(t.y(), m.torque());
  auto d = b.Build();
  Simulator sim(*d);
  sim.AdvanceTo(kDt);
  V6 expected;
  expected << 1, 2, 3, 4, 5, 6;
  EXPECT_EQ(sim.context().Get(m.wrench()), expected);
  EXPECT_THROW(WrenchMux("bad", -1.0), InputError);
}

}  // namespace
}  // namespace braver
