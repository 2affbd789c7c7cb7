#include "diagrams/filter_demo.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "diagrams/block_library.h"
#include "systems/framework/diagram_spec.h"
#include "systems/framework/graphviz.h"
#include "systems/framework/simulator.h"
#include "systems/framework/data_path.h"

namespace braver {
namespace {

std::string ReadFile(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

std::string RunToCsv(const Diagram& d, const LogSink& log, double t, const std::string& name) {
  Simulator sim(d);
  sim.AdvanceTo(t);
  const std::string path = ::testing::TempDir() + "/" + name;
  log.WriteCsv(sim.context().Of(log), path);
  return ReadFile(path);
}

TEST(FilterDemo, SpecFileBuildsTheSameDiagramAsTheCppBuilder) {
  FilterDemo code = BuildFilterDemo();
  auto spec = BuildDiagramFromSpecFile(DataPath("diagrams/specs/filter_demo.yaml"),
                                       MakeBlockLibrary());
  EXPECT_EQ(ToDot(*spec), ToDot(*code.diagram));
  const auto& spec_log = static_cast<const LogSink&>(*spec->FindChild("log"));
  const std::string a = RunToCsv(*code.diagram, *code.log, 5.0, "code.csv");
  const std::string b = RunToCsv(*spec, spec_log, 5.0, "spec.csv");
  EXPECT_GT(a.size(), 10000u);
  EXPECT_EQ(a, b);  // same outputs, byte for byte
}

TEST(FilterDemo, SameSeedGivesByteIdenticalLogsAndAnotherSeedDoesNot) {
  FilterDemoOptions o;
  o.seed = 3;
  FilterDemo d1 = BuildFilterDemo(o), d2 = BuildFilterDemo(o);
  o.seed = 4;
  FilterDemo d3 = BuildFilterDemo(o);
  const std::string a = RunToCsv(*d1.diagram, *d1.log, 5.0, "s3a.csv");
  const std::string b = RunToCsv(*d2.diagram, *d2.log, 5.0, "s3b.csv");
  const std::string c = RunToCsv(*d3.diagram, *d3.log, 5.0, "s4.csv");
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  // The same diagram run twice from fresh contexts repeats too.
  EXPECT_EQ(RunToCsv(*d1.diagram, *d1.log, 5.0, "s3c.csv"), a);
}

TEST(FilterDemo, FiltersReduceTheNoise) {
  FilterDemo d = BuildFilterDemo();
  Simulator sim(*d.diagram);
  sim.AdvanceTo(10.0);
  const Context& c = sim.context().Of(*d.log);
  const auto clean = d.log->Series(c, "clean"), noisy = d.log->Series(c, "noisy"),
             maf = d.log->Series(c, "moving_average");
  double e_noisy = 0, e_maf = 0;
  for (size_t k = 500; k < clean.size(); ++k) {
    e_noisy += (noisy[k] - clean[k]) * (noisy[k] - clean[k]);
    e_maf += (maf[k] - clean[k]) * (maf[k] - clean[k]);
  }
  // Noise energy 0.2^2 per sample; what remains after the filters is mostly their phase lag
  // (about 57 ms at 0.5 Hz: 32 ms low-pass + 25 ms half window), about 40 % of the noise here.
  EXPECT_LT(e_maf, 0.5 * e_noisy);
}

}  // namespace
}  // namespace braver
