// The paper's wirings as text specs (diagrams/specs/walk*.yaml, each extending walk.yaml by its
// differences): each builds from registered blocks only and gives the log of the `run walk`
// options it stands for, byte for byte (BuildWalkLoop, diagrams/walk_loop.cc, the same run).
#include <gtest/gtest.h>

#include <fstream>
#include <functional>
#include <sstream>

#include "diagrams/block_library.h"
#include "diagrams/walk_loop.h"
#include "systems/framework/data_path.h"
#include "systems/framework/diagram_spec.h"
#include "systems/framework/input_error.h"
#include "systems/framework/simulator.h"
#include "tests/diagrams/spec_run.h"
#include "tests/test_time.h"

namespace braver {
namespace {

struct Wiring {
  const char* spec;
  std::function<void(WalkOptions*)> flags;  // what the spec stands for, on run walk's defaults
};

class WalkSpecs : public ::testing::TestWithParam<Wiring> {};

TEST_P(WalkSpecs, SameLogAsTheRunWalkFlags) {
  WalkOptions o;  // run walk's defaults: 0.05 m/s, proposed, compensation off, truth, 30 s log
  GetParam().flags(&o);
  WalkLoop code = BuildWalkLoop(o);
  auto spec = BuildDiagramFromSpecFile(DataPath(std::string("diagrams/specs/") + GetParam().spec), MakeBlockLibrary());
  const auto& spec_log = static_cast<const LogSink&>(*spec->FindChild("log"));
  ASSERT_EQ(spec_log.columns(), code.log->columns());
  // 2 s: the start-up (double support, the first steps) and every estimator past its start.
  const double t = test::TestDuration(2.0, 1.0);
  const std::string a = test::SimulatedCsv(*code.diagram, *code.log, t, std::string("code_") + GetParam().spec + ".csv");
  const std::string b = test::SimulatedCsv(*spec, spec_log, t, std::string("spec_") + GetParam().spec + ".csv");
  EXPECT_GT(a.size(), 50000u);
  EXPECT_EQ(a, b);
}

// A mistake in a spec that extends another is an error naming the block, the parameter and the
// chain of specs its line may be in.
TEST(WalkSpecErrors, NameTheBlockAndTheSpecsExtended) {
  const std::string path = ::testing::TempDir() + "/walk_typo.yaml";
  std::ofstream(path) << "extends: " << DataPath("diagrams/specs/walk_compensated.yaml") << "\nset: {proposed: {moving_averag: false}}\n";
  try {
    BuildDiagramFromSpecFile(path, MakeBlockLibrary());
    FAIL() << "a misspelt parameter was accepted";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path + " (extends "), std::string::npos) << what;
    EXPECT_NE(what.find("walk.yaml, "), std::string::npos) << what;
    EXPECT_NE(what.find("block 'proposed' (ProposedObserver): unknown parameter 'moving_averag'"), std::string::npos) << what;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Paper, WalkSpecs,
    ::testing::Values(Wiring{"walk.yaml", [](WalkOptions*) {}},
                      Wiring{"walk_compensated.yaml", [](WalkOptions* o) { o->compensation = true; }},
                      Wiring{"walk_maf_off.yaml", [](WalkOptions* o) { o->compensation = true, o->moving_average = false; }},
                      Wiring{"walk_gm10.yaml", [](WalkOptions* o) { o->estimator = "gm:10"; }},
                      Wiring{"walk_gm10_compensated.yaml", [](WalkOptions* o) { o->estimator = "gm:10", o->compensation = true; }},
                      Wiring{"walk_lowlag_compensated.yaml", [](WalkOptions* o) { o->estimator = "lowlag", o->compensation = true; }},
                      Wiring{"walk_estimated_state.yaml", [](WalkOptions* o) { o->estimated_state = true; }}),
    [](const ::testing::TestParamInfo<Wiring>& info) {
      std::string n = info.param.spec;
      n = n.substr(0, n.find('.'));
      for (char& c : n)
        if (c == '_') c = 'X';
      return n;
    });

}  // namespace
}  // namespace braver
