#include "systems/framework/diagram_spec.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "systems/framework/diagram_builder.h"
#include "systems/framework/graphviz.h"
#include "systems/framework/log_sink.h"
#include "systems/framework/register_framework_blocks.h"
#include "systems/framework/simulator.h"
#include "tests/framework/test_blocks.h"

namespace braver {
namespace {

using ::testing::HasSubstr;

BlockRegistry TestRegistry() {
  BlockRegistry r;
  RegisterFrameworkBlocks(r);
  r.Register("Clock", "y = t", [](const std::string& n, const Params& p) {
    return std::make_unique<test::Clock>(n, p.GetDouble("period", 0.0));
  });
  r.Register("Scale", "y = k u", [](const std::string& n, const Params& p) {
    return std::make_unique<test::Scale>(n, p.GetDouble("k"));
  });
  return r;
}

std::string ErrorOf(const std::string& text) {
  try {
    BuildDiagramFromSpecText(text, "t.yaml", TestRegistry());
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

const char* kSpec = R"(name: top
base_step: 0.001
systems:
  - {name: clock, type: Clock}
  - name: sub
    diagram:
      systems:
        - {name: a, type: Scale, k: 2}
        - {name: b, type: Scale, k: 3}
      connections:
        - a.y -> b.u
      exports:
        inputs: {u: a.u}
        outputs: {y: b.y}
connections:
  - clock.y -> sub.u
exports:
  outputs: {out: sub.y}
)";

TEST(DiagramSpec, BuildsTheSameDiagramAsTheBuilder) {
  auto from_spec = BuildDiagramFromSpecText(kSpec, "t.yaml", TestRegistry());
  DiagramBuilder inner("sub");
  auto& a = inner.Add<test::Scale>("a", 2.0);
  auto& bb = inner.Add<test::Scale>("b", 3.0);
  inner.Connect(a.y, bb.u);
  inner.ExportInput(a.u, "u");
  inner.ExportOutput(bb.y, "y");
  DiagramBuilder b("top");
  b.SetBaseStep(0.001);
  auto& clock = b.Add<test::Clock>("clock");
  auto& sub = b.Add(inner.Build());
  b.Connect(clock.y, sub.GetInput<double>("u"));
  b.ExportOutput(sub.GetOutput<double>("y"), "out");
  auto from_code = b.Build();
  EXPECT_EQ(ToDot(*from_spec), ToDot(*from_code));
  Simulator s1(*from_spec), s2(*from_code);
  s1.AdvanceTo(0.5);
  s2.AdvanceTo(0.5);
  const double y1 = s1.context().Get(from_spec->GetOutput<double>("out"));
  EXPECT_EQ(y1, s2.context().Get(from_code->GetOutput<double>("out")));
  EXPECT_NEAR(y1, 3.0, 1e-12);
}

TEST(DiagramSpec, ErrorsNameTheLineAndTheBlockOrPort) {
  EXPECT_THAT(ErrorOf("name: x\nsystems:\n  - {name: c, type: Clok}\n"),
              HasSubstr("t.yaml:3, block 'c' (Clok): unknown block type 'Clok'; known types: Clock, LogSink, Scale"));
  EXPECT_THAT(ErrorOf("name: x\nsystems:\n  - {name: s, type: Scale}\n"),
              HasSubstr("t.yaml:3, block 's' (Scale): parameter 'k' is required"));
  EXPECT_THAT(ErrorOf("name: x\nsystems:\n  - {name: s, type: Scale, k: 1, kk: 2}\n"),
              HasSubstr("unknown parameter 'kk'; this block takes: k"));
  EXPECT_THAT(ErrorOf("name: x\nsystems:\n  - {name: c, type: Clock}\n  - {name: s, type: Scale, k: 1}\nconnections:\n  - c.y -> s.v\n"),
              HasSubstr("t.yaml:6: system 's' (braver::test::Scale) has no input named 'v'; its inputs are: u"));
  EXPECT_THAT(ErrorOf("name: x\nsystems:\n  - {name: c, type: Clock}\nconnections:\n  - c.y to s.u\n"),
              HasSubstr("t.yaml:5: a connection is written 'system.output -> system.input'"));
  EXPECT_THAT(ErrorOf("name: x\nsystems: [\n"), HasSubstr("t.yaml:"));
  EXPECT_THAT(ErrorOf("name: x\nsystem: []\n"), HasSubstr("unknown key 'system'"));
  EXPECT_THAT(ErrorOf("name: x\nsystems:\n  - {name: s, type: Scale, k: 1}\n"), HasSubstr("input 's.u' (double)"));
}

TEST(DiagramSpec, MissingFileIsAClearError) {
  try {
    BuildDiagramFromSpecFile("/nonexistent/spec.yaml", TestRegistry());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("cannot read diagram spec '/nonexistent/spec.yaml'"));
  }
}

TEST(DiagramSpec, LogSinkFromSpec) {
  auto d = BuildDiagramFromSpecText(
      "name: x\nsystems:\n  - {name: c, type: Clock}\n  - {name: log, type: LogSink, period: 0.1, max_duration: 1,"
      " channels: [{name: clk, scalar: true, units: s}]}\nconnections:\n  - c.y -> log.clk\n",
      "t.yaml", TestRegistry());
  Simulator sim(*d);
  sim.AdvanceTo(1.0);
  const auto& log = static_cast<const LogSink&>(*d->FindChild("log"));
  EXPECT_EQ(log.num_rows(sim.context().Of(log)), 10);
  EXPECT_EQ(log.units()[1], "s");
}

// A LogSink channel's keys are typed like a block's parameters: a wrong value names the channel
// and the key (fuzz_diagram_spec found `size: <bytes>` escaping as yaml-cpp's "bad conversion").
TEST(DiagramSpec, LogSinkChannelErrorsNameTheChannelAndKey) {
  const auto spec = [](const std::string& channel) {
    return "name: x\nsystems:\n  - {name: log, type: LogSink, period: 0.1, channels: [" + channel + "]}\n";
  };
  EXPECT_THAT(ErrorOf(spec("{name: clk, size: \"\\xCA\\xCA1\"}")),
              HasSubstr("channel 'clk': parameter 'size' must be a number"));
  EXPECT_THAT(ErrorOf(spec("{name: clk, size: 2.5}")), HasSubstr("channel 'clk': parameter 'size' must be an integer"));
  EXPECT_THAT(ErrorOf(spec("{name: clk, size: -3}")), HasSubstr("channel 'clk': parameter 'size' must be >= 1, got -3"));
  EXPECT_THAT(ErrorOf(spec("{name: clk, size: 5}")), HasSubstr("channel 'clk' has size 5; supported sizes: 1, 2, 3, 4, 6, 9, 12"));
  EXPECT_THAT(ErrorOf(spec("{name: clk, scalar: [1]}")), HasSubstr("channel 'clk': parameter 'scalar' must be true or false"));
  EXPECT_THAT(ErrorOf(spec("{name: clk, columns: a}")), HasSubstr("channel 'clk': parameter 'columns' must be a list"));
  EXPECT_THAT(ErrorOf(spec("{name: clk, units: {a: 1}}")), HasSubstr("channel 'clk': parameter 'units' must be a unit or a list"));
  EXPECT_THAT(ErrorOf(spec("{name: clk, sise: 2}")), HasSubstr("channel 'clk': unknown parameter 'sise'"));
}

}  // namespace
}  // namespace braver
