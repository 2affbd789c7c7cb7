#include "diagrams/observer_comparison.h"

#include "diagrams/estimate_error.h"
#include "diagrams/walk_run.h"
#include "plants/disturbance_spec.h"
#include "systems/estimators/observer_registry.h"
#include "systems/framework/input_error.h"

namespace braver {
std::string ObserverColumn(const std::string& pattern, const std::string& name) {
  const size_t at = pattern.find("%s");
  return pattern.substr(0, at) + name + pattern.substr(at + 2);
}

ObserverComparison EmptyComparison(const ObserverComparisonOptions& o) {
  if (o.runs < 1) throw InputError("observer comparison: runs must be >= 1, got " + std::to_string(o.runs));
  const std::vector<DisturbanceSpec> spec = DisturbanceSpec::ParseAll({o.disturbance});
  const char axis = "xyz"[spec.front().axis()];
  const bool force = spec.front().kind() == DisturbanceSpec::Kind::kForce;
  ObserverComparison c;
  c.estimate_pattern = std::string(force ? "f_ext_" : "tau_ext_") + "%s_" + axis;
  c.truth_column = ObserverColumn(c.estimate_pattern, "true");
  c.unit = force ? "N" : "N m";
  for (const auto& obs : o.observers) c.scores.push_back({Observers().Parse(obs).log_name, {}, 0.0, 0.0});
  return c;
}

void FinishScores(ObserverComparison* c) {
  for (auto& s : c->scores) {
    const double n = static_cast<double>(s.mse.size());
    s.mse_mean = s.mse_var = 0.0;
    for (double m : s.mse) s.mse_mean += m / n;
    for (double m : s.mse) s.mse_var += (m - s.mse_mean) * (m - s.mse_mean) / n;
  }
}

ObserverComparison CompareObservers(const ObserverComparisonOptions& o) {
  ObserverComparison c = EmptyComparison(o);
  const std::vector<DisturbanceSpec> spec = DisturbanceSpec::ParseAll({o.disturbance});
  for (int r = 0; r < o.runs; ++r) {
    WalkOptions w;
    w.duration_s = o.duration_s;
    w.speed = o.speed;
    w.plant.engine = o.engine;
    w.disturbances = spec;
    w.observers = o.observers;
    w.imu.gyro_noise_stddev.setConstant(o.gyro_noise);
    w.imu.seed = o.first_seed + static_cast<unsigned long>(r);
    const WalkResult result = RunWalk(w);
    if (result.summary.fell || result.summary.diverged) ++c.falls;
    for (auto& s : c.scores) {
      const double e = LogRmse(*result.loop.log, result.log_context(), ObserverColumn(c.estimate_pattern, s.name), c.truth_column, o.t0_s);
      s.mse.push_back(e * e);
    }
  }
  FinishScores(&c);
  return c;
}

}  // namespace braver
