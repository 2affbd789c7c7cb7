#include "systems/primitives/register_primitive_blocks.h"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <map>

#include "systems/framework/diagram_spec.h"
#include "systems/framework/simulator.h"
#include "systems/primitives/gaussian_noise.h"
#include "systems/primitives/low_pass_filter.h"
#include "tests/block_test_util.h"

namespace braver {
namespace {

using test::ExpectInputError;

// The smallest parameter set of each type (without size).
const std::map<std::string, std::string> kMinimal = {
    {"LowPassFilter", "{period: 0.002, cutoff_hz: 5}"},
    {"MovingAverage", "{period: 0.002, window: 10}"},
    {"ZeroOrderHold", "{period: 0.002}"},
    {"UnitDelay", "{}"},
    {"Gain", "{k: 2}"},
    {"Saturation", "{lower: -1, upper: 1}"},
    {"Constant", "{value: 3}"},
    {"Adder", "{}"},
    {"SineSource", "{amplitude: 1, frequency_hz: 2}"},
    {"StepSource", "{amplitude: 1}"},
    {"PulseSource", "{amplitude: 1, duration_s: 0.1}"},
    {"SquareSource", "{amplitude: 1, frequency_hz: 2}"},
    {"GaussianNoise", "{stddev: 0.1, seed: 3}"},
    {"Mux", "{}"},
    {"Demux", "{}"},
};

std::unique_ptr<System> Make(const std::string& type, const std::string& yaml) {
  BlockRegistry r;
  RegisterPrimitiveBlocks(r);
  Params p(YAML::Load(yaml), "spec.yaml:7, block 'b' (" + type + ")");
  return r.Make(type, "b", p);
}

TEST(RegisterPrimitiveBlocks, RegistersEveryTypeUnderItsClassName) {
  BlockRegistry r;
  RegisterPrimitiveBlocks(r);
  EXPECT_EQ(r.entries().size(), kMinimal.size());
  for (const auto& [type, yaml] : kMinimal) EXPECT_TRUE(r.Has(type)) << type;
}

TEST(RegisterPrimitiveBlocks, BuildsEveryTypeAtEverySupportedSize) {
  for (const auto& [type, yaml] : kMinimal) {
    for (int n : kPrimitiveSizes) {
      YAML::Node node = YAML::Load(yaml);
      node["size"] = n;
      std::unique_ptr<System> s = Make(type, YAML::Dump(node));
      ASSERT_NE(s, nullptr);
      EXPECT_EQ(s->name(), "b");
      EXPECT_EQ(s->kind(), type + "<" + std::to_string(n) + ">");
      const std::string vec = "Vector<" + std::to_string(n) + ">";
      if (type == "Mux") {
        EXPECT_EQ(s->num_inputs(), n);
        EXPECT_EQ(s->output_info(0).type_name, vec);
      } else if (type == "Demux") {
        EXPECT_EQ(s->num_outputs(), n);
        EXPECT_EQ(s->input_info(0).type_name, vec);
      } else {
        EXPECT_EQ(s->output_info(s->FindOutput("y")).type_name, vec) << type;
        if (s->num_inputs() > 0) {
          EXPECT_EQ(s->input_info(0).type_name, vec) << type;
        }
      }
    }
  }
  // size defaults to 1
  EXPECT_EQ(Make("Gain", "{k: 2}")->kind(), "Gain<1>");
}

TEST(RegisterPrimitiveBlocks, ParametersReachTheBlock) {
  auto lpf = Make("LowPassFilter", "{size: 3, period: 0.002, cutoff_hz: 5, initial: [1, 2, 3]}");
  EXPECT_EQ(lpf->period(), 0.002);
  EXPECT_DOUBLE_EQ(static_cast<LowPassFilter<3>&>(*lpf).pole(), std::exp(-2 * M_PI * 5 * 0.002));
  auto noise = Make("GaussianNoise",
                    "{size: 2, stddev: [0.1, 0.2], seed: 18446744073709551615, period: 0.004}");
  auto& gn = static_cast<GaussianNoise<2>&>(*noise);
  EXPECT_EQ(gn.seed(), 18446744073709551615ull);
  EXPECT_EQ(gn.stddev(), Eigen::Vector2d(0.1, 0.2));
  EXPECT_EQ(noise->period(), 0.004);
  auto adder = Make("Adder", "{num_inputs: 3, signs: [1, -1, 1]}");
  EXPECT_EQ(adder->InputNames(), "u0, u1, u2");
  EXPECT_EQ(Make("Demux", "{size: 3}")->OutputNames(), "y0, y1, y2");
}

TEST(RegisterPrimitiveBlocks, RejectsUnsupportedSize) {
  for (const char* size : {"4", "0", "-1", "1.5"}) {
    ExpectInputError([&] { Make("Gain", std::string("{k: 1, size: ") + size + "}"); },
                     {"spec.yaml:7", "'size'"});
  }
  ExpectInputError([] { Make("LowPassFilter", "{size: 4, period: 0.002, cutoff_hz: 5}"); },
                   {"spec.yaml:7, block 'b'", "'size'", "1, 2, 3, 6, 12", "got 4"});
}

TEST(RegisterPrimitiveBlocks, RejectsUnknownAndMissingParameters) {
  ExpectInputError([] { Make("LowPassFilter", "{period: 0.002, cutof_hz: 5}"); },
                   {"spec.yaml:7", "'cutoff_hz'", "required"});
  ExpectInputError([] { Make("LowPassFilter", "{period: 0.002, cutoff_hz: 5, gain: 2}"); },
                   {"spec.yaml:7", "unknown parameter 'gain'", "cutoff_hz"});
  ExpectInputError([] { Make("LowPassFilter", "{cutoff_hz: 5}"); }, {"'period'", "required"});
  ExpectInputError([] { Make("MovingAverage", "{window: 5}"); }, {"'period'", "required"});
  ExpectInputError([] { Make("ZeroOrderHold", "{}"); }, {"'period'", "required"});
  ExpectInputError([] { Make("Gain", "{}"); }, {"'k'", "required"});
}

TEST(RegisterPrimitiveBlocks, BlockErrorsCarryTheSpecLocation) {
  ExpectInputError([] { Make("LowPassFilter", "{period: 0.002, cutoff_hz: -5}"); },
                   {"spec.yaml:7, block 'b'", "LowPassFilter<1> 'b'", "'cutoff_hz'", "got -5"});
  ExpectInputError([] { Make("MovingAverage", "{period: 0.002, window: 0}"); },
                   {"spec.yaml:7", "'window'"});
  ExpectInputError([] { Make("MovingAverage", "{period: 0.002, window: 2.5}"); },
                   {"spec.yaml:7", "'window'", "integer"});
  ExpectInputError([] { Make("Saturation", "{lower: 1, upper: 0}"); },
                   {"spec.yaml:7", "'lower'", "'upper'"});
  ExpectInputError([] { Make("Saturation", "{size: 2, lower: [0, 0, 0], upper: 1}"); },
                   {"spec.yaml:7", "'lower'", "list of 2"});
  ExpectInputError([] { Make("GaussianNoise", "{stddev: -1}"); }, {"spec.yaml:7", "'stddev'"});
  ExpectInputError([] { Make("Gain", "{k: 1, period: -0.1}"); }, {"spec.yaml:7", "'period'"});
  ExpectInputError([] { Make("Adder", "{num_inputs: 0}"); }, {"spec.yaml:7", "'num_inputs'"});
  ExpectInputError([] { Make("Adder", "{signs: [1, 2]}"); }, {"spec.yaml:7", "'signs'"});
  ExpectInputError([] { Make("Adder", "{num_inputs: 3, signs: [1, -1]}"); },
                   {"spec.yaml:7", "'signs'"});
  for (const char* seed : {"-1", "1.5", "abc", "18446744073709551616"}) {
    ExpectInputError([&] { Make("GaussianNoise", std::string("{stddev: 1, seed: ") + seed + "}"); },
                     {"spec.yaml:7", "'seed'"});
  }
}

// The framework's text spec with primitive blocks: a noisy sine through the paper's filter chain.
TEST(RegisterPrimitiveBlocks, SpecDiagramRuns) {
  BlockRegistry r;
  RegisterPrimitiveBlocks(r);
  const std::string spec = R"(
name: filter_chain
base_step: 0.0005
systems:
  - {name: src, type: SineSource, size: 3, amplitude: [1, 2, 3], frequency_hz: 2.5, offset: 0.5}
  - {name: noise, type: GaussianNoise, size: 3, stddev: 0.0, seed: 9}
  - {name: lpf, type: LowPassFilter, size: 3, period: 0.002, cutoff_hz: 500}
  - {name: maf, type: MovingAverage, size: 3, period: 0.002, window: 200}
  - {name: split, type: Demux, size: 3}
connections:
  - src.y -> noise.u
  - noise.y -> lpf.u
  - lpf.y -> maf.u
  - maf.y -> split.u
)";
  auto diagram = BuildDiagramFromSpecText(spec, "filter_chain.yaml", r);
  Simulator sim(*diagram);
  sim.AdvanceTo(2.0);
  const int maf = diagram->FindLeaf("maf");
  ASSERT_GE(maf, 0);
  const auto& y =
      sim.context().Get(diagram->schedule().leaves[maf].system->GetOutput<Eigen::Vector3d>("y"));
  EXPECT_NEAR(y[0], 0.5, 1e-12);  // a window of one 2.5 Hz cycle averages the sine away
  EXPECT_NEAR(y[2], 0.5, 1e-12);
}

}  // namespace
}  // namespace braver
