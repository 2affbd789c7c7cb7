"""Two observers in a loop over seeds (the paper's Sec. IV-C, eq. 32-33): BRAVER walks under a
2.5 N m roll torque sine with white gyro noise (1 rad/s), the proposed estimator and the GM
observer at 10 Hz side by side; the MSE of each roll-torque estimate against the truth after
t = 2 s, per seed. Usage: compare_observers.py [--seeds 1,2,3] [--duration S] [--gyro-noise R]"""
import argparse

import numpy as np

import braver

ap = argparse.ArgumentParser(description=__doc__)
ap.add_argument("--seeds", default="1,2,3")
ap.add_argument("--duration", type=float, default=8.0)
ap.add_argument("--gyro-noise", type=float, default=1.0)
args = ap.parse_args()
observers = {"proposed": "proposed", "gm10": "gm:10"}
mse = {name: [] for name in observers}
for seed in [int(s) for s in args.seeds.split(",")]:
    summary, log = braver.run_walk(speed=0.1, duration=args.duration, seed=seed, gyro_noise=args.gyro_noise,
                                   disturbances=["torque:x:sine:amp=2.5:period=2"], observers=list(observers.values()))
    after = log["t"] >= 2.0
    for name in observers:
        err = log["tau_ext_%s_x" % name][after] - log["tau_ext_true_x"][after]
        mse[name].append(float(np.mean(err ** 2)))
    print("seed %d: fell %s; MSE (N m)^2: %s" % (seed, summary["fell"],
          ", ".join("%s %.4g" % (n, mse[n][-1]) for n in observers)))
for name in observers:
    print("%-9s mean MSE %.4g (N m)^2, variance %.4g over %d seeds" % (name, np.mean(mse[name]), np.var(mse[name]), len(mse[name])))
wins = sum(p < g for p, g in zip(mse["proposed"], mse["gm10"]))
print("the proposed estimator has the lower MSE in %d of %d seeds" % (wins, len(mse["proposed"])))
