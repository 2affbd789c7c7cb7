#pragma once
// The paper's disturbance estimator (Sec. II, Fig. 1) as one nested diagram, its blocks visible:
//
//   model, tau, gait -> InteractionForceEstimator (eqs. 2-7) -> forces
//   imu -> AngularAccelerationKf (eqs. 11-16) -> omega, omega_dot
//   imu, forces, model, omega, omega_dot -> ComForceEstimator (eqs. 8, 10) -> MovingAverage (eq. 18) -> f_ext
//   model, forces, omega, omega_dot -> ComTorqueEstimator (eqs. 9, 17) -> MovingAverage (eq. 18) -> tau_ext
//   f_ext, tau_ext -> WrenchMux -> wrench (W_ext of eq. 21)
//
// BuildBaselineEstimator: the GM baseline with the same ground reaction estimates,
//   model, tau, gait -> InteractionForceEstimator -> MomentumObserver -> f_ext, tau_ext -> wrench
// with the same port names (less the imu input), so that a wiring swaps one for the other.
//
// Exported ports of BuildDisturbanceEstimator (diagram "disturbance_estimator" by default):
//   inputs  model           ModelView        the robot model at this sample (M, h, J, CoM, ...)
//           tau             Vector<6>        joint torques commanded at this sample, N m (no feedthrough)
//           gait            GaitState        planned stance per leg
//           imu             ImuReading       f (m/s^2, IMU frame), omega_b (rad/s, IMU frame), R
//   outputs f_ext           Vector<3>        N, world, external force at the CoM (after eq. 18)
//           tau_ext         Vector<3>        N m, world, external torque about the CoM (after eq. 18)
//           wrench          Vector<6>        [f_ext; tau_ext]
//           f_ext_raw, tau_ext_raw  Vector<3>  the same before the moving average
//           forces          Vector<6>        ground reaction estimates [F_left; F_right], N, world
//           contact         Vector<2>        legs treated as in contact (InteractionForceEstimator)
//           omega_dot       Vector<3>        rad/s^2, world (Kalman filter)
//           omega           Vector<3>        rad/s, world (Kalman filter)
//           forces_health, f_ext_health, tau_ext_health, kf_health  EstimatorHealth
// Every block is sampled at `period_s` (the sub-configs' periods are overridden by it). The blocks
// of eqs. 2-17 are the shared front end (estimator_front_end.h).
//
// Eq. 18's window follows the gait the controller runs: N = k T / dt samples, T = gait_cycle_s
// (the gait scheduler's GaitConfig::cycle_s), k = window_cycles. k T must be a whole number of
// periods dt (within 1e-6 of one): otherwise the window cannot span whole cycles and
// MovingAverageWindow throws an InputError naming gait.cycle_s.
#include <memory>
#include <string>

#include "systems/estimators/estimator_front_end.h"
#include "systems/estimators/momentum_observer.h"
#include "systems/framework/diagram.h"

namespace braver {

struct DisturbanceEstimatorConfig : EstimatorFrontEndConfig {
  bool moving_average = true;  // eq. 18 on (the paper's proposed scheme) or off (pass-through)
  double gait_cycle_s = 0.4;   // T, s: the gait cycle (GaitConfig::cycle_s of the controller)
  int window_cycles = 1;       // k: the window spans k gait cycles (N dt = k T; 0.4 s by default)
};

// N = round(k T / dt) (200 for 0.4 s at 500 Hz); InputError unless k >= 1, T > 0 and k T / dt is
// within 1e-6 of an integer.
int MovingAverageWindow(const DisturbanceEstimatorConfig& config);

std::unique_ptr<Diagram> BuildDisturbanceEstimator(const DisturbanceEstimatorConfig& config = {},
                                                   const std::string& name = "disturbance_estimator");

struct BaselineEstimatorConfig {
  double period_s = 2e-3;
  InteractionForceEstimatorConfig forces;
  MomentumObserverConfig observer;
};

// Exported ports: inputs model, tau, gait; outputs f_ext, tau_ext, wrench, forces, contact,
// forces_health, observer_health (types as above).
std::unique_ptr<Diagram> BuildBaselineEstimator(const BaselineEstimatorConfig& config = {},
                                                const std::string& name = "momentum_observer");

}  // namespace braver
