#include "systems/estimators/proposed_estimator.h"

#include <algorithm>
#include <cmath>

#include "systems/estimators/wrench_mux.h"
#include "systems/framework/diagram_builder.h"
#include "systems/framework/input_error.h"
#include "systems/primitives/moving_average.h"
#include "systems/primitives/parameter_checks.h"

namespace braver {

int MovingAverageWindow(const DisturbanceEstimatorConfig& c) {
  const double n = c.window_cycles * c.gait_cycle_s / c.period_s;
  if (!(c.window_cycles >= 1) || !(c.gait_cycle_s > 0.0) || !(c.period_s > 0.0) || !std::isfinite(n) ||
      std::abs(n - std::round(n)) > 1e-6 * std::max(1.0, n)) {
    throw InputError("disturbance estimator: the moving average (eq. 18) spans k = " + std::to_string(c.window_cycles) +
                     " gait cycles of gait.cycle_s = " + FormatValue(c.gait_cycle_s) + " s, which is not a whole number of " +
                     FormatValue(c.period_s) + " s samples (N dt = k T); set gait.cycle_s to a multiple of " +
                     FormatValue(c.period_s) + " s (e.g. 0.4)");
  }
  return static_cast<int>(std::lround(n));
}

std::unique_ptr<Diagram> BuildDisturbanceEstimator(const DisturbanceEstimatorConfig& config,
                                                   const std::string& name) {
  const double dt = config.period_s;
  const int window = config.moving_average ? MovingAverageWindow(config) : 1;
  DiagramBuilder b(name);
  const EstimatorFrontEnd fe = AddEstimatorFrontEnd(b, config);
  auto& maf_f = b.Add<MovingAverage<3>>("moving_average_force", window, dt, config.moving_average);
  auto& maf_t = b.Add<MovingAverage<3>>("moving_average_torque", window, dt, config.moving_average);
  b.Connect(fe.f_ext_raw(), maf_f.u());
  b.Connect(fe.tau_ext_raw(), maf_t.u());
  ExportEstimatorOutputs(b, maf_f.y(), maf_t.y(), dt);
  ExportEstimatorFrontEnd(b, fe);
  return b.Build();
}

std::unique_ptr<Diagram> BuildBaselineEstimator(const BaselineEstimatorConfig& config, const std::string& name) {
  InteractionForceEstimatorConfig fc = config.forces;
  MomentumObserverConfig oc = config.observer;
  fc.period_s = oc.period_s = config.period_s;
  DiagramBuilder b(name);
  auto& grf = b.Add<InteractionForceEstimator>("interaction_forces", fc);
  auto& gm = b.Add<MomentumObserver>("momentum_observer", oc);
  auto& mux = b.Add<WrenchMux>("wrench", config.period_s);
  b.Connect(grf.forces(), gm.forces());
  b.Connect(gm.f_ext(), mux.force());
  b.Connect(gm.tau_ext(), mux.torque());
  b.ExportInput(grf.model(), "model");
  b.ExportInput(gm.model(), "model");
  b.ExportInput(grf.tau(), "tau");
  b.ExportInput(grf.gait(), "gait");
  b.ExportOutput(gm.f_ext(), "f_ext");
  b.ExportOutput(gm.tau_ext(), "tau_ext");
  b.ExportOutput(mux.wrench(), "wrench");
  b.ExportOutput(grf.forces(), "forces");
  b.ExportOutput(grf.contact(), "contact");
  b.ExportOutput(grf.health(), "forces_health");
  b.ExportOutput(gm.health(), "observer_health");
  return b.Build();
}

}  // namespace braver
