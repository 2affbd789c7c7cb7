# The closed loop of the paper's Fig. 2 as a text spec: the same diagram as
# diagrams/walk_loop.cc (BuildWalkLoop with its defaults: 0.05 m/s, no disturbance, 30 s log,
# and sensors = false: true state, no IMU, encoders or estimators).
# tests/diagrams/closed_loop_spec_test.cc checks that both give the same graph and the same log.
# Draw it: ./braver graph diagrams/specs/closed_loop.yaml -o closed_loop.svg
name: walk
base_step: 0.0005                        # s; every block below runs at 500 Hz (period 0.002 s)
systems:
  - {name: plant, type: BraverPlant, period: 0.002}
  - name: controller
    diagram:
      systems:
        - {name: robot_model, type: RobotModel}
        - {name: command_limit, type: CommandRateLimiter}      # v_d acceleration limit
        - {name: gait_scheduler, type: GaitScheduler}
        - {name: foot_placement, type: FootPlacement}
        - {name: ground_estimator, type: GroundEstimator}     # the ground plane from the footholds
        - {name: swing_trajectory, type: SwingTrajectory, lift_height: 0.05}
        - {name: trunk_planner, type: TrunkPlanner}           # eqs. 19-23
        - {name: whole_body_planner, type: WholeBodyPlanner}  # eqs. 24-28
        - {name: kin_wbc, type: KinWBC, max_step: 0.3}        # eq. 31's references
        - {name: torque_qp, type: TorqueQP, solver: dense}    # eq. 29
        - {name: joint_feedback, type: JointFeedback}         # eqs. 30-31
        - {name: slip_detector, type: SlipDetector}           # a sliding stance foot narrows the steps
      connections:
        - robot_model.model -> gait_scheduler.model
        - command_limit.out -> foot_placement.command
        - command_limit.out -> trunk_planner.command
        - robot_model.model -> foot_placement.model
        - gait_scheduler.gait -> foot_placement.gait
        - gait_scheduler.gait -> swing_trajectory.gait
        - foot_placement.targets -> swing_trajectory.targets
        - robot_model.model -> ground_estimator.model
        - gait_scheduler.gait -> ground_estimator.gait
        - ground_estimator.ground -> foot_placement.ground
        - ground_estimator.ground -> trunk_planner.ground
        - robot_model.model -> trunk_planner.model
        - gait_scheduler.gait -> trunk_planner.gait
        - robot_model.model -> whole_body_planner.model
        - gait_scheduler.gait -> whole_body_planner.gait
        - trunk_planner.body -> whole_body_planner.body
        - swing_trajectory.reference -> whole_body_planner.swing
        - robot_model.model -> kin_wbc.model
        - gait_scheduler.gait -> kin_wbc.gait
        - trunk_planner.body -> kin_wbc.body
        - swing_trajectory.reference -> kin_wbc.swing
        - robot_model.model -> torque_qp.model
        - gait_scheduler.gait -> torque_qp.gait
        - trunk_planner.plan -> torque_qp.plan
        - whole_body_planner.qdd -> torque_qp.qdd
        - torque_qp.command -> joint_feedback.command
        - kin_wbc.reference -> joint_feedback.reference
        - gait_scheduler.gait -> joint_feedback.gait
        - robot_model.model -> slip_detector.model
        - gait_scheduler.gait -> slip_detector.gait
        - slip_detector.level -> foot_placement.slip
      exports:
        inputs:
          state: [robot_model.state, joint_feedback.state]
          external_wrench: [trunk_planner.external_wrench, foot_placement.external_wrench]  # W_ext of eq. 21
          load: gait_scheduler.load                       # the sensed load the gait's start shifts against
          command: command_limit.in
        outputs:
          tau: joint_feedback.tau
          joint_command: torque_qp.command
          body: trunk_planner.body
          gait: gait_scheduler.gait
          model: robot_model.model                        # the model at the state read (for observers)
  - {name: velocity_command, type: Constant, size: 3, value: [0.05, 0, 0], period: 0.002}
  - {name: disturbance, type: DisturbanceSource, disturbances: [], period: 0.002}
  - {name: telemetry, type: WalkTelemetry}
  - name: log
    type: LogSink
    period: 0.002
    max_duration: 30
    channels:
      - {name: base, size: 9, columns: [base_x, base_y, base_z, roll, pitch, yaw, base_vx, base_vy, base_vz],
         units: [m, m, m, rad, rad, rad, m/s, m/s, m/s]}
      - {name: joints, size: 12,
         columns: [q_left_abad_joint, q_left_hip_joint, q_left_knee_joint, q_right_abad_joint, q_right_hip_joint,
                   q_right_knee_joint, qd_left_abad_joint, qd_left_hip_joint, qd_left_knee_joint, qd_right_abad_joint,
                   qd_right_hip_joint, qd_right_knee_joint],
         units: [rad, rad, rad, rad, rad, rad, rad/s, rad/s, rad/s, rad/s, rad/s, rad/s]}
      - {name: grf, size: 6, columns: [grf_left_x, grf_left_y, grf_left_z, grf_right_x, grf_right_y, grf_right_z], units: N}
      - {name: tau, size: 6,
         columns: [tau_left_abad_joint, tau_left_hip_joint, tau_left_knee_joint, tau_right_abad_joint, tau_right_hip_joint,
                   tau_right_knee_joint], units: N m}
      - {name: feet, size: 6, columns: [foot_left_x, foot_left_y, foot_left_z, foot_right_x, foot_right_y, foot_right_z], units: m}
      - {name: com_des, size: 3, columns: [com_des_x, com_des_y, com_des_z], units: m}
      - {name: gait, size: 4, columns: [phase_left, phase_right, contact_left, contact_right]}
      - {name: com, size: 3, columns: [com_x, com_y, com_z], units: m}
      - {name: disturbance, size: 6, columns: [dist_fx, dist_fy, dist_fz, dist_tx, dist_ty, dist_tz], units: [N, N, N, N m, N m, N m]}
connections:
  - plant.state -> controller.state
  - velocity_command.y -> controller.command
  - controller.tau -> plant.tau
  - disturbance.wrench -> plant.wrench
  - plant.state -> telemetry.state
  - plant.contact -> telemetry.contact
  - plant.plant_state -> telemetry.plant_state
  - controller.body -> telemetry.body
  - controller.gait -> telemetry.gait
  - telemetry.base -> log.base
  - telemetry.joints -> log.joints
  - telemetry.grf -> log.grf
  - controller.tau -> log.tau
  - telemetry.feet -> log.feet
  - telemetry.com_des -> log.com_des
  - telemetry.gait_flags -> log.gait
  - telemetry.com -> log.com
  - disturbance.wrench -> log.disturbance
