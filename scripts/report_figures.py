#!/usr/bin/python3
"""Draws the reproduction report's plots in the paper's layouts from the parts' logs.

usage: report_figures.py RUNS_DIR OUT_DIR FIGURE...
RUNS_DIR holds the parts' folders (fig5-force, fig5-torque, fig6, table1-a, drag/<variant>,
box/<variant>, push), each with a log.csv written by braver. Each FIGURE is the name of a
function below, as the experiment registry names it (reports/paper_experiments.cc: fig5, fig6,
fig7, fig8, fig10, fig12), which writes OUT_DIR/<name>.png; a part whose log is missing is
skipped with a message.
Truth: black dashed; the paper's proposed estimator: red; GM observers: blue; others: green.
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def read_log(path, wanted_prefixes=None):
    """The log's columns (name without unit -> numpy array), only those starting with a prefix."""
    with open(path, newline="") as f:
        header = [h.split(" [")[0] for h in next(csv.reader(f))]
    keep = [i for i, h in enumerate(header)
            if wanted_prefixes is None or h == "t" or any(h.startswith(p) for p in wanted_prefixes)]
    data = np.loadtxt(path, delimiter=",", skiprows=1, usecols=keep, ndmin=2)
    return {header[i]: data[:, k] for k, i in enumerate(keep)}


def observers(cols, pattern):
    """Observer names present for a column pattern such as 'tau_ext_%s_x', the proposed first."""
    pre, post = pattern.split("%s")
    names = [c[len(pre):len(c) - len(post)] for c in cols if c.startswith(pre) and c.endswith(post)]
    names = [n for n in names if n != "true"]
    return sorted(names, key=lambda n: (n != "proposed", not n.startswith("gm"), n))


def colour(name):
    return "tab:red" if name == "proposed" else ("tab:blue" if name.startswith("gm") else "tab:green")


def panel(ax, cols, pattern, names, title, unit):
    t = cols["t"]
    ax.plot(t, cols[pattern.replace("%s", "true")], "k--", lw=1.2, label="truth")
    for n in names:
        ax.plot(t, cols[pattern.replace("%s", n)], color=colour(n), lw=0.9, label=n)
    ax.set_title(title, fontsize=9)
    ax.set_ylabel(unit, fontsize=8)
    ax.grid(alpha=0.3)
    ax.tick_params(labelsize=7)
    ax.legend(fontsize=7, loc="upper right")


def log_of(runs, part):
    path = os.path.join(runs, part, "log.csv")
    if not os.path.exists(path):
        print(f"report_figures: no {path}; its plot is skipped", file=sys.stderr)
        return None
    return path


def fig5(runs, out):
    paths = [log_of(runs, "fig5-force"), log_of(runs, "fig5-torque")]
    if None in paths:
        return
    fig, axes = plt.subplots(2, 1, figsize=(8, 5.5), sharex=True)
    for ax, path, pattern, title, unit in zip(axes, paths, ["f_ext_%s_y", "tau_ext_%s_x"],
                                              ["(a) force along y: 10 N sine, T = 2 s", "(b) roll torque: 2.5 N m sine, T = 2 s"],
                                              ["f_ext,y (N)", "tau_ext,x (N m)"]):
        cols = read_log(path, ["f_ext_", "tau_ext_"])
        names = [n for n in observers(cols, pattern) if not n.startswith("gm")]
        panel(ax, cols, pattern, names, title, unit)
    axes[-1].set_xlabel("t (s)")
    fig.suptitle("Fig. 5: estimation of the disturbance by the proposed estimator", fontsize=10)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "fig5.png"), dpi=110)
    plt.close(fig)


def grid(path, pattern, gm_order, title, out_file, unit):
    cols = read_log(path, ["tau_ext_", "f_ext_"])
    present = observers(cols, pattern)
    order = [g for g in gm_order if g in present] + ["proposed"]
    extra = [n for n in present if n not in order]
    fig, axes = plt.subplots(2, 3, figsize=(11, 5.5), sharex=True, sharey=True)
    for k, (ax, n) in enumerate(zip(axes.flat, order)):
        label = f"({'abcdef'[k]}) " + (f"GM {n[2:]} Hz" if n.startswith("gm") else "proposed (MAF, 500 Hz)")
        panel(ax, cols, pattern, [n] + (extra if n == "proposed" else []), label, unit if k % 3 == 0 else "")
    for ax in axes[-1]:
        ax.set_xlabel("t (s)")
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    fig.savefig(out_file, dpi=110)
    plt.close(fig)


def fig6(runs, out):
    path = log_of(runs, "fig6")
    if path:
        grid(path, "tau_ext_%s_x", ["gm100", "gm10", "gm5", "gm1", "gm0.1"],
             "Fig. 6: first-order filters (a-e) against the moving average (f), roll torque, no sensor noise",
             os.path.join(out, "fig6.png"), "tau_ext,x (N m)")


