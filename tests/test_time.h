#pragma once
// Simulated durations of the closed-loop tests, and counts of the long randomized ones, under
// BRAVER_TEST_TIME_SCALE (0 < s <= 1, default 1). The sanitizer pass (scripts/test-sanitize) sets 0.25: every test still runs, the
// long walks run for the scaled time, and never for less than what their claim needs
// (`min_s`: e.g. a push test's settle time, push and recovery window). A malformed value aborts
// the test binary with a message naming the variable.
#include <cstdio>
#include <cstdlib>
#include <string>

namespace braver::test {

inline double TestTimeScale() {
  static const double scale = [] {
    const char* text = std::getenv("BRAVER_TEST_TIME_SCALE");
    if (text == nullptr || *text == '\0') return 1.0;
    char* end = nullptr;
    const double s = std::strtod(text, &end);
    if (end == text || *end != '\0' || !(s > 0.0 && s <= 1.0)) {
      std::fprintf(stderr, "BRAVER_TEST_TIME_SCALE must be a number in (0, 1], got '%s'\n", text);
      std::exit(2);
    }
    return s;
  }();
  return scale;
}

// full_s scaled by TestTimeScale(), at least min_s (s).
inline double TestDuration(double full_s, double min_s) {
  const double t = full_s * TestTimeScale();
  return t < min_s ? min_s : t;
}

// A number of repetitions (random problems, seeds) scaled the same way, at least min_count.
inline int TestCount(int full_count, int min_count) {
  const int n = static_cast<int>(full_count * TestTimeScale());
  return n < min_count ? min_count : n;
}

// The time of an event (a push, a step of force) at full_s, moved earlier under the scale by whole
// periods period_s (e.g. the gait cycle, so that the event meets the gait at the same phase): the
// earliest full_s - k period_s (k >= 0) at or above max(full_s * scale, min_s) (min_s: the walk
// must have settled by then); full_s itself at scale 1.
inline double TestEventTime(double full_s, double period_s, double min_s) {
  const double target = full_s * TestTimeScale() < min_s ? min_s : full_s * TestTimeScale();
  const int k = target >= full_s ? 0 : static_cast<int>((full_s - target) / period_s + 1e-9);
  return full_s - k * period_s;
}

}  // namespace braver::test
