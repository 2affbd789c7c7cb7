#pragma once
// The front end the proposed estimator (Sec. II, Fig. 1) shares with every estimator built on it:
// the blocks of eqs. 2-17, added to a caller's DiagramBuilder, before any last stage (the moving
// average of eq. 18, or another one):
//
//   model, tau, gait -> InteractionForceEstimator (eqs. 2-7) -> forces
//   imu -> AngularAccelerationKf (eqs. 11-16) -> omega, omega_dot (world)
//   imu, forces, model, omega, omega_dot -> ComForceEstimator (eqs. 8, 10) -> f_ext_raw
//   model, forces, omega, omega_dot -> ComTorqueEstimator (eqs. 9, 17) -> tau_ext_raw
//
// AddEstimatorFrontEnd adds the four blocks (named interaction_forces, angular_acceleration_kf,
// com_force, com_torque; every one sampled at config.period_s) and wires them.
// ExportEstimatorFrontEnd exports their inputs and the outputs every such estimator diagram has:
//   inputs  model           ModelView        the robot model at this sample (M, h, J, CoM, ...)
//           tau             Vector<6>        joint torques commanded at this sample, N m
//           gait            GaitState        planned stance per leg
//           imu             ImuReading       f (m/s^2, IMU frame), omega_b (rad/s, IMU frame), R
//   outputs f_ext_raw       Vector<3>        N, world, external force at the CoM (eqs. 8, 10)
//           tau_ext_raw     Vector<3>        N m, world, external torque about the CoM (eqs. 9, 17)
//           forces          Vector<6>        ground reaction estimates [F_left; F_right], N, world
//           contact         Vector<2>        legs treated as in contact
//           omega_dot, omega  Vector<3>      rad/s^2, rad/s, world (Kalman filter)
//           forces_health, f_ext_health, tau_ext_health, kf_health  EstimatorHealth
// ExportEstimatorOutputs adds the WrenchMux and exports a last stage's f_ext, tau_ext (Vector<3>,
// N and N m, world) and wrench = [f_ext; tau_ext] (W_ext of eq. 21).
#include <Eigen/Core>

#include "systems/estimators/angular_acceleration_kf.h"
#include "systems/estimators/com_force_estimator.h"
#include "systems/estimators/com_torque_estimator.h"
#include "systems/estimators/interaction_force_estimator.h"
#include "systems/framework/diagram_builder.h"

namespace braver {

struct EstimatorFrontEndConfig {
  double period_s = 2e-3;                  // s (500 Hz); overrides the sub-configs' periods
  InteractionForceEstimatorConfig forces;  // eqs. 2-7 (cut-off 500 Hz)
  AngularAccelerationKfConfig kf;          // eqs. 11-16
  ComForceEstimatorConfig force;           // eqs. 8, 10
  ComTorqueEstimatorConfig torque;         // eqs. 9, 17
};

// The front end's blocks, owned by the builder (then by the diagram it builds).
struct EstimatorFrontEnd {
  InteractionForceEstimator* forces = nullptr;
  AngularAccelerationKf* kf = nullptr;
  ComForceEstimator* force = nullptr;
  ComTorqueEstimator* torque = nullptr;
  OutputPort<Eigen::Vector3d> f_ext_raw() const { return force->f_ext(); }
  OutputPort<Eigen::Vector3d> tau_ext_raw() const { return torque->tau_ext(); }
};

EstimatorFrontEnd AddEstimatorFrontEnd(DiagramBuilder& b, const EstimatorFrontEndConfig& config);
void ExportEstimatorFrontEnd(DiagramBuilder& b, const EstimatorFrontEnd& front);
void ExportEstimatorOutputs(DiagramBuilder& b, OutputPort<Eigen::Vector3d> f_ext, OutputPort<Eigen::Vector3d> tau_ext,
                            double period_s);

}  // namespace braver
