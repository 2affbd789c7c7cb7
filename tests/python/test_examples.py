"""The examples in python/examples run (shortened) and print what they claim; they run through
scripts/python, the command behind `./braver python SCRIPT.py`."""
import os
import pathlib
import re
import subprocess

from conftest import REPO

BUILD = pathlib.Path(os.environ.get("PYTHONPATH", str(REPO / "build" / "python")).split(os.pathsep)[0]).parent


def run_example(name, *args):
    p = subprocess.run(["bash", str(REPO / "scripts" / "python"), str(BUILD), str(REPO / "python" / "examples" / name),
                        *map(str, args)], capture_output=True, text=True, timeout=300, env=dict(os.environ, MPLBACKEND="Agg"))
    assert p.returncode == 0, p.stderr
    return p.stdout


def test_fig5_estimates_follow_the_moving_averaged_truth(tmp_path):
    out = run_example("fig5_sine_force.py", "--out", tmp_path, "--duration", 4)
    assert (tmp_path / "fig5.png").stat().st_size > 20000
    rows = re.findall(r"fell (\w+); RMS of the truth ([\d.]+), of estimate - truth ([\d.]+), "
                      r"of estimate - moving-averaged truth ([\d.]+)", out)
    assert len(rows) == 2, out
    for fell, truth, err, err_delayed in rows:
        truth, err, err_delayed = float(truth), float(err), float(err_delayed)
        assert fell == "False"
        assert truth > 1.0  # a disturbance of amplitude 10 N / 2.5 N m
        # The estimate is the truth through the 0.4 s moving average (eq. 18), plus small errors:
        # well below the error against the undelayed truth (about 0.6 of its RMS, by design).
        assert err_delayed < 0.35 * truth, out
        assert err_delayed < 0.7 * err, out


def test_compare_observers_runs_a_loop_over_seeds():
    out = run_example("compare_observers.py", "--seeds", "1,2", "--duration", 4)
    m = re.search(r"the proposed estimator has the lower MSE in (\d) of (\d) seeds", out)
    assert m, out
    assert m.group(2) == "2" and m.group(1) == "2", out
    assert len(re.findall(r"seed \d: fell False", out)) == 2, out
