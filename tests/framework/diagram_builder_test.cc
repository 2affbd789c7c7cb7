#include "systems/framework/diagram_builder.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "systems/framework/diagram_context.h"
#include "systems/framework/simulator.h"
#include "tests/framework/test_blocks.h"

namespace braver {
namespace {

using ::testing::HasSubstr;

std::string BuildError(DiagramBuilder& b) {
  try {
    b.Build();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(DiagramBuilder, UnconnectedInputWithoutDefaultIsNamed) {
  DiagramBuilder b("top");
  b.Add<test::Scale>("gain", 2.0);
  EXPECT_THAT(BuildError(b), HasSubstr("input 'gain.u' (double)"));
  EXPECT_THAT(BuildError(b), HasSubstr("not connected and has no default"));
}

TEST(DiagramBuilder, UnconnectedInputWithDefaultIsFine) {
  DiagramBuilder b("top");
  auto& g = b.Add<test::Scale>("gain", 2.0, 1.5);
  auto d = b.Build();
  Simulator sim(*d);
  sim.Initialize();
  EXPECT_DOUBLE_EQ(sim.context().Get(g.y), 3.0);
}

TEST(DiagramBuilder, DuplicateNames) {
  DiagramBuilder b("top");
  b.Add<test::Clock>("clock");
  b.Add<test::Clock>("clock");
  EXPECT_THAT(BuildError(b), HasSubstr("two systems are named 'clock' in diagram 'top'"));
}

TEST(DiagramBuilder, InputConnectedTwice) {
  DiagramBuilder b("top");
  auto& c1 = b.Add<test::Clock>("c1");
  auto& c2 = b.Add<test::Clock>("c2");
  auto& g = b.Add<test::Scale>("gain", 1.0);
  b.Connect(c1.y, g.u);
  b.Connect(c2.y, g.u);
  const std::string e = BuildError(b);
  EXPECT_THAT(e, HasSubstr("input 'gain.u' (double) is connected twice"));
  EXPECT_THAT(e, HasSubstr("'c1.y'"));
  EXPECT_THAT(e, HasSubstr("'c2.y'"));
}

TEST(DiagramBuilder, TypeMismatchByNameNamesBothPortsAndTypes) {
  DiagramBuilder b("top");
  b.Add<test::Clock>("clock");
  b.Add<test::Pass<Eigen::Vector3d>>("p3");
  b.Connect("clock.y", "p3.u", "spec.yaml:7");
  const std::string e = BuildError(b);
  EXPECT_THAT(e, HasSubstr("spec.yaml:7: type mismatch: output 'clock.y' (double) cannot feed input 'p3.u' (Vector<3>)"));
}

TEST(DiagramBuilder, UnknownSystemOrPortByName) {
  DiagramBuilder b("top");
  b.Add<test::Clock>("clock");
  b.Add<test::Scale>("gain", 1.0);
  b.Connect("clock.z", "gain.u");
  b.Connect("clok.y", "gain.u");
  const std::string e = BuildError(b);
  EXPECT_THAT(e, HasSubstr("system 'clock' (braver::test::Clock) has no output named 'z'; its outputs are: y"));
  EXPECT_THAT(e, HasSubstr("no system named 'clok' in diagram 'top'; its systems are: clock, gain"));
}

TEST(DiagramBuilder, AlgebraicLoopIsReportedAsAPath) {
  DiagramBuilder b("top");
  auto& a = b.Add<test::Scale>("a", 1.0);
  auto& g = b.Add<test::Scale>("b", 1.0);
  b.Connect(a.y, g.u);
  b.Connect(g.y, a.u);
  const std::string e = BuildError(b);
  EXPECT_THAT(e, HasSubstr("algebraic loop in diagram 'top': "));
  EXPECT_THAT(e, HasSubstr("a.y -> b.u -> b.y -> a.u -> a.y"));
}

TEST(DiagramBuilder, StateBreaksLoop) {
  DiagramBuilder b("top");
  auto& a = b.Add<test::Scale>("a", 1.0);
  auto& acc = b.Add<test::Accumulate>("acc");
  b.Connect(a.y, acc.u);
  b.Connect(acc.y, a.u);
  EXPECT_NO_THROW(b.Build());
}

TEST(DiagramBuilder, LoopThroughNestedDiagramNamesInnerPorts) {
  DiagramBuilder inner("inner");
  auto& p = inner.Add<test::Scale>("p", 1.0);
  inner.ExportInput(p.u, "u");
  inner.ExportOutput(p.y, "y");
  DiagramBuilder b("top");
  auto& d = b.Add(inner.Build());
  auto& q = b.Add<test::Scale>("q", 1.0);
  b.Connect(d.GetOutput<double>("y"), q.u);
  b.Connect(q.y, d.GetInput<double>("u"));
  EXPECT_THAT(BuildError(b), HasSubstr("inner/p.y -> q.u -> q.y -> inner/p.u -> inner/p.y"));
}

TEST(DiagramBuilder, PeriodNotMultipleOfBaseStep) {
  DiagramBuilder b("top");
  b.SetBaseStep(0.5e-3);
  b.Add<test::Clock>("slow", 0.0013);
  const std::string e = BuildError(b);
  EXPECT_THAT(e, HasSubstr("system 'slow' has period 0.001300 s, which is not an integer multiple of the base step 0.000500 s"));
}

TEST(DiagramBuilder, ListsEveryProblem) {
  DiagramBuilder b("top");
  b.Add<test::Scale>("g1", 1.0);
  b.Add<test::Scale>("g2", 1.0);
  const std::string e = BuildError(b);
  EXPECT_THAT(e, HasSubstr("2 problems"));
  EXPECT_THAT(e, HasSubstr("'g1.u'"));
  EXPECT_THAT(e, HasSubstr("'g2.u'"));
}

TEST(DiagramBuilder, NestedDiagramWithExportedPortsRuns) {
  DiagramBuilder inner("inner");
  auto& s1 = inner.Add<test::Scale>("s1", 2.0);
  auto& s2 = inner.Add<test::Scale>("s2", 3.0);
  inner.Connect(s1.y, s2.u);
  inner.ExportInput(s1.u, "u");
  inner.ExportOutput(s2.y, "y");
  DiagramBuilder b("top");
  auto& clock = b.Add<test::Clock>("clock");
  auto& sub = b.Add(inner.Build());
  b.Connect(clock.y, sub.GetInput<double>("u"));
  b.ExportOutput(sub.GetOutput<double>("y"), "out");
  auto d = b.Build();
  EXPECT_EQ(d->schedule().leaves.size(), 3u);
  EXPECT_EQ(d->schedule().leaves[1].path, "inner/s1");
  Simulator sim(*d);
  sim.AdvanceTo(0.01);
  EXPECT_NEAR(sim.context().Get(d->GetOutput<double>("out")), 6.0 * 0.01, 1e-15);
  EXPECT_NEAR(sim.context().Get(sub.GetOutput<double>("y")), 6.0 * 0.01, 1e-15);
}

TEST(DiagramBuilder, UnfedDiagramInputCannotRun) {
  DiagramBuilder inner("inner");
  auto& s1 = inner.Add<test::Scale>("s1", 2.0);
  inner.ExportInput(s1.u, "u");
  auto d = inner.Build();
  Simulator sim(*d);
  EXPECT_THROW(sim.Initialize(), InputError);
}

TEST(DiagramBuilder, ExportedInputConnectedInsideIsConnectedTwice) {
  DiagramBuilder b("top");
  auto& c = b.Add<test::Clock>("c");
  auto& s = b.Add<test::Scale>("s", 1.0);
  b.Connect(c.y, s.u);
  b.ExportInput(s.u, "u");
  EXPECT_THAT(BuildError(b), HasSubstr("input 's.u' (double) is connected twice"));
}

}  // namespace
}  // namespace braver
