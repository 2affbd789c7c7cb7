#!/usr/bin/python3
"""Plots columns of a braver log.csv against time into a PNG.

usage: plot_log.py LOG.csv OUT.png PANEL [PANEL ...] [--title TITLE]
A PANEL is a comma-separated list of column names (without units) drawn in one subplot,
e.g. "clean,noisy,lowpass,moving_average". Header cells are "name [unit]" or "name".
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(argv):
    if len(argv) < 4:
        print(__doc__, file=sys.stderr)
        return 2
    title = None
    if "--title" in argv:
        i = argv.index("--title")
        title = argv[i + 1]
        argv = argv[:i] + argv[i + 2:]
    log, out, panels = argv[1], argv[2], [p.split(",") for p in argv[3:]]
    with open(log, newline="") as f:
        rows = list(csv.reader(f))
    header = rows[0]
    names = [h.split(" [")[0] for h in header]
    units = {n: (h.split(" [")[1].rstrip("]") if " [" in h else "") for n, h in zip(names, header)}
    data = {n: [float(r[i]) for r in rows[1:]] for i, n in enumerate(names)}
    fig, axes = plt.subplots(len(panels), 1, figsize=(10, 2.6 * len(panels)), sharex=True, squeeze=False)
    for ax, cols in zip(axes[:, 0], panels):
        for c in cols:
            if c not in data:
                print(f"plot_log.py: no column '{c}' in {log}; columns: {', '.join(names)}", file=sys.stderr)
                return 2
            ax.plot(data["t"], data[c], label=c, linewidth=0.9)
        unit = units.get(cols[0], "")
        ax.set_ylabel(f"[{unit}]" if unit else "")
        ax.grid(True, alpha=0.3)
        ax.legend(loc="upper right", fontsize=8)
    axes[-1, 0].set_xlabel("t [s]")
    if title:
        fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
