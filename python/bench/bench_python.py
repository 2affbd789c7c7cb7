"""Benchmarks of the Python module (run: ./braver python python/bench/bench_python.py [--repeats N]).

1. Closed-loop walking through braver.run_walk from Python against `braver run walk` with the
   same flags (a separate process that also writes log.csv and summary.json; run_walk is timed
   both without files and with out=DIR). Goal: within 5 %.
2. The cost of one Python block per tick: a 2 kHz (every base step) source feeding a C++ Gain,
   a Python pass-through block (one calc per tick), or a Python first-order filter (calc +
   update per tick); the per-tick difference to the C++ Gain is the Python block's cost.
Each figure: the median over the repeats and the spread (min .. max).
"""
import argparse
import json
import math
import os
import statistics
import subprocess
import sys
import tempfile
import time

import braver

ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
ap.add_argument("--repeats", type=int, default=5)
ap.add_argument("--duration", type=float, default=5.0, help="simulated seconds of each walk")
ap.add_argument("--ticks", type=int, default=20000, help="base steps of each Python-block run")
ap.add_argument("--exe", default=os.environ.get("BRAVER_EXE", os.path.join(os.path.dirname(__file__), "../../build/apps/braver")))
args = ap.parse_args()


def stats(xs):
    return "median %.4g, spread %.4g .. %.4g (n = %d)" % (statistics.median(xs), min(xs), max(xs), len(xs))


def timed(f):
    t = time.perf_counter()
    f()
    return time.perf_counter() - t


walk = dict(speed=0.1, duration=args.duration, disturbances=["force:y:sine:amp=10:period=2"])
flags = ["--speed", "0.1", "--duration", str(args.duration), "--disturbance", "force:y:sine:amp=10:period=2"]
cli, py, py_files, cli_loop, py_loop = [], [], [], [], []
with tempfile.TemporaryDirectory() as tmp:
    for r in range(args.repeats):  # interleaved, so that a load change affects all three alike
        cli.append(timed(lambda: subprocess.run([args.exe, "run", "walk", *flags, "--out", tmp + "/cli"],
                                                check=True, capture_output=True)))
        with open(tmp + "/cli/summary.json") as f:
            cli_loop.append(json.load(f)["wall_time_s"])
        py.append(timed(lambda: py_loop.append(braver.run_walk(**walk)[0]["wall_time_s"])))
        py_files.append(timed(lambda: braver.run_walk(out=tmp + "/py", **walk)))
print("walk of %.3g s simulated, wall time in s:" % args.duration)
print("  braver run walk (process)        " + stats(cli))
print("  braver.run_walk                  " + stats(py))
print("  braver.run_walk(out=DIR)         " + stats(py_files))
print("  stepping alone (summary wall_time_s): CLI " + stats(cli_loop))
print("                                       run_walk " + stats(py_loop))
print("  run_walk / CLI (medians)         %.4f; with files %.4f" % (statistics.median(py) / statistics.median(cli),
                                                                    statistics.median(py_files) / statistics.median(cli)))
print("  stepping alone, run_walk / CLI (medians) %.4f" % (statistics.median(py_loop) / statistics.median(cli_loop)))


class PassThrough(braver.LeafSystem):
    def __init__(self):
        super().__init__("block")
        self.declare_input("u", 1)
        self.declare_output("y", 1, lambda ctx: ctx.input("u"), feedthrough=["u"])


class FirstOrder(braver.LeafSystem):
    def __init__(self):
        super().__init__("block")
        self.g = math.exp(-2 * math.pi * 5.0 * 0.0005)
        self.declare_input("u", 1)
        self.declare_state("y", [0.0])
        self.declare_output("y", 1, self.calc, feedthrough=["u"])

    def calc(self, ctx):
        return self.g * ctx.state("y") + (1 - self.g) * ctx.input("u")

    def update(self, ctx):
        ctx.set_state("y", self.calc(ctx))


def per_tick(make_block):
    b = braver.DiagramBuilder("bench")
    b.add("SineSource", "source", size=1, amplitude=1.0, frequency_hz=1.0)
    make_block(b)
    b.connect("source.y", "block.u")
    sim = braver.Simulator(b.build())
    sim.initialize()
    return timed(lambda: sim.advance_to(args.ticks * 0.0005)) / args.ticks


cases = {"C++ Gain": lambda b: b.add("Gain", "block", size=1, k=1.0),
         "Python pass-through (calc)": lambda b: b.add_system(PassThrough()),
         "Python first-order filter (calc + update)": lambda b: b.add_system(FirstOrder())}
times = {name: [] for name in cases}
for r in range(args.repeats):
    for name, make in cases.items():
        times[name].append(per_tick(make) * 1e6)
print("one block per tick (%d ticks), microseconds per tick:" % args.ticks)
for name in cases:
    print("  %-42s %s" % (name, stats(times[name])))
for name in list(cases)[1:]:
    extra = [p - c for p, c in zip(times[name], times["C++ Gain"])]
    print("  cost of the %-30s %s us per tick" % (name + ":", stats(extra)))
sys.exit(0)
