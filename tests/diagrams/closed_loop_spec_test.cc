// The closed loop wired once in C++ (diagrams/walk_loop.cc) and once as a text spec
// (diagrams/specs/closed_loop.yaml): the same graph and the same simulation, byte for byte.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "diagrams/block_library.h"
#include "diagrams/walk_loop.h"
#include "systems/framework/diagram_spec.h"
#include "systems/framework/graphviz.h"
#include "systems/framework/simulator.h"
#include "tests/diagrams/spec_run.h"
#include "systems/framework/data_path.h"

namespace braver {
namespace {

TEST(ClosedLoopSpec, SameGraphAndSameRunAsTheCppWiring) {
  WalkOptions o;  // defaults: 0.05 m/s, no disturbance, 30 s log
  o.sensors = false;  // the spec is the bare loop of Fig. 2 (true state, no estimators)
  WalkLoop code = BuildWalkLoop(o);
  auto spec = BuildDiagramFromSpecFile(DataPath("diagrams/specs/closed_loop.yaml"), MakeBlockLibrary());
  EXPECT_EQ(ToDot(*spec), ToDot(*code.diagram));
  const auto& spec_log = static_cast<const LogSink&>(*spec->FindChild("log"));
  const std::string a = test::SimulatedCsv(*code.diagram, *code.log, 3.0, "cl_code.csv");
  const std::string b = test::SimulatedCsv(*spec, spec_log, 3.0, "cl_spec.csv");
  EXPECT_GT(a.size(), 100000u);
  EXPECT_EQ(a, b);
}

}  // namespace
}  // namespace braver
