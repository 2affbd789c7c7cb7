// DiagramCatalog: every named diagram is built on its own, outlives whatever its builder made
// (the catalog keeps only the diagram: the observers' robot-model block pointed into the walk
// loop's destroyed model, and running closed-loop threw std::bad_alloc here in a normal build;
// AddressSanitizer reports any such read in the sanitizer pass), and the complete ones (no
// exported input) simulate.
#include "diagrams/diagram_catalog.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "systems/framework/simulator.h"

namespace braver {
namespace {

TEST(DiagramCatalog, NamesAreUniqueAndFound) {
  std::set<std::string> names;
  for (const auto& e : DiagramCatalog()) {
    EXPECT_TRUE(names.insert(e.name).second) << e.name;
    EXPECT_EQ(FindDiagram(e.name), &e);
    EXPECT_FALSE(e.summary.empty()) << e.name;
  }
  EXPECT_EQ(FindDiagram("no-such-diagram"), nullptr);
  EXPECT_NE(DiagramNames().find("closed-loop"), std::string::npos);
}

// A diagram without inputs runs 0.2 s (100 samples at 500 Hz) from what the catalog returns
// alone; one with inputs (a controller or an estimator for the caller to wire) at least gets
// its context, which builds every block's scratch (the robot models).
TEST(DiagramCatalog, EveryDiagramRunsOnItsOwn) {
  int simulated = 0;
  for (const auto& e : DiagramCatalog()) {
    SCOPED_TRACE(e.name);
    std::unique_ptr<Diagram> d = e.build();
    ASSERT_NE(d, nullptr);
    Simulator sim(*d);
    if (d->num_inputs() > 0) continue;
    sim.Initialize();
    const SimResult r = sim.AdvanceTo(0.2);
    EXPECT_NEAR(r.time, 0.2, 1e-9);
    EXPECT_FALSE(r.stopped) << r.reason;
    ++simulated;
  }
  // demo, filter-demo, plant, drop, closed-loop, observers.
  EXPECT_EQ(simulated, 6);
}

TEST(DiagramCatalog, EveryPlantDiagramRunsOnMujocoToo) {
  int simulated = 0;
  for (const auto& e : DiagramCatalog()) {
    if (!e.build_on) continue;
    SCOPED_TRACE(e.name);
    std::unique_ptr<Diagram> d = e.build_on(PlantEngine::kMujoco);
    Simulator sim(*d);
    sim.Initialize();
    EXPECT_NEAR(sim.AdvanceTo(0.1).time, 0.1, 1e-9);
    ++simulated;
  }
  EXPECT_EQ(simulated, 3);  // plant, drop, closed-loop
}

}  // namespace
}  // namespace braver
