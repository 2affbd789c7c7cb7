#!/usr/bin/env python3
"""Plots of `braver sweep push-map`: plot_push_map.py DIR

Reads DIR/envelope.csv (direction_deg, phase, max_impulse_survived_ns, ...) and DIR/push_map.csv
(direction_deg, impulse_ns, phase, survived, recovery_s, ...); writes
  DIR/envelope.png             polar: largest impulse survived (N s) against the push direction,
                               one curve per gait phase, and the minimum over the phases
  DIR/heatmap_<direction>.png  impulse x phase, colour = recovery time (s), X = fell
Needs Debian's matplotlib for /usr/bin/python3."""
import csv
import math
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def main(out):
    env = rows(out + "/envelope.csv")
    by_phase = defaultdict(dict)
    for r in env:
        by_phase[float(r["phase"])][float(r["direction_deg"])] = float(r["max_impulse_survived_ns"])
    dirs = sorted({float(r["direction_deg"]) for r in env})
    fig = plt.figure(figsize=(6, 6))
    ax = fig.add_subplot(projection="polar")
    closed = [math.radians(d) for d in dirs] + [math.radians(dirs[0])]
    for phase, m in sorted(by_phase.items()):
        ax.plot(closed, [m[d] for d in dirs] + [m[dirs[0]]], lw=0.8, alpha=0.6, label="phase %g" % phase)
    low = [min(by_phase[p][d] for p in by_phase) for d in dirs]
    ax.plot(closed, low + [low[0]], "k-", lw=2.5, label="min over phases")
    ax.set_title("largest impulse survived, N s (0 deg = forward, 90 deg = left)")
    ax.legend(loc="lower left", bbox_to_anchor=(-0.15, -0.15), fontsize=7, ncol=3)
    fig.savefig(out + "/envelope.png", dpi=110, bbox_inches="tight")
    plt.close(fig)

    pts = rows(out + "/push_map.csv")
    for d in dirs:
        sel = [r for r in pts if float(r["direction_deg"]) == d]
        imps = sorted({float(r["impulse_ns"]) for r in sel})
        phs = sorted({float(r["phase"]) for r in sel})
        grid = [[math.nan] * len(phs) for _ in imps]
        fig, ax = plt.subplots(figsize=(6, 4))
        for r in sel:
            i, k = imps.index(float(r["impulse_ns"])), phs.index(float(r["phase"]))
            if r["survived"] == "1":
                rec = float(r["recovery_s"]) if r["recovery_s"] else -1.0
                grid[i][k] = rec if rec >= 0 else math.nan
                if rec < 0:
                    ax.text(k, i, "?", ha="center", va="center", color="gray")
            else:
                ax.text(k, i, "X", ha="center", va="center", color="red", fontweight="bold")
        im = ax.imshow(grid, origin="lower", aspect="auto", cmap="viridis")
        fig.colorbar(im, ax=ax, label="recovery time, s (X fell, ? not recovered)")
        ax.set_xticks(range(len(phs)), ["%g" % p for p in phs])
        ax.set_yticks(range(len(imps)), ["%g" % j for j in imps])
        ax.set_xlabel("gait phase of the push start")
        ax.set_ylabel("impulse, N s")
        ax.set_title("push direction %g deg" % d)
        fig.savefig(out + "/heatmap_%g.png" % d, dpi=100, bbox_inches="tight")
        plt.close(fig)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: plot_push_map.py DIR")
    main(sys.argv[1])
