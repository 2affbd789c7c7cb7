#!/usr/bin/env python3
# Shares of the closed loop by part (plant, controller, estimators, sensors, logging) from a perf profile:
#   perf record -F 1000 --call-graph dwarf,16384 -o walk.data build/apps/braver run walk --speed 0.05 --duration 10 --out /tmp/w --observers proposed
#   perf script -i walk.data -F time,ip,sym | scripts/perf-loop-parts.py
# Samples between the first and the last one whose stack holds Simulator::AdvanceTo, each given
# to a group by the outermost matching frame.
import sys, re, collections
groups = [
  ('plant (Simbody, BraverPlant::Update)', r'BraverPlant::'),
  ('controller', r'RobotModelBlock::|GaitScheduler::|FootPlacement::|SwingTrajectory::|TrunkPlanner::|WholeBodyPlanner::|KinWbc::|TorqueQp::|JointFeedback::'),
  ('estimators', r'ProposedEstimator|BaseStateEstimator|InteractionForceEstimator|ComForceEstimator|ComTorqueEstimator|AngularAccelerationKf|MomentumObserver|LowLagEstimator|GaitNoiseCanceller|EstimatorFrontEnd|WrenchMux|LegKinematics|MovingAverage|LowPassFilter'),
  ('sensors', r'ImuModel::|JointEncoders::|GaussianNoise|NormalSampler'),
  ('logging', r'LogSink::'),
  ('disturbance sources', r'DisturbanceSource|PulseSource|SineSource'),
  ('stop conditions (fall, divergence)', r'AddFallDetector|RollPitchYaw'),
]
samples = []; cur = None
for line in sys.stdin:
    line = line.rstrip('\n')
    if not line.strip():
        if cur: samples.append(cur)
        cur = None; continue
    if not line.startswith((' ', '\t')):
        m = re.search(r'(\d+\.\d+):', line); cur = (float(m.group(1)) if m else 0.0, [])
    elif cur is not None:
        p = line.strip().split(' ', 1)
        if len(p) == 2: cur[1].append(p[1])
if cur: samples.append(cur)
ts = [t for t, s in samples if any('Simulator::AdvanceTo' in f for f in s)]
t0, t1 = min(ts), max(ts)
cnt = collections.Counter(); tot = 0
for t, s in samples:
    if t < t0 or t > t1: continue
    tot += 1; name = 'framework (scheduler, ports, other)'
    for f in s:
        for g, p in groups:
            if re.search(p, f): name = g
    cnt[name] += 1
print(f"samples in the loop: {tot}")
for k, v in cnt.most_common(): print(f"| {k} | {100.0*v/tot:.1f} % |")
