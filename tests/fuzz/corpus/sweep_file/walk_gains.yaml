# A sweep over a `run walk` flag, a controller-config key and seeds (README section "Sweeps"):
#   ./braver sweep diagrams/sweeps/walk_gains.yaml --out out/sweep-gains
# 3 speeds x 3 foot-placement gains x 2 seeds = 18 points of a 6 s walk with gyro noise; each
# point's config file sets foot_placement.k_v over the shipped defaults.
scenario: walk
flags:
  --duration: 6
  --gyro-noise: 0.05
  --disturbance: "force:y:sine:amp=5:period=2:start=2"
axes:
  - {flag: --speed, values: [0, 0.1, 0.2]}
  - {config: foot_placement.k_v, from: 0.08, to: 0.16, count: 3}
  - {flag: --seed, seeds: 2}
