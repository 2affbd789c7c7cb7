# `run walk --compensation on --maf off`: the proposed estimator without its moving average
# (eq. 18), compensating.
extends: walk_compensated.yaml
description: "run walk --compensation on --maf off"
set:
  proposed: {moving_average: false}
