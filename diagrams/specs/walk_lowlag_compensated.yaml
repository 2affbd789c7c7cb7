# `run walk --estimator lowlag --compensation on`: the low-lag estimator (beyond the paper)
# logged beside the proposed one, its estimate compensated.
extends: walk.yaml
description: "run walk --estimator lowlag --compensation on"
add_systems:
  - {name: lowlag, type: LowLagObserver, period: 0.002, gait_cycle: 0.4}
remove_connections:
  - proposed.wrench -> controller.load
add_connections:
  - observer_model.model -> lowlag.model
  - controller.tau -> lowlag.tau
  - controller.gait -> lowlag.gait
  - imu.sample -> lowlag.imu
  - lowlag.wrench -> controller.load
  - lowlag.wrench -> controller.external_wrench
  - lowlag.f_ext -> log.f_lowlag
  - lowlag.tau_ext -> log.tau_lowlag
  - lowlag.f_ext_health -> log.health_lowlag
add_channels:
  - system: log
    after: grf_est
    channels:
      - {name: f_lowlag, size: 3, columns: [f_ext_lowlag_x, f_ext_lowlag_y, f_ext_lowlag_z], units: N}
      - {name: tau_lowlag, size: 3, columns: [tau_ext_lowlag_x, tau_ext_lowlag_y, tau_ext_lowlag_z], units: N m}
      - {name: health_lowlag, type: EstimatorHealth, columns: [lowlag_valid, lowlag_bad_samples, lowlag_singular]}
