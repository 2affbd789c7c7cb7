# The walking controller's shipped configuration: the same values as the C++ defaults in
# systems/controllers/*.h (tests/diagrams/controller_config_file_test.cc checks that they agree).
# Override any subset with `./braver run walk --config FILE`. Units: SI; gains per axis x y z
# (world) or roll pitch yaw; joint gains per leg joint (abad, hip, knee).
period_s: 0.002            # s, control rate 500 Hz (paper Sec. IV)
swing_height: 0.05         # m, lift height of the swing foot
kinwbc_max_step: 0.3       # rad, clamp of KinWBC's joint-position correction
command_accel: 0.3         # m/s^2, rate limit of the commanded vx, vy (systems/controllers/command_rate_limiter.h)
command_step_max: 0.3      # m/s, the largest |vx|, |vy| taken at once from standing

swing_lead:                # long steps reach the target horizontally early (systems/controllers/swing_trajectory.h)
  lead_min: 1.0            # (-), fraction of the swing by which the longest steps arrive horizontally (1: off)
  lead_from: 0.12          # m, steps up to this horizontal distance: plain quintic (lead 1)
  lead_to: 0.24            # m, steps from this distance on: lead_min

gait:                      # paper: stepping frequency 2.5 Hz, duty 0.55
  cycle_s: 0.4             # s, gait cycle T per leg
  duty: 0.55               # stance fraction: stance 0.22 s, swing 0.18 s
  start_s: 0.3             # s of standing before the first step
  first_leg: 1             # the leg lifting off at start_s: 0 left, 1 right
  load_force: 2.0          # N, a forward load sensed while standing starts the gait early (0: off; gait_scheduler.h)
  load_start_s: 0.1        # s, the start under such a load (left first, or away from a lateral load)

foot_placement:            # Raibert + capture point + integral (systems/controllers/foot_placement.h)
  k_v: 0.12                # s, velocity-error gain (capture point: 1/omega0 - T_st/2 ~ 0.09 s)
  k_i: 0.15                # (-), gain on the integrated velocity error (m)
  max_integral: 0.4        # m
  integral_band: 0.05      # m/s, the integrand (error low-passed over T/2) saturates at +-this
  lateral_offset: 0.12     # m, nominal lateral foot distance from the CoM
  min_width: 0.05          # m, feet never closer than this to the CoM laterally
  max_width: 0.28          # m, asks ~0.75 of the ground's friction 0.8 (foot_placement.h)
  max_width_slip: 0.135    # m, max_width once a stance foot slipped (slip: below)
  max_step: 0.20           # m, forward/backward from the predicted CoM (leg reach)
  freeze_after: 0.85       # fraction of the swing after which the target is held
  foot_radius: 0.022       # m
  touchdown_z: -0.002      # m, target height of the sphere bottom
  lip_prediction: true     # lateral: LIP prediction of the touch-down state and H-LIP orbit feedback
  k_ext: 1.0               # (-), targets shifted by k_ext f_ext z0 / (m g) (the estimated W_ext)
  ext_tau: 0.4             # s, tau_s: the low pass whose overlap with f_ext is the sustained part (0: all sustained)
  ext_transient: 0.05      # s, tau_t: expected decay of the rest, a push (0: ignored); foot_placement.h
  ext_shift_max: 0.01      # m, largest equilibrium shift of that push (what the swing can still follow)
  k_y: 0.30                # s, lateral gain on the predicted velocity error (deadbeat ~ coth(w T_sw)/w)

ground:                    # the ground plane from the stance feet (systems/controllers/ground_estimator.h)
  footholds: 4             # footholds in the plane fit (one per stance; 6 tilted the plane over a 1 cm step's edge)
  regularization: 0.01     # m^2, ridge weight on the slope (no slope along an axis the footholds do not span)
  max_gradient: 0.27       # |dz/dxy| clamp (15 deg)
  record_at: 0.25          # stance progress from which the foothold is taken
  still_speed: 0.05        # m/s, only from a foot slower than this (loaded, not slipping)
  tau: 0.1                 # s, low pass of the plane
  deadband: 0.004          # m, the plane's rise applies beyond this only (flat ground: the walk without the plane)

