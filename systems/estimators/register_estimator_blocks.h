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
//   BaseStateEstimator         period, urdf (the robot model; default BRAVER's), gravity,
//                              accel_noise, foot_drift, kinematic_position_noise,
//                              kinematic_velocity_noise, foot_height_noise, untrusted_scale, trust_window
//   MahonyFilter               period, kp (1/s, 2), ki (1/s^2, 1), accel_gate, align_window
//                              (s, 0.1), window (s, 0.4), gravity
//
// RegisterObserverBlocks: every observer of an observer registry (observer_registry.h) as a
// composite block type, entry.BlockType() (ProposedObserver, LowLagObserver, GmObserver, ...),
// with the entry's ports, parameters by name (e.g. cutoff_hz) and the walk's setup:
//   period (s, 0.002), gait_cycle (s, 0.4), gyro_noise (rad/s, 0), moving_average (true).
#include "systems/estimators/observer_registry.h"
#include "systems/framework/block_registry.h"

namespace braver {

void RegisterEstimatorBlocks(BlockRegistry& registry);
void RegisterObserverBlocks(BlockRegistry& registry, const ObserverRegistry& observers);

}  // namespace braver
