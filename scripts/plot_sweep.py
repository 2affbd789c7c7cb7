#!/usr/bin/env python3
"""Plots of a `braver sweep`: plot_sweep.py DIR

Reads DIR/results.csv (point, id, the axes, status, exit_status, the summary.json fields, ...)
and writes, for every axis that takes two values or more, DIR/plot_<axis>.png: the share of the
points that walked to the end (status ok) against the axis value, and the walk's summary metrics
(speed, drift, tilt, height, QP failures, and any other numeric summary field that varies) against
it; each point a dot (a red cross where the point fell), the mean over the other axes a line.
Axis values that are not numbers are placed evenly, in sweep order. Nothing is written for a sweep
with a single point or without axes. Needs Debian's matplotlib for /usr/bin/python3."""
import csv
import math
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

# Summary fields shown first, with their units; then any other numeric field that varies.
KNOWN = [
    ("mean_speed_x", "mean speed x (m/s)"),
    ("drift_x_m", "drift x (m)"),
    ("lateral_drift_m", "lateral drift (m)"),
    ("yaw_drift_rad", "yaw drift (rad)"),
    ("max_abs_roll", "max |roll| (rad)"),
    ("max_abs_pitch", "max |pitch| (rad)"),
    ("height_min", "min height (m)"),
    ("height_max", "max height (m)"),
    ("qp_failures", "QP failures"),
]
SKIP = {"point", "exit_status", "duration_s", "wall_time_s", "realtime_factor", "point_wall_s", "fall_time_s",
        "height_initial"}
MAX_PANELS = 9


def number(s):
    try:
        x = float(s)
    except ValueError:
        return None
    return x if math.isfinite(x) else None


def main(out):
    with open(out + "/results.csv", newline="") as f:
        reader = csv.reader(f)
        header = next(reader)
        rows = [dict(zip(header, r)) for r in reader]
    if len(rows) < 2 or "status" not in header:
        return
    axes = header[2:header.index("status")]
    summary = header[header.index("exit_status") + 1:]
    numeric = []
    for name in summary:
        if name in SKIP:
            continue
        vals = [number(r.get(name, "")) for r in rows]
        got = [v for v in vals if v is not None]
        if len(got) >= 2 and max(got) > min(got):
            numeric.append(name)
    labels = dict(KNOWN)
    metrics = [k for k, _ in KNOWN if k in numeric] + [k for k in numeric if k not in labels]
    metrics = metrics[:MAX_PANELS - 1]
    for axis in axes:
        values = []
        for r in rows:
            if r[axis] not in values:
                values.append(r[axis])
        if len(values) < 2:
            continue
        nums = [number(v) for v in values]
        pos = {v: (n if all(x is not None for x in nums) else i) for i, (v, n) in enumerate(zip(values, nums))}
        panels = ["survival"] + metrics
        cols = min(3, len(panels))
        nrows = (len(panels) + cols - 1) // cols
        fig, axs = plt.subplots(nrows, cols, figsize=(4.2 * cols, 3.0 * nrows), squeeze=False)
        xs = [pos[v] for v in values]
        for i, name in enumerate(panels):
            ax = axs[i // cols][i % cols]
            if name == "survival":
                share = [sum(r["status"] == "ok" for r in rows if r[axis] == v) /
                         max(1, sum(r[axis] == v for r in rows)) for v in values]
                ax.plot(xs, share, "o-", color="tab:green")
                ax.set_ylim(-0.05, 1.05)
                ax.set_ylabel("share walked to the end")
            else:
                mean = []
                for v in values:
                    pts = [(number(r.get(name, "")), r["status"]) for r in rows if r[axis] == v]
                    ok = [y for y, _ in pts if y is not None]
                    for y, st in pts:
                        if y is None:
                            continue
                        ax.plot(pos[v], y, "x" if st == "fell" else ".",
                                color="tab:red" if st == "fell" else "tab:blue", alpha=0.6)
                    mean.append(sum(ok) / len(ok) if ok else float("nan"))
                ax.plot(xs, mean, "-", color="black", lw=1)
                ax.set_ylabel(labels.get(name, name))
            ax.set_xlabel(axis)
            if any(n is None for n in nums):
                ax.set_xticks(xs)
                ax.set_xticklabels(values, rotation=30, ha="right", fontsize=7)
            ax.grid(alpha=0.3)
        for j in range(len(panels), nrows * cols):
            axs[j // cols][j % cols].axis("off")
        fig.suptitle("sweep %s: %d points against %s (dots: points, red x: fell, line: mean)" % (out, len(rows), axis),
                     fontsize=9)
        fig.tight_layout()
        fig.savefig("%s/plot_%s.png" % (out, re.sub(r"[^A-Za-z0-9_.-]", "_", axis)), dpi=90)
        plt.close(fig)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: plot_sweep.py DIR (a braver sweep folder with results.csv)")
    main(sys.argv[1])
