#include "systems/primitives/register_primitive_blocks.h"

#include <charconv>
#include <cstdint>
#include <type_traits>
#include <vector>

#include "systems/framework/input_error.h"
#include "systems/primitives/adder.h"
#include "systems/primitives/constant.h"
#include "systems/primitives/demux.h"
#include "systems/primitives/gain.h"
#include "systems/primitives/gaussian_noise.h"
#include "systems/primitives/low_pass_filter.h"
#include "systems/primitives/moving_average.h"
#include "systems/primitives/mux.h"
#include "systems/primitives/pulse_source.h"
#include "systems/primitives/saturation.h"
#include "systems/primitives/sine_source.h"
#include "systems/primitives/square_source.h"
#include "systems/primitives/step_source.h"
#include "systems/primitives/unit_delay.h"
#include "systems/primitives/zero_order_hold.h"

namespace braver {
namespace {

using Made = std::unique_ptr<System>;

// Calls make(std::integral_constant<int, N>) for the N named by the `size` parameter.
template <class F>
Made WithSize(const Params& p, F make) {
  const int n = p.GetInt("size", 1);
  switch (n) {
    case 1:
      return make(std::integral_constant<int, 1>{});
    case 2:
      return make(std::integral_constant<int, 2>{});
    case 3:
      return make(std::integral_constant<int, 3>{});
    case 6:
      return make(std::integral_constant<int, 6>{});
    case 12:
      return make(std::integral_constant<int, 12>{});
  }
  std::string sizes;
  for (int s : kPrimitiveSizes) sizes += (sizes.empty() ? "" : ", ") + std::to_string(s);
  p.Fail("size", "must be one of the supported sizes " + sizes + ", got " + std::to_string(n));
}

// Constructs B; a parameter error from its constructor gets the spec location in front.
// (The arguments are read from `p` before the call, so Params errors are not wrapped twice.)
template <class B, class... A>
Made Construct(const Params& p, A&&... args) {
  try {
    return std::make_unique<B>(std::forward<A>(args)...);
  } catch (const InputError& e) {
    throw InputError(p.where() + ": " + e.what());
  }
}

template <int N>
Eigen::Matrix<double, N, 1> VectorParam(const Params& p, const std::string& key) {
  return p.GetVector(key, N);
}
template <int N>
Eigen::Matrix<double, N, 1> VectorParam(const Params& p, const std::string& key, double fallback) {
  return p.GetVector(key, N, fallback);
}

double Period(const Params& p) { return p.GetDouble("period", 0.0); }

std::uint64_t Seed(const Params& p) {
  if (!p.Has("seed")) return 0;
  const std::string s = p.GetString("seed");
  std::uint64_t v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size()) {
    p.Fail("seed", "must be an integer in [0, 2^64), got '" + s + "'");
  }
  return v;
}

// Registers `type` whose factory is make(name, params, integral_constant<int, N>).
template <class F>
void Add(BlockRegistry& r, const std::string& type, const std::string& summary, F make) {
  r.Register(type, summary, [make](const std::string& name, const Params& p) {
    return WithSize(p, [&](auto n) { return make(name, p, n); });
  });
}

}  // namespace

