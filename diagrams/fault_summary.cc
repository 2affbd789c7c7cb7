#include "diagrams/fault_summary.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace braver {
namespace {

bool Has(const LogSink& log, const std::string& column) {
  const auto& c = log.columns();
  return std::find(c.begin(), c.end(), column) != c.end();
}

long Last(const LogSink& log, const Context& ctx, const std::string& column) {
  if (!Has(log, column)) return 0;
  const auto v = log.Series(ctx, column);
  return v.empty() ? 0 : static_cast<long>(v.back());
}

}  // namespace

FaultSummary SummarizeFaults(const WalkLoop& loop, const Context& ctx, const Terrain& terrain, double fraction,
                             double settle_s) {
  FaultSummary s;
  const LogSink& log = *loop.log;
  const long n = log.num_rows(ctx);
  if (n < 1) return s;
  const auto& names = loop.model->joint_names();
  const Eigen::VectorXd limits = loop.model->effort_limits().tail(names.size());
  for (size_t j = 0; j < names.size(); ++j) {
    for (const char* prefix : {"tau_", "tau_applied_"}) {
      if (!Has(log, prefix + names[j])) continue;
      const bool applied = prefix[4] == 'a';
      const double limit = limits[static_cast<long>(j)] * (applied ? fraction : 1.0);
      for (double v : log.Series(ctx, prefix + names[j])) {
        if (!std::isfinite(v)) {
          s.torques_finite = false;
          continue;
        }
        double& ratio = applied ? s.max_applied_torque_ratio : s.max_torque_ratio;
        ratio = std::max(ratio, std::abs(v) / limit);
      }
    }
  }
  s.base_est_bad_samples = Last(log, ctx, "base_est_bad_samples");
  s.attitude_bad_samples = Last(log, ctx, "attitude_bad_samples");
  if (!loop.observer_names.empty()) s.observer_bad_samples = Last(log, ctx, loop.observer_names.front() + "_bad_samples");
  const auto t = log.Series(ctx, "t"), x = log.Series(ctx, "base_x"), y = log.Series(ctx, "base_y"), z = log.Series(ctx, "base_z");
  s.height_above_ground_min = INFINITY;
  double sq = 0.0;
  long rows = 0;
  const bool est = Has(log, "base_est_vx");
  for (long k = 0; k < n; ++k) {
    if (t[k] < settle_s && k + 1 < n) continue;
    s.height_above_ground_min = std::min(s.height_above_ground_min, z[k] - (terrain.flat() ? 0.0 : terrain.HeightAt(x[k], y[k])));
    ++rows;
  }
  if (est) {
    const char* axes[3] = {"x", "y", "z"};
    for (int a = 0; a < 3; ++a) {
      const auto ve = log.Series(ctx, std::string("base_est_v") + axes[a]), v = log.Series(ctx, std::string("base_v") + axes[a]);
      for (long k = 0; k < n; ++k)
        if (t[k] >= settle_s || k + 1 == n) sq += (ve[k] - v[k]) * (ve[k] - v[k]);
    }
    s.base_est_vel_rms = rows > 0 ? std::sqrt(sq / static_cast<double>(rows)) : 0.0;
  }
  return s;
}

std::string AppendFaultSummary(const std::string& json, const FaultSummary& s) {
  const auto num = [](double v) {
    if (!std::isfinite(v)) return std::string("null");
    std::ostringstream o;
    o.precision(8);
    o << v;
    return o.str();
  };
  std::ostringstream f;
  f << ",\n  \"torques_finite\": " << (s.torques_finite ? "true" : "false") << ",\n  \"max_torque_ratio\": " << num(s.max_torque_ratio)
    << ",\n  \"max_applied_torque_ratio\": " << num(s.max_applied_torque_ratio) << ",\n  \"base_est_bad_samples\": " << s.base_est_bad_samples
    << ",\n  \"attitude_bad_samples\": " << s.attitude_bad_samples << ",\n  \"observer_bad_samples\": " << s.observer_bad_samples
    << ",\n  \"base_est_vel_rms\": " << num(s.base_est_vel_rms) << ",\n  \"height_above_ground_min\": " << num(s.height_above_ground_min) << "\n}\n";
  const auto close = json.rfind('}');
  std::string head = json.substr(0, close);
  while (!head.empty() && (head.back() == '\n' || head.back() == ' ')) head.pop_back();
  return head + f.str();
}

std::string WalkRunSummaryJson(const WalkOptions& o, const WalkLoop& loop, const Context& log_context,
                               const WalkSummary& summary) {
  const double limit = o.actuators.identity() ? 1.0 : o.actuators.limit_fraction;
  return AppendFaultSummary(ToJson(summary), SummarizeFaults(loop, log_context, Terrain(o.plant.terrain), limit));
}

}  // namespace braver
