# The closed loop of the paper's Fig. 2 with its sensors and estimators, as `braver run walk`
# wires it with its defaults (0.05 m/s, 30 s log, the proposed estimator logged beside the
# truth, compensation off, the controller on the true state): the bare loop of closed_loop.yaml
# plus the IMU, the joint encoders, the base state estimator (IMU + leg odometry), the
# observers' robot model at the estimated state, the proposed disturbance estimator (Sec. II,
# eqs. 2-18) and their log channels. The other wirings of the paper extend this file
# (walk_*.yaml). tests/diagrams/walk_specs_test.cc checks that each gives the log of the
# `run walk` flags it names, byte for byte. Run one: ./braver run walk --spec diagrams/specs/walk.yaml
extends: closed_loop.yaml
description: "run walk --speed 0.05 --duration 30 (the defaults)"
add_systems:
  - {name: imu, type: ImuModel, period: 0.002}
  - {name: encoders, type: JointEncoders, period: 0.002}
  - {name: base_state_estimator, type: BaseStateEstimator, period: 0.002}
  - {name: observer_model, type: RobotModel}                  # the observers' model at the estimated state
  - {name: proposed, type: ProposedObserver, period: 0.002, gait_cycle: 0.4}   # eqs. 2-18
  - {name: state_estimate, type: StatePv}
  - {name: state_estimate_attitude, type: StateAttitude}
add_connections:
  - plant.torso -> imu.torso
  - plant.state -> encoders.state
  - imu.sample -> base_state_estimator.imu
  - encoders.sample -> base_state_estimator.joints
  - controller.gait -> base_state_estimator.gait
  - base_state_estimator.state -> observer_model.state
  - observer_model.model -> proposed.model
  - controller.tau -> proposed.tau
  - controller.gait -> proposed.gait
  - imu.sample -> proposed.imu
  - proposed.wrench -> controller.load                        # the gait's start senses the estimate's load
  - base_state_estimator.state -> state_estimate.state
  - base_state_estimator.state -> state_estimate_attitude.state
  - base_state_estimator.health -> log.health_base
  - plant.external_wrench -> log.ext_true
  - proposed.f_ext -> log.f_proposed
  - proposed.tau_ext -> log.tau_proposed
  - proposed.f_ext_health -> log.health_proposed
  - proposed.forces -> log.grf_est
  - state_estimate.pv -> log.base_est
  - state_estimate_attitude.attitude -> log.base_est_attitude
add_channels:
  - system: log
    before: base
    channels:
      - {name: health_base, type: EstimatorHealth, columns: [base_est_valid, base_est_bad_samples, base_est_singular]}
  - system: log
    channels:
      - {name: ext_true, size: 6, columns: [f_ext_true_x, f_ext_true_y, f_ext_true_z, tau_ext_true_x, tau_ext_true_y, tau_ext_true_z],
         units: [N, N, N, N m, N m, N m]}
      - {name: f_proposed, size: 3, columns: [f_ext_proposed_x, f_ext_proposed_y, f_ext_proposed_z], units: N}
      - {name: tau_proposed, size: 3, columns: [tau_ext_proposed_x, tau_ext_proposed_y, tau_ext_proposed_z], units: N m}
      - {name: health_proposed, type: EstimatorHealth, columns: [proposed_valid, proposed_bad_samples, proposed_singular]}
      - {name: grf_est, size: 6, columns: [grf_est_left_x, grf_est_left_y, grf_est_left_z, grf_est_right_x, grf_est_right_y, grf_est_right_z],
         units: N}
      - {name: base_est, size: 6, columns: [base_est_x, base_est_y, base_est_z, base_est_vx, base_est_vy, base_est_vz],
         units: [m, m, m, m/s, m/s, m/s]}
      - {name: base_est_attitude, size: 6, columns: [base_est_roll, base_est_pitch, base_est_yaw, base_est_wx, base_est_wy, base_est_wz],
         units: [rad, rad, rad, rad/s, rad/s, rad/s]}
