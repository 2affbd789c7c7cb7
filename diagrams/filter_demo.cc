#include "diagrams/filter_demo.h"

#include "systems/framework/diagram_builder.h"
#include "systems/primitives/gaussian_noise.h"
#include "systems/primitives/low_pass_filter.h"
#include "systems/primitives/moving_average.h"
#include "systems/primitives/sine_source.h"

namespace braver {

FilterDemo BuildFilterDemo(const FilterDemoOptions& o) {
  using V1 = Eigen::Matrix<double, 1, 1>;
  constexpr double kRate = 2e-3;  // s, the 500 Hz of the paper's estimators
  DiagramBuilder b("filter_demo");
  b.SetBaseStep(0.5e-3);
  auto& source = b.Add<SineSource<1>>("source", V1(o.amplitude), V1(o.frequency_hz), V1(0.0), V1(0.0), kRate);
  auto& noise = b.Add<GaussianNoise<1>>("noise", o.noise_stddev, o.seed, kRate);
  auto& lpf = b.Add<LowPassFilter<1>>("lowpass", o.cutoff_hz, kRate);
  auto& maf = b.Add<MovingAverage<1>>("moving_average", o.window, kRate);
  auto& log = b.Add<LogSink>("log", kRate, o.duration_s);
  b.Connect(source.GetOutput<V1>("y"), noise.GetInput<V1>("u"));
  b.Connect(noise.GetOutput<V1>("y"), lpf.GetInput<V1>("u"));
  b.Connect(lpf.GetOutput<V1>("y"), maf.GetInput<V1>("u"));
  b.Connect(source.GetOutput<V1>("y"), log.AddChannel<V1>("clean", {"clean"}));
  b.Connect(noise.GetOutput<V1>("y"), log.AddChannel<V1>("noisy", {"noisy"}));
  b.Connect(lpf.GetOutput<V1>("y"), log.AddChannel<V1>("lowpass", {"lowpass"}));
  b.Connect(maf.GetOutput<V1>("y"), log.AddChannel<V1>("moving_average", {"moving_average"}));
  FilterDemo demo;
  demo.log = &log;
  demo.diagram = b.Build();
  return demo;
}

}  // namespace braver
