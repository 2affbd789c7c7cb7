# The robustness matrix (issue 13; README "Faults and the robustness matrix"): 20 s walks at
# 0.05 and 0.3 m/s with each fault alone, then combined, on three sensing set-ups:
#   truth       the controller reads the true state, the IMU reports the exact attitude
#   estimated   --state estimated (IMU + leg odometry), exact attitude
#   est+mahony  --state estimated with the attitude from the on-board Mahony filter
# Each row: fell or not and why, drift, tilt, height, QP failures, estimator health, and the
# torque checks (finite, within the limits). 3 x 2 speeds x 29 faults = 174 points, in that
# order (all faults on the true state first):
#   ./braver sweep diagrams/sweeps/robustness.yaml --out out/robustness --jobs 2
scenario: walk
flags:
  --duration: 20
axes:
  - name: sensing
    cases:
      truth: ""
      estimated: "--state estimated"
      est+mahony: "--state estimated --attitude mahony"
  - {flag: --speed, values: [0.05, 0.3]}
  - name: fault
    cases:
      nominal: ""
      torso_mass_-20%: "--plant-scale torso_mass=0.8"
      torso_mass_+20%: "--plant-scale torso_mass=1.2"
      torso_com_x_+1.5cm: "--plant-scale torso_com_x=0.015"
      torso_com_y_+1.5cm: "--plant-scale torso_com_y=0.015"
      leg_inertia_-30%: "--plant-scale leg_inertia=0.7"
      leg_inertia_+30%: "--plant-scale leg_inertia=1.3"
      friction_0.5: "--friction 0.5"
      friction_0.35: "--friction 0.35"
      stiffness_x0.3: "--ground-stiffness 0.3"
      stiffness_x3: "--ground-stiffness 3"
      slope_up_3deg: "--slope up:3"
      slope_down_3deg: "--slope down:3"
      slope_sideways_3deg: "--slope left:3"
      step_up_1cm: "--step 0.3:0.01"
      step_down_1cm: "--step 0.3:-0.01"
      gyro_bias_0.05: "--gyro-bias 0.05"
      accel_bias_0.2: "--accel-bias 0.2"
      encoder_noise_0.002: "--encoder-noise 0.002"
      encoder_stuck_50ms: "--encoder-stuck left_knee_joint:4:0.05"
      imu_lost_20ms: "--imu-dropout 4:0.02"
      torque_limit_60%: "--torque-limit 0.6"
      delay_1_tick: "--actuator-delay 1"
      delay_2_ticks: "--actuator-delay 2"
      torque_noise_0.5: "--torque-noise 0.5"
      combined: "--plant-scale torso_mass=1.2,torso_com_x=0.015,torso_com_y=0.015,leg_inertia=1.3 --friction 0.5 --gyro-bias 0.05 --accel-bias 0.2 --encoder-noise 0.002 --encoder-stuck left_knee_joint:4:0.05 --imu-dropout 6:0.02 --torque-limit 0.6 --actuator-delay 1 --torque-noise 0.5"
      combined_terrain: "--plant-scale torso_mass=1.2,torso_com_x=0.015 --friction 0.5 --ground-stiffness 0.3 --slope up:3 --step 0.3:0.01 --gyro-bias 0.05 --encoder-noise 0.002 --actuator-delay 1 --torque-noise 0.5"
      combined_mild: "--plant-scale torso_mass=0.8,leg_inertia=0.7 --friction 0.5 --gyro-bias 0.05 --accel-bias 0.2 --encoder-noise 0.002 --actuator-delay 1 --torque-noise 0.5"
table: [fall_time_s, reason, drift_x_m, lateral_drift_m, max_abs_roll, max_abs_pitch, height_above_ground_min, qp_failures,
        base_est_bad_samples, base_est_vel_rms, observer_bad_samples, torques_finite, max_torque_ratio, max_applied_torque_ratio]
