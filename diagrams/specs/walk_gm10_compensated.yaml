# `run walk --estimator gm:10 --compensation on`: the GM observer's estimate compensated.
extends: walk_gm10.yaml
description: "run walk --estimator gm:10 --compensation on"
add_connections:
  - gm10.wrench -> controller.external_wrench
