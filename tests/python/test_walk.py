"""braver.run_walk and braver.walk_loop equal `braver run walk` with the same flags."""
import numpy as np
import pytest

import braver
from conftest import read_csv, read_json
from filters import FirstOrderFilter

# A short walk that exercises the seeded noise, a disturbance, two observers and compensation.
OPTIONS = dict(speed=0.1, duration=1.2, disturbances=["force:y:sine:amp=10:period=2"],
               observers=["proposed", "gm:10"], compensation=True, gyro_noise=0.2, seed=3)
FLAGS = ["--speed", "0.1", "--duration", "1.2", "--disturbance", "force:y:sine:amp=10:period=2",
         "--observers", "proposed,gm:10", "--compensation", "on", "--gyro-noise", "0.2", "--seed", "3"]
TIMING = {"wall_time_s", "realtime_factor"}


@pytest.fixture(scope="module")
def cli_run(run_cli, tmp_path_factory):
    out = tmp_path_factory.mktemp("cli")
    run_cli("run", "walk", *FLAGS, "--out", out)
    return out


@pytest.fixture(scope="module")
def py_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("py")
    summary, log = braver.run_walk(out=str(out), **OPTIONS)
    return summary, log, out


def test_summary_fields_equal_the_cli(cli_run, py_run):
    ref = read_json(cli_run / "summary.json")
    summary = py_run[0]
    assert set(summary) == set(ref)
    assert not summary["fell"]
    for k in set(ref) - TIMING:
        assert summary[k] == ref[k], k


def test_log_columns_equal_the_cli(cli_run, py_run):
    names, rows = read_csv(cli_run / "log.csv")
    log = py_run[1]
    assert list(log) == names
    assert "f_ext_gm10_y" in names and "f_ext_proposed_y" in names
    ref = np.array(rows)
    assert ref.shape == (600, len(names))  # t = 0 .. 1.198 s at 2 ms
    for j, n in enumerate(names):
        np.testing.assert_array_equal(log[n], ref[:, j], err_msg=n)
    # the files written on request are the CLI's bytes
    assert (py_run[2] / "log.csv").read_bytes() == (cli_run / "log.csv").read_bytes()


def test_nothing_is_written_unless_asked(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    summary, log = braver.run_walk(duration=0.05)
    assert list(tmp_path.iterdir()) == []
    assert summary["duration_s"] == pytest.approx(0.05)


def test_walk_loop_stepped_from_python_is_the_same_run(py_run):
    diagram, sim = braver.walk_loop(**OPTIONS)
    assert "controller/torque_qp" in diagram.leaves()
    r = sim.advance_to(1.2)
    assert not r["stopped"] and r["ticks"] == 2400
    log = sim.log()
    for n, col in py_run[1].items():
        np.testing.assert_array_equal(log[n], col, err_msg=n)
    loop = braver.walk_loop(duration=0.1)
    loop.simulator.advance_to(0.1)
    s = loop.summary()
    assert s["duration_s"] == pytest.approx(0.1) and not s["fell"]
    assert loop.observer_names == ["proposed"]


def test_fall_detector_stops_the_loop():
    # 400 N sideways for 0.3 s topples an 8.6 kg biped.
    summary, _ = braver.run_walk(duration=3.0, disturbances=["force:y:pulse:amp=400:start=0.5:duration=0.3"])
    assert summary["fell"] and summary["reason"].startswith("fell: ")
    assert 0.5 < summary["fall_time_s"] < 3.0


def test_config_overrides_as_a_dict():
    with pytest.raises(braver.InputError, match=r"no_such_key"):
        braver.walk_loop(config={"no_such_key": 1})
    braver.walk_loop(config={"foot_placement": {"k_ext": 0.0}})


def test_bad_options_are_errors_naming_them():
    with pytest.raises(braver.InputError, match=r"unknown walk option 'sped'"):
        braver.walk_loop(sped=0.1)
    with pytest.raises(braver.InputError, match=r"walk option 'state' is 'true'; valid: truth \| estimated"):
        braver.walk_loop(state="true")
    with pytest.raises(braver.InputError, match=r"force:q"):
        braver.walk_loop(disturbances=["force:q:sine:amp=1:period=1"])
    with pytest.raises(braver.InputError, match=r"gm:x"):
        braver.walk_loop(observers=["gm:x"])
    with pytest.raises(braver.InputError, match=r"unknown observer 'kalman'; use proposed, lowlag, gm\[:cutoff_hz\]"):
        braver.walk_loop(estimator="kalman")
    with pytest.raises(braver.InputError, match=r"walk option 'speed' must be a number"):
        braver.walk_loop(speed="fast")
    with pytest.raises(braver.InputError, match=r"duration"):
        braver.walk_loop(duration=float("nan"))


def test_observers_are_the_registry():
    obs = braver.observers()
    assert [o["name"] for o in obs] == ["proposed", "lowlag", "gm"]
    gm = obs[2]
    assert not gm["reads_imu"] and gm["params"][0]["name"] == "cutoff_hz" and gm["params"][0]["default"] == 10.0
    assert braver.walk_loop(estimator="gm:5", observers=["proposed"]).observer_names == ["proposed", "gm5"]


def test_python_observer_beside_the_papers_in_the_closed_loop(py_run):
    # A user's observer written in Python (a 2 Hz first-order filter of the proposed estimate)
    # and its C++ twin, added to the paper's loop; they agree to 1e-12 and change nothing else.
    def extend(b):
        b.add_system(FirstOrderFilter("my_observer", 2.0, 0.002, 6))
        b.add("LowPassFilter", "cpp_twin", size=6, cutoff_hz=2.0, period=0.002)
        b.connect("proposed.wrench", "my_observer.u")
        b.connect("proposed.wrench", "cpp_twin.u")
        b.add("LogSink", "my_log", period=0.002, max_duration=1.2,
              channels=[{"name": "py", "size": 6}, {"name": "cpp", "size": 6}])
        b.connect("my_observer.y", "my_log.py")
        b.connect("cpp_twin.y", "my_log.cpp")

    diagram, sim = braver.walk_loop(extend=extend, **OPTIONS)
    assert "my_observer" in diagram.leaves()
    sim.advance_to(1.2)
    mine = sim.log("my_log")
    py = np.stack([mine["py_%d" % i] for i in range(6)])
    cpp = np.stack([mine["cpp_%d" % i] for i in range(6)])
    assert py.shape == (6, 600) and np.max(np.abs(cpp[1])) > 1.0  # it sees the lateral force
    assert np.max(np.abs(py - cpp)) <= 1e-12
    for n, col in py_run[1].items():
        np.testing.assert_array_equal(sim.log()[n], col, err_msg=n)
