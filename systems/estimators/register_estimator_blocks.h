#pragma once
// RegisterEstimatorBlocks: makes the estimator blocks available to text specs, each under its
// class name. Every parameter is optional; the defaults are those of the config structs.
//   InteractionForceEstimator  period (s, 0.002), cutoff_hz (500), max_condition (50),
//                              contact (planned | planned_or_loaded | all_legs; planned_or_loaded),
//                              contact_threshold (N, 15), at_contact_point (true)
//   ComForceEstimator          period, cutoff_hz (500), leg_motion_correction (true), gravity (9.81)
//   AngularAccelerationKf      period, max_angular_jerk (rad/s^3, 1000), attitude_noise (rad,
//                              1e-3), gyro_noise (rad/s, 0.01), phi_process_noise,
//                              omega_process_noise, omega_dot_process_noise, initial_omega_dot_stddev
//   ComTorqueEstimator         period, cutoff_hz (500), leg_motion_correction (true)
//   MomentumObserver           period, cutoff_hz (10), angular_cutoff_hz (0: same), gravity,
//                              exact_discrete_pole (true)
//   WrenchMux                  period (0)
// BaseStateEstimator needs the robot model and is not registered (build it in C++).
#include "systems/framework/block_registry.h"

namespace braver {

void RegisterEstimatorBlocks(BlockRegistry& registry);

}  // namespace braver
