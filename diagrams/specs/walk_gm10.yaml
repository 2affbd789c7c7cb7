# `run walk --estimator gm --gm-cutoff 10`: the GM baseline (Sec. I, IV) at 10 Hz logged beside
# the proposed estimator; its estimate is the one the gait's start senses (compensation off).
extends: walk.yaml
description: "run walk --estimator gm:10"
add_systems:
  - {name: gm10, type: GmObserver, cutoff_hz: 10, period: 0.002}
remove_connections:
  - proposed.wrench -> controller.load
add_connections:
  - observer_model.model -> gm10.model
  - controller.tau -> gm10.tau
  - controller.gait -> gm10.gait
  - gm10.wrench -> controller.load
  - gm10.f_ext -> log.f_gm10
  - gm10.tau_ext -> log.tau_gm10
  - gm10.observer_health -> log.health_gm10
add_channels:
  - system: log
    after: grf_est
    channels:
      - {name: f_gm10, size: 3, columns: [f_ext_gm10_x, f_ext_gm10_y, f_ext_gm10_z], units: N}
      - {name: tau_gm10, size: 3, columns: [tau_ext_gm10_x, tau_ext_gm10_y, tau_ext_gm10_z], units: N m}
      - {name: health_gm10, type: EstimatorHealth, columns: [gm10_valid, gm10_bad_samples, gm10_singular]}
