#!/usr/bin/env python3
# Per-block shares of one controller tick from a perf profile (README "Performance"):
#   perf record -F 4000 --call-graph dwarf,16384 -o tick.data build/tests/bench/bench_controller --benchmark_filter=BM_ControllerTick/reference:0
#   perf script -i tick.data -F time,ip,sym | scripts/perf-blocks.py RecordWalkStates RobotModelBlock:: TrunkPlanner:: WholeBodyPlanner:: KinWbc:: TorqueQp::
# Samples after the last one whose stack holds the first argument (the set-up phase) are each
# given to the outermost frame matching one of the other arguments (INNER=1: the innermost).
import sys, re, collections
skip = sys.argv[1]; blocks = sys.argv[2:]
samples = []  # (time, stack)
cur = None
for line in sys.stdin:
    line = line.rstrip('\n')
    if not line.strip():
        if cur: samples.append(cur)
        cur = None; continue
    if not line.startswith((' ', '\t')):
        m = re.search(r'(\d+\.\d+):', line)
        cur = (float(m.group(1)) if m else 0.0, [])
    elif cur is not None:
        parts = line.strip().split(' ', 1)
        if len(parts) == 2: cur[1].append(parts[1])
if cur: samples.append(cur)
t0 = max([t for t, s in samples if any(skip in f for f in s)] or [0.0])
cnt = collections.Counter(); tot = 0
for t, s in samples:
    if t <= t0: continue
    tot += 1
    name = 'other (framework, benchmark loop)'
    import os
    frames = s if not os.environ.get('INNER') else list(reversed(s))
    for f in frames:
        for b in blocks:
            if re.search(b, f): name = b
    cnt[name] += 1
print(f"samples after set-up: {tot}")
for k, v in cnt.most_common(): print(f"| {k} | {100.0*v/tot:.1f} % |")
