#include "diagrams/push_recovery.h"

#include <algorithm>
#include <cmath>

namespace braver {

PushRecovery AnalyzePush(const LogSink& log, const Context& ctx, char axis, double start, double duration, double v_cmd,
                         double tol_v, double tol_angle, double hold, double cycle) {
  PushRecovery r;
  const auto t = log.Series(ctx, "t");
  const auto v = log.Series(ctx, axis == 'y' ? "base_vy" : "base_vx");
  const auto pitch = log.Series(ctx, "pitch"), roll = log.Series(ctx, "roll");
  const long n = static_cast<long>(t.size());
  if (n < 3) return r;
  const double dt = t[1] - t[0];
  const long w = std::max(1L, std::lround(cycle / dt));
  // Trailing one-cycle mean of v.
  std::vector<double> mean(n, 0.0);
  double sum = 0.0;
  for (long k = 0; k < n; ++k) {
    sum += v[k];
    if (k >= w) sum -= v[k - w];
    mean[k] = sum / static_cast<double>(std::min(k + 1, w));
  }
  const long k_start = std::lround(start / dt);
  const double v0 = k_start > 0 && k_start < n ? mean[k_start - 1] : v_cmd;
  for (long k = k_start; k < n && t[k] <= start + 0.5; ++k) r.peak_dv = std::max(r.peak_dv, std::abs(v[k] - v0));
  const long k_end = std::lround((start + duration) / dt), k_hold = std::lround(hold / dt);
  long ok_since = -1;
  for (long k = k_end; k < n; ++k) {
    const bool ok = std::abs(mean[k] - v_cmd) <= tol_v && std::abs(pitch[k]) <= tol_angle && std::abs(roll[k]) <= tol_angle;
    if (!ok) {
      ok_since = -1;
      continue;
    }
    if (ok_since < 0) ok_since = k;
    if (k - ok_since >= k_hold) {
      r.recovery_s = t[ok_since] - (start + duration);
      return r;
    }
  }
  return r;
}

}  // namespace braver
