#include "diagrams/compensation_comparison.h"

#include <cmath>
#include <numbers>

#include "diagrams/estimate_error.h"
#include "diagrams/observer_comparison.h"
#include "systems/estimators/observer_registry.h"

namespace braver {
namespace {

const char* const kAxes[6] = {"f_ext_%s_x", "f_ext_%s_y", "f_ext_%s_z", "tau_ext_%s_x", "tau_ext_%s_y", "tau_ext_%s_z"};

}  // namespace

std::vector<CompensationVariant> CompareCompensation(const CompensationComparisonOptions& o,
                                                     const std::function<void(const std::string&, const WalkResult&)>& on_log) {
  const std::string gm = EstimatorSpec("gm", o.gm_cutoff_hz);
  std::vector<CompensationVariant> out;
  for (int v = 0; v < 4; ++v) {
    WalkOptions w = o.walk;
    w.observers = {"proposed", gm, "lowlag"};
    w.compensation = v > 0;
    w.estimator = v == 1 ? gm : v == 3 ? "lowlag" : "proposed";
    CompensationVariant r;
    r.name = v == 0 ? "off" : Observers().Parse(w.estimator).log_name;
    const std::string estimate = v == 0 ? "proposed" : r.name;
    const WalkResult result = RunWalk(w);
    const LogSink& log = *result.loop.log;
    const Context& ctx = result.log_context();
    r.fell = result.summary.fell || result.summary.diverged;
    r.summary = result.summary;
    constexpr double kDeg = 180.0 / std::numbers::pi;
    r.pitch_rms_deg = kDeg * LogRms(log, ctx, "pitch", 0.0, o.t0_s);
    r.roll_rms_deg = kDeg * LogRms(log, ctx, "roll", 0.0, o.t0_s);
    for (int a = 0; a < 6; ++a) {
      r.wrench_true_mean[a] = LogMean(log, ctx, ObserverColumn(kAxes[a], "true"), o.t0_s);
      r.estimate_rmse[a] = LogRmse(log, ctx, ObserverColumn(kAxes[a], estimate), ObserverColumn(kAxes[a], "true"), o.t0_s);
    }
    if (on_log) on_log(r.name, result);
    out.push_back(r);
  }
  return out;
}

}  // namespace braver
