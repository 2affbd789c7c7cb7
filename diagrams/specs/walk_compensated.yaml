# `run walk --compensation on`: the proposed estimate feeds the trunk planner's W_ext (eq. 21)
# and the foot placement.
extends: walk.yaml
description: "run walk --compensation on"
add_connections:
  - proposed.wrench -> controller.external_wrench
