# `run walk --state estimated`: the controller reads the base state estimate (IMU + leg
# odometry) instead of the truth, and the observers share the controller's model at it.
extends: walk.yaml
description: "run walk --state estimated"
remove_systems: [observer_model]
remove_connections:
  - plant.state -> controller.state
add_connections:
  - base_state_estimator.state -> controller.state
  - controller.model -> proposed.model