trunk:                     # eqs. 19-23 (systems/controllers/trunk_planner.h)
  com_height: -1           # m; <= 0: the CoM height of the initial stance
  kp_com: [0, 0, 300]      # 1/s^2 (horizontal CoM is steered by foot placement)
  kd_com: [4, 4, 30]       # 1/s
  kp_rot: [250, 250, 60]   # 1/s^2
  kd_rot: [25, 25, 12]     # 1/s
  q1: [5, 5, 50, 0.5, 0.5, 0.1]   # wrench weights [fx fy fz tx ty tz]
  q2: 0.0001               # force regularization
  mu: 0.6                  # friction used by the plan (ground: 0.8)
  fz_min: 2                # N
  fz_max: 250              # N
  ramp: 0.1                # fraction of stance for the Fz_max ramps
  sway_shift: 0.04         # m, the start's weight shift towards the first stance foot (systems/controllers/start_sway.h; 0 with sway_speed 0: off)
  sway_speed: 0.3          # m/s, towards that foot at the first lift-off
  sway_s: 0.25             # s, the sway's length, ending at the first lift-off
  kp_sway: 100             # 1/s^2
  kd_sway: 16              # 1/s

tasks:                     # eqs. 24-28 and KinWBC (systems/controllers/whole_body_planner.h)
  kp_rot: [250, 250, 60]
  kd_rot: [25, 25, 12]
  kp_com: [0, 0, 300]
  kd_com: [4, 4, 30]
  kp_swing: [900, 900, 900]
  kd_swing: [60, 60, 60]
  damping: 0.001           # lambda of the damped inverses
  kp_swing_fast: [6000, 6000, 6000]   # 1/s^2, swing gains at and above swing_fast_to (whole_body_planner.h)
  kd_swing_fast: [155, 155, 155]      # 1/s, critically damped (2 sqrt(kp))
  swing_fast_from: 0.5     # m/s of commanded |v_xy|: at or below it kp_swing, kd_swing exactly
  swing_fast_to: 1.0       # m/s: from here on the fast gains (blended linearly between)

torque_qp:                 # eq. 29 (systems/controllers/torque_qp.h)
  w1: [1, 1, 1, 1, 1, 1]   # floating-base wrench deviation
  w_force: 0.001           # dF regularization
  w2: [10, 10, 10, 10, 10, 10, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1]   # dq_ddot (base, joints)
  w_eps: 1000              # stance-foot acceleration slack
  w_eta: 10                # swing-foot slack
  mu: 0.6
  fz_max: 300              # N

joint_feedback:            # eqs. 30-31 (systems/controllers/joint_feedback.h)
  kp_stance: [20, 20, 20]  # N m/rad
  kd_stance: [0.8, 0.8, 0.8]   # N m s/rad
  kp_swing: [60, 60, 60]
  kd_swing: [0.5, 0.5, 0.5]   # low: a foot pinned by an early touch-down made 1.5 chatter
  chatter_threshold: 20    # (rad/s)^2: the rates' high-frequency power that shows an actuator delay (0: off)
  chatter_tau: 0.04        # s, its low pass
  chatter_arm_s: 2.5       # s, the guard watches the first 2.5 s (the first steps), then is disarmed
  chatter_scale: 0.35      # the swing gains' factor once chattering (0-2 ticks of delay walk)
  chatter_kd_stance_scale: 0.35  # the stance kd's factor once chattering
  chatter_scale_2: 0.2     # the swing gains' factor when the chatter persists (3 ticks of delay)
  chatter_persist_s: 0.03  # s above the threshold that makes it persistent

slip:                      # a sliding stance foot narrows the steps (systems/controllers/slip_detector.h)
  speed: 0.1               # m/s, single-support stance-foot speed that counts as slipping (0: off)
  vertical_speed: 0.05     # m/s, and slower than this vertically (sliding, not a foot bouncing off)
  settle: 0.1              # fraction of the stance at each end not watched (touch-down, lift-off)
  persist_s: 0.02          # s of uninterrupted slipping that latch it (a foot shoved by a 10 N lateral load from t = 0 slides ~18 ms)
  arm_s: 0.4               # s of walking watched: the first gait cycle (a push's recovery step may slide on any ground)
  ramp_s: 0                # s, the level's ramp to 1 (0: a step; foot_placement: max_width -> max_width_slip)
