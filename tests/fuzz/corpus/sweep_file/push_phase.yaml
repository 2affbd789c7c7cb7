# Forward pushes of one impulse (6 N s) in three shapes (short and strong to long and weak: a
# zip group moves amp and width together) at four instants of one gait cycle (0.4 s), with
# compensation off and on; the pulse is a templated flag value (README section "Sweeps"):
#   ./braver sweep diagrams/sweeps/push_phase.yaml --out out/sweep-push --jobs 2
# 3 shapes x 4 starts x 2 = 24 points. `braver sweep push-map` is the full map.
scenario: walk
flags:
  --duration: 8
  --speed: 0.1
  --disturbance: "force:x:pulse:amp={amp}:start={start}:duration={width}"
axes:
  - {name: amp, values: [120, 60, 30]}          # N
  - {name: width, values: [0.05, 0.1, 0.2]}     # s: amp x width = 6 N s
  - {name: start, from: 4.3, to: 4.6, count: 4} # s, a quarter cycle apart
  - {flag: --compensation, values: ["off", "on"]}
zip: [[amp, width]]
