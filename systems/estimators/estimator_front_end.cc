#include "systems/estimators/estimator_front_end.h"

#include "systems/estimators/wrench_mux.h"

namespace braver {

EstimatorFrontEnd AddEstimatorFrontEnd(DiagramBuilder& b, const EstimatorFrontEndConfig& config) {
  const double dt = config.period_s;
  InteractionForceEstimatorConfig fc = config.forces;
  AngularAccelerationKfConfig kc = config.kf;
  ComForceEstimatorConfig cc = config.force;
  ComTorqueEstimatorConfig tc = config.torque;
  fc.period_s = kc.period_s = cc.period_s = tc.period_s = dt;

  EstimatorFrontEnd fe;
  fe.forces = &b.Add<InteractionForceEstimator>("interaction_forces", fc);
  fe.kf = &b.Add<AngularAccelerationKf>("angular_acceleration_kf", kc);
  fe.force = &b.Add<ComForceEstimator>("com_force", cc);
  fe.torque = &b.Add<ComTorqueEstimator>("com_torque", tc);
  b.Connect(fe.forces->forces(), fe.force->forces());
  b.Connect(fe.forces->forces(), fe.torque->forces());
  if (cc.leg_motion_correction) {
    b.Connect(fe.kf->omega(), fe.force->omega());
    b.Connect(fe.kf->omega_dot(), fe.force->omega_dot());
  }
  b.Connect(fe.kf->omega(), fe.torque->omega());
  b.Connect(fe.kf->omega_dot(), fe.torque->omega_dot());
  return fe;
}

void ExportEstimatorFrontEnd(DiagramBuilder& b, const EstimatorFrontEnd& fe) {
  b.ExportInput(fe.forces->model(), "model");
  b.ExportInput(fe.force->model(), "model");
  b.ExportInput(fe.torque->model(), "model");
  b.ExportInput(fe.forces->tau(), "tau");
  b.ExportInput(fe.forces->gait(), "gait");
  b.ExportInput(fe.kf->imu(), "imu");
  b.ExportInput(fe.force->imu(), "imu");
  b.ExportOutput(fe.f_ext_raw(), "f_ext_raw");
  b.ExportOutput(fe.tau_ext_raw(), "tau_ext_raw");
  b.ExportOutput(fe.forces->forces(), "forces");
  b.ExportOutput(fe.forces->contact(), "contact");
  b.ExportOutput(fe.kf->omega_dot(), "omega_dot");
  b.ExportOutput(fe.kf->omega(), "omega");
  b.ExportOutput(fe.forces->health(), "forces_health");
  b.ExportOutput(fe.force->health(), "f_ext_health");
  b.ExportOutput(fe.torque->health(), "tau_ext_health");
  b.ExportOutput(fe.kf->health(), "kf_health");
}

void ExportEstimatorOutputs(DiagramBuilder& b, OutputPort<Eigen::Vector3d> f_ext, OutputPort<Eigen::Vector3d> tau_ext,
                            double period_s) {
  auto& mux = b.Add<WrenchMux>("wrench", period_s);
  b.Connect(f_ext, mux.force());
  b.Connect(tau_ext, mux.torque());
  b.ExportOutput(f_ext, "f_ext");
  b.ExportOutput(tau_ext, "tau_ext");
  b.ExportOutput(mux.wrench(), "wrench");
}

}  // namespace braver
