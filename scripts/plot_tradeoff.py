#!/usr/bin/python3
"""The observers' lag-against-noise trade-off from two `braver run observers` tables.

usage: plot_tradeoff.py NOISELESS/table.csv NOISY/table.csv OUT.png [--title TITLE]
One point per observer present in both tables: x = its RMSE without sensor noise, y = its RMSE
under the noisy table's gyro noise (RMSE = sqrt of the table's mse_mean, the mean over runs);
both axes logarithmic. Lower left is better on both counts.
"""
import csv
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows or "observer" not in rows[0] or "mse_mean" not in rows[0]:
        raise SystemExit(f"plot_tradeoff: {path} is not a run observers table.csv (columns observer, mse_mean)")
    return {r["observer"]: math.sqrt(float(r["mse_mean"])) for r in rows}


def main(argv):
    title = "observers: error without noise against error under gyro noise"
    if "--title" in argv:
        i = argv.index("--title")
        title = argv[i + 1]
        argv = argv[:i] + argv[i + 2:]
    if len(argv) != 4:
        print(__doc__, file=sys.stderr)
        return 2
    quiet, noisy = read(argv[1]), read(argv[2])
    names = [n for n in quiet if n in noisy]
    if not names:
        raise SystemExit("plot_tradeoff: the two tables have no observer in common")
    fig, ax = plt.subplots(figsize=(7, 5))
    for n in names:
        gm = n.startswith("gm")
        ax.scatter(quiet[n], noisy[n], marker="o" if gm else "*", s=40 if gm else 160,
                   color="tab:blue" if gm else ("tab:red" if n == "lowlag" else "tab:green"), zorder=3)
        ax.annotate(n if not gm else "GM " + n[2:] + " Hz", (quiet[n], noisy[n]), textcoords="offset points", xytext=(6, 4))
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("RMSE without sensor noise")
    ax.set_ylabel("RMSE under gyro noise")
    ax.set_title(title)
    ax.grid(True, which="both", alpha=0.3)
    fig.tight_layout()
    fig.savefig(argv[3], dpi=110)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
