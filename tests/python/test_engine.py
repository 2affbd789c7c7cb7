"""engine='mujoco' in braver.run_walk and braver.walk_loop is `braver run walk --engine mujoco`."""
import numpy as np
import pytest

import braver
from conftest import read_csv, read_json

OPTIONS = dict(speed=0.1, duration=1.0, disturbances=["force:y:sine:amp=10:period=2"], seed=2)
FLAGS = ["--speed", "0.1", "--duration", "1", "--disturbance", "force:y:sine:amp=10:period=2", "--seed", "2"]
TIMING = {"wall_time_s", "realtime_factor"}


@pytest.fixture(scope="module")
def cli_mujoco(run_cli, tmp_path_factory):
    out = tmp_path_factory.mktemp("cli_mujoco")
    run_cli("run", "walk", *FLAGS, "--engine", "mujoco", "--out", out)
    return out


@pytest.fixture(scope="module")
def py_mujoco(tmp_path_factory):
    out = tmp_path_factory.mktemp("py_mujoco")
    summary, log = braver.run_walk(out=str(out), engine="mujoco", **OPTIONS)
    return summary, log, out


def test_run_walk_on_mujoco_is_the_cli_run(cli_mujoco, py_mujoco):
    summary, _, out = py_mujoco
    ref = read_json(cli_mujoco / "summary.json")
    assert ref["engine"] == "mujoco" and summary["engine"] == "mujoco"
    assert not summary["fell"]
    for k in set(ref) - TIMING:
        assert summary[k] == ref[k], k
    assert (out / "log.csv").read_bytes() == (cli_mujoco / "log.csv").read_bytes()


def test_the_engine_changes_the_physics(py_mujoco):
    # Same flags on Simbody: the same controller on another contact model, so the trajectories
    # part (by millimetres in height within a second), but both walk.
    summary, log = braver.run_walk(**OPTIONS)
    assert summary["engine"] == "simbody" and not summary["fell"]
    mujoco = py_mujoco[1]
    assert list(log) == list(mujoco)
    assert np.max(np.abs(log["base_z"] - mujoco["base_z"])) > 1e-4
    assert np.max(np.abs(log["base_z"] - mujoco["base_z"])) < 0.02


def test_walk_loop_on_mujoco_is_the_same_run(py_mujoco):
    loop = braver.walk_loop(engine="mujoco", **OPTIONS)
    r = loop.simulator.advance_to(1.0)
    assert not r["stopped"]
    s = loop.summary()
    assert s["engine"] == "mujoco"
    for k in set(py_mujoco[0]) - TIMING:
        assert s[k] == py_mujoco[0][k], k
    log = loop.simulator.log()
    for n, col in py_mujoco[1].items():
        np.testing.assert_array_equal(log[n], col, err_msg=n)
    assert braver.walk_loop(duration=0.1).summary()["engine"] == "simbody"


def test_a_bad_engine_is_an_error_naming_the_choices():
    with pytest.raises(braver.InputError, match=r"walk option 'engine' is 'bullet'; valid: simbody \| mujoco"):
        braver.walk_loop(engine="bullet")
    with pytest.raises(braver.InputError, match=r"walk option 'engine' must be a string"):
        braver.run_walk(engine=1)
