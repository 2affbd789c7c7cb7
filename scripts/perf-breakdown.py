#!/usr/bin/env python3
# The profile tables of the README's "Performance" section from `perf script` output.
#   One controller tick by block:
#     perf record -F 4000 --call-graph dwarf,16384 -o tick.data build/tests/bench/bench_controller --benchmark_filter=BM_ControllerTick/reference:0
#     perf script -i tick.data -F time,ip,sym | scripts/perf-breakdown.py blocks RecordWalkStates RobotModelBlock:: TrunkPlanner:: WholeBodyPlanner:: KinWbc:: TorqueQp::
#     (the samples after the last one whose stack holds the first pattern, the set-up phase, each
#     given to the outermost frame matching one of the others; INNER=1: the innermost)
#   The closed loop by part (plant, controller, estimators, sensors, logging):
#     perf record -F 1000 --call-graph dwarf,16384 -o walk.data build/apps/braver run walk --speed 0.05 --duration 10 --out /tmp/w --observers proposed
#     perf script -i walk.data -F time,ip,sym | scripts/perf-breakdown.py loop
#     (the samples between the first and the last one whose stack holds Simulator::AdvanceTo)
# perf is Debian's linux-perf; neither the build nor the tests need it.
import collections
import os
import re
import sys

LOOP_GROUPS = [
    ('plant (Simbody, BraverPlant::Update)', r'BraverPlant::'),
    ('controller', r'RobotModelBlock::|GaitScheduler::|FootPlacement::|SwingTrajectory::|TrunkPlanner::|'
                   r'WholeBodyPlanner::|KinWbc::|TorqueQp::|JointFeedback::'),
    ('estimators', r'ProposedEstimator|BaseStateEstimator|InteractionForceEstimator|ComForceEstimator|'
                   r'ComTorqueEstimator|AngularAccelerationKf|MomentumObserver|LowLagEstimator|GaitNoiseCanceller|'
                   r'EstimatorFrontEnd|WrenchMux|LegKinematics|MovingAverage|LowPassFilter'),
    ('sensors', r'ImuModel::|JointEncoders::|GaussianNoise|NormalSampler'),
    ('logging', r'LogSink::'),
    ('disturbance sources', r'DisturbanceSource|PulseSource|SineSource'),
    ('stop conditions (fall, divergence)', r'AddFallDetector|RollPitchYaw'),
]


def read_samples(lines):
    """(time, frames leaf first) per sample of `perf script -F time,ip,sym`."""
    samples, cur = [], None
    for line in lines:
        line = line.rstrip('\n')
        if not line.strip():
            if cur:
                samples.append(cur)
            cur = None
        elif not line.startswith((' ', '\t')):
            m = re.search(r'(\d+\.\d+):', line)
            cur = (float(m.group(1)) if m else 0.0, [])
        elif cur is not None:
            parts = line.strip().split(' ', 1)
            if len(parts) == 2:
                cur[1].append(parts[1])
    if cur:
        samples.append(cur)
    return samples


def tabulate(samples, groups, other, innermost=False):
    count, total = collections.Counter(), 0
    for _, frames in samples:
        total += 1
        name = other
        for f in (reversed(frames) if innermost else frames):
            for label, pattern in groups:
                if re.search(pattern, f):
                    name = label  # the last match: outermost (or innermost) frame
        count[name] += 1
    print(f"samples: {total}")
    for k, v in count.most_common():
        print(f"| {k} | {100.0 * v / max(total, 1):.1f} % |")


def main():
    if len(sys.argv) < 2 or sys.argv[1] not in ('blocks', 'loop') or (sys.argv[1] == 'blocks' and len(sys.argv) < 4):
        sys.exit("usage: perf script ... | perf-breakdown.py blocks SETUP_PATTERN PATTERN... | loop")
    samples = read_samples(sys.stdin)
    if sys.argv[1] == 'blocks':
        setup = sys.argv[2]
        t0 = max([t for t, s in samples if any(setup in f for f in s)] or [0.0])
        tabulate([x for x in samples if x[0] > t0], [(p, p) for p in sys.argv[3:]],
                 'other (framework, benchmark loop)', bool(os.environ.get('INNER')))
    else:
        ts = [t for t, s in samples if any('Simulator::AdvanceTo' in f for f in s)]
        if not ts:
            sys.exit("no sample holds Simulator::AdvanceTo: record with --call-graph dwarf")
        tabulate([x for x in samples if min(ts) <= x[0] <= max(ts)], LOOP_GROUPS, 'framework (scheduler, ports, other)')


main()
