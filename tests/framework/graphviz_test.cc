#include "systems/framework/graphviz.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "systems/framework/diagram_builder.h"
#include "tests/framework/test_blocks.h"

namespace braver {
namespace {

using ::testing::HasSubstr;

std::unique_ptr<Diagram> Nested() {
  DiagramBuilder inner("estimator");
  auto& s1 = inner.Add<test::Scale>("lowpass", 2.0);
  auto& s2 = inner.Add<test::Accumulate>("integrator", 2e-3);
  inner.Connect(s1.y, s2.u);
  inner.ExportInput(s1.u, "u");
  inner.ExportOutput(s2.y, "y");
  DiagramBuilder b("top");
  auto& clock = b.Add<test::Clock>("clock");
  auto& sub = b.Add(inner.Build());
  auto& out = b.Add<test::Scale>("out", 1.0);
  b.Connect(clock.y, sub.GetInput<double>("u"));
  b.Connect(sub.GetOutput<double>("y"), out.u);
  return b.Build();
}

TEST(Graphviz, DotHoldsEveryBlockPortAndCluster) {
  auto d = Nested();
  const std::string dot = ToDot(*d);
  for (const char* s : {"n_clock", "n_estimator_lowpass", "n_estimator_integrator", "n_out", "cluster_estimator",
                        "<b>u</b>", "<b>y</b>", "double [m]", "500 Hz", "braver::test::Accumulate"}) {
    EXPECT_THAT(dot, HasSubstr(s));
  }
  EXPECT_THAT(dot, HasSubstr("n_clock:o0:e -> n_estimator_lowpass:i0:w"));
  EXPECT_THAT(dot, HasSubstr("n_estimator_integrator:o0:e -> n_out:i0:w"));
  const DotStats st = ParseDot(dot);
  EXPECT_EQ(st.nodes, 4);
  EXPECT_EQ(st.edges, 3);
  EXPECT_EQ(st.clusters, 1);
}

TEST(Graphviz, RendersSvgAndPngInProcess) {
  auto d = Nested();
  const std::string svg = RenderDotToString(ToDot(*d), "svg");
  EXPECT_THAT(svg, HasSubstr("<svg"));
  EXPECT_THAT(svg, HasSubstr("integrator"));
  const std::string png = RenderDotToString(ToDot(*d), "png");
  ASSERT_GT(png.size(), 8u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
}

TEST(Graphviz, BadPathOrFormatIsAClearError) {
  auto d = Nested();
  EXPECT_THROW(WriteGraph(*d, "/nonexistent/dir/g.svg"), InputError);
  EXPECT_THROW(WriteGraph(*d, "/tmp/g.xyz"), InputError);
  EXPECT_THROW(ParseDot("digraph { a -> "), InputError);
}

}  // namespace
}  // namespace braver
