// Soak: a long walk at 0.1 m/s under a 5 N lateral sine force (period 2 s): no fall, no NaN
// anywhere in the log, and resident memory flat after the first minute once the log's own
// growth (rows x columns x 8 bytes, reserved at build time and touched as it fills) is taken
// out. The suite walks 120 s (BRAVER_TEST_TIME_SCALE shortens it to no less than 90 s); the
// 10-minute soak of issue 14: BRAVER_SOAK_S=600 ctest -R walk_soak --output-on-failure.
// Under AddressSanitizer the resident size grows with ASan's quarantine of freed blocks (up to
// 256 MB: 79 MB per simulated minute here), so the memory measured there is the allocator's
// live heap (__sanitizer_get_current_allocated_bytes, the log's preallocated rows included).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <vector>

#if defined(__SANITIZE_ADDRESS__)
#define BRAVER_SOAK_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define BRAVER_SOAK_ASAN 1
#endif
#endif
#ifdef BRAVER_SOAK_ASAN
#include <sanitizer/allocator_interface.h>
#endif

#include "diagrams/walk_loop.h"
#include "systems/framework/simulator.h"
#include "tests/test_time.h"

namespace braver {
namespace {

double ResidentBytes() {
  std::ifstream f("/proc/self/statm");
  long size = 0, resident = 0;
  f >> size >> resident;
  return static_cast<double>(resident) * static_cast<double>(sysconf(_SC_PAGESIZE));
}

// The memory whose growth would be a leak (bytes): resident memory less the log's touched rows,
// or under ASan the live heap.
double MeasuredBytes(double log_bytes) {
#ifdef BRAVER_SOAK_ASAN
  (void)log_bytes;
  return static_cast<double>(__sanitizer_get_current_allocated_bytes());
#else
  return ResidentBytes() - log_bytes;
#endif
}

// Least-squares slope of y over x.
double Slope(const std::vector<double>& x, const std::vector<double>& y) {
  const double n = static_cast<double>(x.size());
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (size_t i = 0; i < x.size(); ++i) {
    sx += x[i];
    sy += y[i];
    sxx += x[i] * x[i];
    sxy += x[i] * y[i];
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

TEST(WalkSoak, LongWalkKeepsMemoryFlatAndTheLogFinite) {
  const char* env = std::getenv("BRAVER_SOAK_S");
  const double duration = env ? std::atof(env) : test::TestDuration(120.0, 90.0);
  ASSERT_GE(duration, 90.0) << "BRAVER_SOAK_S must be >= 90 s (the slope is taken after the first minute)";
  WalkOptions o;
  o.speed = 0.1;
  o.duration_s = duration;
  o.disturbances = DisturbanceSpec::ParseAll({"force:y:sine:amp=5:period=2"});
  const WalkLoop loop = BuildWalkLoop(o);
  Simulator sim(*loop.diagram);
  const Context& log_ctx = sim.context().Of(*loop.log);
  const double row_bytes = 8.0 * static_cast<double>(loop.log->columns().size());
  std::vector<double> t, memory;
  for (double s = 10.0; s <= duration + 1e-9; s += 10.0) {
    const SimResult r = sim.AdvanceTo(s);
    ASSERT_FALSE(r.stopped) << r.reason;
    const RobotState& x = sim.context().Get(loop.plant->state());
    ASSERT_GT(x.q[2], 0.25) << "the torso came down at t = " << s << " s";
    if (s >= 60.0) {
      t.push_back(s);
      memory.push_back(MeasuredBytes(row_bytes * static_cast<double>(loop.log->num_rows(log_ctx))));
    }
  }
  for (const auto& c : loop.log->columns()) {
    const std::vector<double> v = loop.log->Series(log_ctx, c);
    for (size_t k = 0; k < v.size(); ++k) ASSERT_TRUE(std::isfinite(v[k])) << c << " at row " << k;
  }
  const double slope_kb_per_min = Slope(t, memory) * 60.0 / 1024.0;
  const double log_kb_per_min = row_bytes * 500.0 * 60.0 / 1024.0;
#ifdef BRAVER_SOAK_ASAN
  const char* measure = "ASan's live heap";
#else
  const char* measure = "resident memory less the log";
#endif
  std::printf("[ measured ] %.0f s walk: %s, slope after the first minute %.2f KiB per simulated "
              "minute (the log itself grows %.0f KiB/min); resident at the end %.1f MiB\n",
              duration, measure, slope_kb_per_min, log_kb_per_min, ResidentBytes() / 1048576.0);
  // One leaked 32-byte block per 2 ms tick would be 940 KiB/min.
  EXPECT_LT(std::abs(slope_kb_per_min), 64.0);
}

}  // namespace
}  // namespace braver
