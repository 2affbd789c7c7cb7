#include "systems/estimators/proposed_estimator.h"

#include "systems/estimators/wrench_mux.h"
#include "systems/framework/diagram_builder.h"
#include "systems/primitives/moving_average.h"

namespace braver {

std::unique_ptr<Diagram> BuildDisturbanceEstimator(const DisturbanceEstimatorConfig& config,
                                                   const std::string& name) {
  const double dt = config.period_s;
  InteractionForceEstimatorConfig fc = config.forces;
  AngularAccelerationKfConfig kc = config.kf;
  ComForceEstimatorConfig cc = config.force;
  ComTorqueEstimatorConfig tc = config.torque;
  fc.period_s = kc.period_s = cc.period_s = tc.period_s = dt;

  DiagramBuilder b(name);
  auto& grf = b.Add<InteractionForceEstimator>("interaction_forces", fc);
  auto& kf = b.Add<AngularAccelerationKf>("angular_acceleration_kf", kc);
  auto& force = b.Add<ComForceEstimator>("com_force", cc);
  auto& torque = b.Add<ComTorqueEstimator>("com_torque", tc);
  auto& maf_f = b.Add<MovingAverage<3>>("moving_average_force", config.window, dt, config.moving_average);
  auto& maf_t = b.Add<MovingAverage<3>>("moving_average_torque", config.window, dt, config.moving_average);
  auto& mux = b.Add<WrenchMux>("wrench", dt);

  b.Connect(grf.forces(), force.forces());
  b.Connect(grf.forces(), torque.forces());
  if (cc.leg_motion_correction) {
    b.Connect(kf.omega(), force.omega());
    b.Connect(kf.omega_dot(), force.omega_dot());
  }
  b.Connect(kf.omega(), torque.omega());
  b.Connect(kf.omega_dot(), torque.omega_dot());
  b.Connect(force.f_ext(), maf_f.u());
  b.Connect(torque.tau_ext(), maf_t.u());
  b.Connect(maf_f.y(), mux.force());
  b.Connect(maf_t.y(), mux.torque());

  b.ExportInput(grf.model(), "model");
  b.ExportInput(force.model(), "model");
  b.ExportInput(torque.model(), "model");
  b.ExportInput(grf.tau(), "tau");
  b.ExportInput(grf.gait(), "gait");
  b.ExportInput(kf.imu(), "imu");
  b.ExportInput(force.imu(), "imu");
  b.ExportOutput(maf_f.y(), "f_ext");
  b.ExportOutput(maf_t.y(), "tau_ext");
  b.ExportOutput(mux.wrench(), "wrench");
  b.ExportOutput(force.f_ext(), "f_ext_raw");
  b.ExportOutput(torque.tau_ext(), "tau_ext_raw");
  b.ExportOutput(grf.forces(), "forces");
  b.ExportOutput(grf.contact(), "contact");
  b.ExportOutput(kf.omega_dot(), "omega_dot");
  b.ExportOutput(kf.omega(), "omega");
  b.ExportOutput(grf.health(), "forces_health");
  b.ExportOutput(force.health(), "f_ext_health");
  b.ExportOutput(torque.health(), "tau_ext_health");
  b.ExportOutput(kf.health(), "kf_health");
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