def fig7(runs, out):
    path = log_of(runs, "table1-a")
    if path:
        grid(path, "tau_ext_%s_x", ["gm200", "gm100", "gm50", "gm15", "gm5"],
             "Fig. 7: the observers under eq. 32 gyro noise (1 rad/s), roll torque, one seeded run",
             os.path.join(out, "fig7.png"), "tau_ext,x (N m)")


def load_figure(runs, out, part, name, title, rows):
    folder = os.path.join(runs, part)
    found = sorted(os.listdir(folder)) if os.path.isdir(folder) else []
    variants = [v for v in found if v.startswith("gm")] + (["proposed"] if found else []) + \
        [v for v in found if v not in ("off", "proposed") and not v.startswith("gm") and os.path.isdir(os.path.join(folder, v))]
    paths = [log_of(runs, os.path.join(part, v)) for v in variants]
    if not variants or None in paths:
        return
    fig, axes = plt.subplots(len(rows), len(variants), figsize=(10, 2.2 * len(rows)), sharex=True, squeeze=False)
    wanted = sorted({c.split("%s")[0] for columns, _ in rows for c in columns})
    for j, (v, path) in enumerate(zip(variants, paths)):
        cols = read_log(path, wanted)
        for i, (columns, unit) in enumerate(rows):
            ax = axes[i][j]
            for c in columns:
                if c.endswith("_true_x") or c.endswith("_true_y") or c.endswith("_true_z"):
                    ax.plot(cols["t"], cols[c], "k--", lw=1.1, label="truth")
                else:
                    col = c.replace("%s", v)
                    if col in cols:
                        ax.plot(cols["t"], cols[col], lw=0.9, label=col)
            ax.set_ylabel(unit, fontsize=8)
            ax.grid(alpha=0.3)
            ax.tick_params(labelsize=7)
            ax.legend(fontsize=7, loc="upper right")
        axes[0][j].set_title(f"({'abcd'[j]}) compensation by {v}", fontsize=9)
        axes[-1][j].set_xlabel("t (s)")
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    fig.savefig(os.path.join(out, name), dpi=110)
    plt.close(fig)


def fig8(runs, out):
    load_figure(runs, out, "drag", "fig8.png", "Fig. 8: dragging a 7 kg load: estimates, pitch and CoM",
                [(["f_ext_true_x", "f_ext_%s_x"], "f_ext,x (N)"), (["tau_ext_true_y", "tau_ext_%s_y"], "tau_ext,y (N m)"),
                 (["pitch"], "pitch (rad)"), (["base_x", "com_des_x"], "x (m)")])


def fig10(runs, out):
    load_figure(runs, out, "box", "fig10.png", "Fig. 10: a 2 kg box on the head: estimated force and torque, attitude",
                [(["f_ext_true_z", "f_ext_%s_z"], "f_ext,z (N)"), (["tau_ext_true_x", "tau_ext_%s_x"], "tau_ext,x (N m)"),
                 (["tau_ext_true_y", "tau_ext_%s_y"], "tau_ext,y (N m)"), (["roll", "pitch"], "angle (rad)")])


def fig12(runs, out):
    path = log_of(runs, "push")
    if not path:
        return
    cols = read_log(path, ["dist_fx", "pitch", "base_vx"])
    pushed = np.nonzero(cols["dist_fx"] != 0)[0]
    start = cols["t"][pushed[0]] if len(pushed) else 0.0
    fig, axes = plt.subplots(3, 1, figsize=(8, 6), sharex=True)
    for ax, c, unit in zip(axes, ["dist_fx", "pitch", "base_vx"], ["push force (N)", "pitch (rad)", "v_x (m/s)"]):
        ax.plot(cols["t"], cols[c], lw=1.0)
        ax.set_ylabel(unit, fontsize=8)
        ax.grid(alpha=0.3)
        ax.set_xlim(max(0.0, start - 1.5), cols["t"][-1])
    axes[-1].set_xlabel("t (s)")
    fig.suptitle(f"Fig. 12: a 75 N, 0.1 s forward push at {start:.1f} s while walking", fontsize=10)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "fig12.png"), dpi=110)
    plt.close(fig)


def main(argv):
    if len(argv) < 3:
        print(__doc__, file=sys.stderr)
        return 2
    runs, out, names = argv[1], argv[2], argv[3:]
    unknown = [n for n in names if not callable(globals().get(n)) or n in ("main", "read_log", "observers")]
    if unknown:
        print(f"report_figures.py: unknown figure(s) {', '.join(unknown)}", file=sys.stderr)
        return 2
    os.makedirs(out, exist_ok=True)
    for n in names:
        globals()[n](runs, out)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