void RegisterPrimitiveBlocks(BlockRegistry& r) {
  Add(r, "LowPassFilter",
      "first-order low-pass y = g y_prev + (1-g) u, g = exp(-2 pi cutoff_hz period) (eq. 4)",
      [](const std::string& name, const Params& p, auto n) {
        constexpr int N = decltype(n)::value;
        const double cutoff = p.GetDouble("cutoff_hz"), period = p.GetDouble("period");
        return Construct<LowPassFilter<N>>(p, name, cutoff, period,
                                           VectorParam<N>(p, "initial", 0.0));
      });
  Add(r, "MovingAverage",
      "mean of the last `window` samples (eq. 18); enabled: false passes u through",
      [](const std::string& name, const Params& p, auto n) {
        constexpr int N = decltype(n)::value;
        const int window = p.GetInt("window");
        const double period = p.GetDouble("period");
        return Construct<MovingAverage<N>>(p, name, window, period, p.GetBool("enabled", true));
      });
  Add(r, "ZeroOrderHold", "samples u every `period` s and holds it",
      [](const std::string& name, const Params& p, auto n) {
        return Construct<ZeroOrderHold<decltype(n)::value>>(p, name, p.GetDouble("period"));
      });
  Add(r, "UnitDelay", "y = u of the previous sample (no feedthrough: breaks loops)",
      [](const std::string& name, const Params& p, auto n) {
        constexpr int N = decltype(n)::value;
        const double period = Period(p);
        return Construct<UnitDelay<N>>(p, name, period, VectorParam<N>(p, "initial", 0.0));
      });
  Add(r, "Gain", "y = k u (k scalar or per component)",
      [](const std::string& name, const Params& p, auto n) {
        constexpr int N = decltype(n)::value;
        const auto k = VectorParam<N>(p, "k");
        return Construct<Gain<N>>(p, name, k, Period(p));
      });
  Add(r, "Saturation", "y = min(max(u, lower), upper) per component",
      [](const std::string& name, const Params& p, auto n) {
        constexpr int N = decltype(n)::value;
        const auto lower = VectorParam<N>(p, "lower"), upper = VectorParam<N>(p, "upper");
        return Construct<Saturation<N>>(p, name, lower, upper, Period(p));
      });
  Add(r, "Constant", "y = value", [](const std::string& name, const Params& p, auto n) {
    constexpr int N = decltype(n)::value;
    const auto value = VectorParam<N>(p, "value");
    return Construct<Constant<N>>(p, name, value, Period(p));
  });
  Add(r, "Adder", "y = sum of signs[i] * u<i> over num_inputs inputs u0, u1, ...",
      [](const std::string& name, const Params& p, auto n) {
        constexpr int N = decltype(n)::value;
        const int k = p.GetInt("num_inputs", 2);
        if (k < 1) p.Fail("num_inputs", "must be an integer >= 1, got " + std::to_string(k));
        const Eigen::VectorXd s = p.GetVector("signs", k, 1.0);
        return Construct<Adder<N>>(p, name, k, std::vector<double>(s.begin(), s.end()), Period(p));
      });
  Add(r, "SineSource", "y = offset + amplitude sin(2 pi frequency_hz t + phase_rad)",
      [](const std::string& name, const Params& p, auto n) {
        constexpr int N = decltype(n)::value;
        const auto a = VectorParam<N>(p, "amplitude"), f = VectorParam<N>(p, "frequency_hz");
        const auto phase = VectorParam<N>(p, "phase_rad", 0.0),
                   offset = VectorParam<N>(p, "offset", 0.0);
        return Construct<SineSource<N>>(p, name, a, f, phase, offset, Period(p));
      });
  Add(r, "StepSource", "y = amplitude for t >= start_s, else 0",
      [](const std::string& name, const Params& p, auto n) {
        constexpr int N = decltype(n)::value;
        const auto a = VectorParam<N>(p, "amplitude");
        const double start = p.GetDouble("start_s", 0.0);
        return Construct<StepSource<N>>(p, name, a, start, Period(p));
      });
  Add(r, "PulseSource", "y = amplitude for start_s <= t < start_s + duration_s, else 0",
      [](const std::string& name, const Params& p, auto n) {
        constexpr int N = decltype(n)::value;
        const auto a = VectorParam<N>(p, "amplitude");
        const double start = p.GetDouble("start_s", 0.0), duration = p.GetDouble("duration_s");
        return Construct<PulseSource<N>>(p, name, a, start, duration, Period(p));
      });
  Add(r, "SquareSource",
      "y = +amplitude in the first half of each cycle, -amplitude in the second, from start_s",
      [](const std::string& name, const Params& p, auto n) {
        constexpr int N = decltype(n)::value;
        const auto a = VectorParam<N>(p, "amplitude");
        const double f = p.GetDouble("frequency_hz"), start = p.GetDouble("start_s", 0.0);
        return Construct<SquareSource<N>>(p, name, a, f, start, Period(p));
      });
  Add(r, "GaussianNoise", "y = u + n, n ~ N(0, stddev^2) per component, seeded",
      [](const std::string& name, const Params& p, auto n) {
        constexpr int N = decltype(n)::value;
        const auto stddev = VectorParam<N>(p, "stddev");
        const std::uint64_t seed = Seed(p);
        return Construct<GaussianNoise<N>>(p, name, stddev, seed, Period(p));
      });
  Add(r, "Mux", "Vector<size> y from scalar inputs u0 .. u<size-1>",
      [](const std::string& name, const Params& p, auto n) {
        return Construct<Mux<decltype(n)::value>>(p, name, Period(p));
      });
  Add(r, "Demux", "scalar outputs y0 .. y<size-1> from Vector<size> u",
      [](const std::string& name, const Params& p, auto n) {
        return Construct<Demux<decltype(n)::value>>(p, name, Period(p));
      });
}

}  // namespace braver
