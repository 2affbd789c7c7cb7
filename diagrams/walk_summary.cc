#include "diagrams/walk_summary.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace braver {

WalkSummary SummarizeWalk(const LogSink& log, const Context& ctx, double v_cmd, double settle_s) {
  WalkSummary s;
  const long n = log.num_rows(ctx);
  if (n < 2) return s;
  const auto t = log.Series(ctx, "t"), x = log.Series(ctx, "base_x"), y = log.Series(ctx, "base_y"),
             z = log.Series(ctx, "base_z"), roll = log.Series(ctx, "roll"), pitch = log.Series(ctx, "pitch"),
             yaw = log.Series(ctx, "yaw");
  s.duration_s = t.back() + (t[1] - t[0]);
  long k0 = 0;
  while (k0 + 1 < n && t[k0] < settle_s) ++k0;
  const double span = t.back() - t[k0];
  s.mean_speed_x = span > 0 ? (x.back() - x[k0]) / span : 0.0;
  s.lateral_drift_m = std::abs(y.back() - y[0]);
  s.drift_x_m = std::abs(x.back() - x[0] - v_cmd * t.back());
  s.yaw_drift_rad = std::abs(std::remainder(yaw.back() - yaw[0], 2 * M_PI));
  s.height_initial = z[0];
  s.height_min = s.height_max = z[k0];
  for (long k = k0; k < n; ++k) {
    s.max_abs_roll = std::max(s.max_abs_roll, std::abs(roll[k]));
    s.max_abs_pitch = std::max(s.max_abs_pitch, std::abs(pitch[k]));
    s.height_min = std::min(s.height_min, z[k]);
    s.height_max = std::max(s.height_max, z[k]);
  }
  return s;
}

static std::string Num(double v) {
  if (!std::isfinite(v)) return "null";
  std::ostringstream o;
  o.precision(10);
  o << v;
  return o.str();
}

static std::string Escape(const std::string& text) {
  std::string e;
  for (char c : text) e += (c == '"' || c == '\\') ? std::string("\\") + c : std::string(1, c);
  return e;
}

std::string ToJson(const WalkSummary& s) {
  const std::string reason = Escape(s.reason);
  std::ostringstream o;
  o << "{\n"
    << "  \"engine\": \"" << s.engine << "\",\n"
    << "  \"fell\": " << (s.fell ? "true" : "false") << ",\n"
    << "  \"fall_time_s\": " << (s.fell ? Num(s.fall_time_s) : "null") << ",\n"
    << "  \"diverged\": " << (s.diverged ? "true" : "false") << ",\n"
    << "  \"reason\": \"" << reason << "\",\n"
    << "  \"duration_s\": " << Num(s.duration_s) << ",\n"
    << "  \"mean_speed_x\": " << Num(s.mean_speed_x) << ",\n"
    << "  \"lateral_drift_m\": " << Num(s.lateral_drift_m) << ",\n"
    << "  \"drift_x_m\": " << Num(s.drift_x_m) << ",\n"
    << "  \"yaw_drift_rad\": " << Num(s.yaw_drift_rad) << ",\n"
    << "  \"max_abs_roll\": " << Num(s.max_abs_roll) << ",\n"
    << "  \"max_abs_pitch\": " << Num(s.max_abs_pitch) << ",\n"
    << "  \"height_min\": " << Num(s.height_min) << ",\n"
    << "  \"height_max\": " << Num(s.height_max) << ",\n"
    << "  \"height_initial\": " << Num(s.height_initial) << ",\n"
    << "  \"qp_failures\": " << s.qp_failures << ",\n"
    << "  \"wall_time_s\": " << Num(s.wall_time_s) << ",\n"
    << "  \"realtime_factor\": " << Num(s.realtime_factor) << (s.realtime ? ",\n" : "\n");
  if (s.realtime) {
    const RealtimeStats& r = *s.realtime;
    const auto pct = [](const Percentiles& p) {
      return "{\"median\": " + Num(p.median) + ", \"p99\": " + Num(p.p99) + ", \"p99_9\": " + Num(p.p999) + ", \"max\": " + Num(p.max) + "}";
    };
    o << "  \"realtime\": {\n"
      << "    \"period_s\": " << Num(r.period_s) << ",\n"
      << "    \"samples\": " << r.samples << ",\n"
      << "    \"deadline_misses\": " << r.misses << ",\n"
      << "    \"latency_us\": " << pct(r.latency_us) << ",\n"
      << "    \"jitter_us\": " << pct(r.jitter_us) << ",\n"
      << "    \"compute_us\": " << pct(r.compute_us) << ",\n"
      << "    \"wall_time_s\": " << Num(r.wall_time_s) << ",\n"
      << "    \"scheduler\": \"" << r.scheduler << "\",\n"
      << "    \"memory_locked\": " << (r.memory_locked ? "true" : "false") << ",\n"
      << "    \"setup\": \"" << Escape(r.setup) << "\"\n"
      << "  }\n";
  }
  o << "}\n";
  return o.str();
}

}  // namespace braver
