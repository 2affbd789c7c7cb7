"""The paper's Fig. 5: BRAVER walks at 0.1 m/s under a 10 N lateral sine force, then under a
2.5 N m roll torque (period 2 s); the proposed estimate against the truth. The estimator's
0.4 s moving average (eq. 18) delays it, so it is also compared with the truth through the same
moving average. Usage: fig5_sine_force.py [--out DIR] [--duration S]"""
import argparse
import pathlib

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import braver  # noqa: E402

ap = argparse.ArgumentParser(description=__doc__)
ap.add_argument("--out", default="out/fig5")
ap.add_argument("--duration", type=float, default=12.0)
args = ap.parse_args()
out = pathlib.Path(args.out)
out.mkdir(parents=True, exist_ok=True)
fig, axes = plt.subplots(2, 1, sharex=True, figsize=(8, 6))
cases = [("force:y:sine:amp=10:period=2", "f_ext_%s_y", "force y [N]"),
         ("torque:x:sine:amp=2.5:period=2", "tau_ext_%s_x", "torque x [N m]")]
for ax, (disturbance, column, label) in zip(axes, cases):
    summary, log = braver.run_walk(speed=0.1, duration=args.duration, disturbances=[disturbance])
    truth, estimate = log[column % "true"], log[column % "proposed"]
    window = 200  # 0.4 s at the 2 ms log period, the estimator's window
    delayed = np.convolve(truth, np.ones(window) / window)[:len(truth)]
    after = log["t"] >= 2.0
    rms = lambda x: float(np.sqrt(np.mean(x[after] ** 2)))  # noqa: E731
    print("%s: fell %s; RMS of the truth %.3f, of estimate - truth %.3f, of estimate - moving-averaged truth %.3f"
          % (disturbance, summary["fell"], rms(truth), rms(estimate - truth), rms(estimate - delayed)))
    ax.plot(log["t"], truth, "k", label="truth")
    ax.plot(log["t"], estimate, label="proposed")
    ax.plot(log["t"], delayed, "--", label="truth, 0.4 s moving average")
    ax.set_ylabel(label)
    ax.legend(loc="upper right")
axes[-1].set_xlabel("t [s]")
fig.savefig(out / "fig5.png", dpi=100)
print("wrote", out / "fig5.png")
