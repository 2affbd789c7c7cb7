# The push grid of the README's low-lag section: 0.1 s pushes of +-30 ... 70 N, forward (x) and
# lateral (y), at four instants a quarter of the 0.4 s gait cycle apart, walking at 0.05 m/s with
# compensation on, by the proposed and by the low-lag estimator (2 x 2 x 10 x 4 = 160 points):
#   ./braver sweep diagrams/sweeps/push_grid.yaml --out out/push-grid --jobs 2
#   scripts/push-grid-table out/push-grid/results.csv     (the README's table and the counts)
# Each point is one `run walk`; push_recovery_s is -1 when it fell or did not recover in the log.
scenario: walk
flags:
  --speed: 0.05
  --duration: 9
  --compensation: "on"
  --disturbance: "force:{dir}:pulse:amp={amp}:start={start}:duration=0.1"
axes:
  - {flag: --estimator, values: [proposed, lowlag]}
  - {name: dir, values: [x, y]}
  - {name: amp, values: [30, -30, 40, -40, 50, -50, 60, -60, 70, -70]}  # N
  - {name: start, values: [5.0, 5.1, 5.2, 5.3]}                         # s
table: [push_recovery_s]
