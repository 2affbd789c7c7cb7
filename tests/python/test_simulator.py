"""braver.Simulator: outputs by path, fixed inputs (open loop), diagram inputs, logs."""
import math

import numpy as np
import pytest

import braver


def lowpass_alone(cutoff_hz=5.0, period=0.002, export=False):
    b = braver.DiagramBuilder("open_loop")
    b.add("LowPassFilter", "lpf", size=2, cutoff_hz=cutoff_hz, period=period)
    if export:
        b.export_input("lpf.u", "u")
        b.export_output("lpf.y", "y")
    else:
        b.add("Constant", "zero", size=2, value=0.0)
        b.connect("zero.y", "lpf.u")
    return b.build()


def test_fix_input_drives_one_block_open_loop_like_the_closed_form():
    # A unit step into eq. 4 from y_{-1} = 0: y_k = 1 - g^(k+1), g = exp(-2 pi f_c dt).
    d = lowpass_alone()
    sim = braver.Simulator(d)
    sim.fix_input("lpf", "u", [1.0, -2.0])
    g = math.exp(-2 * math.pi * 5.0 * 0.002)
    for k in (0, 1, 10, 99):
        sim.advance_to(k * 0.002)
        y = sim.output("lpf", "y")
        assert isinstance(y, np.ndarray) and y.shape == (2,)
        np.testing.assert_allclose(y, np.array([1.0, -2.0]) * (1 - g ** (k + 1)), rtol=0, atol=1e-14)
    # A new value from now on (zero-order hold semantics: seen at the next sample).
    sim.fix_input("lpf", "u", [0.0, 0.0])
    sim.advance_to(0.2)
    assert np.all(np.abs(sim.output("lpf", "y")) < np.abs(np.array([1.0, -2.0]) * (1 - g ** 100)))


def test_unfed_diagram_input_must_be_set_before_running():
    d = lowpass_alone(export=True)
    sim = braver.Simulator(d)
    with pytest.raises(braver.InputError, match=r"input 'u' is not fed"):
        sim.advance_to(0.01)
    sim.set_input("u", np.array([2.0, 4.0]))
    sim.advance_to(1.0)
    np.testing.assert_allclose(sim.output("", "y"), [2.0, 4.0], atol=1e-12)


def test_bad_values_and_paths_are_errors_not_crashes():
    d = lowpass_alone()
    sim = braver.Simulator(d)
    with pytest.raises(braver.InputError, match=r"expected 2 numbers \(shape \(2,\)\), got shape \(3,\)"):
        sim.fix_input("lpf", "u", [1.0, 2.0, 3.0])
    with pytest.raises(braver.InputError, match=r"expected 2 numbers, got a Python str"):
        sim.fix_input("lpf", "u", "fast")
    with pytest.raises(braver.InputError, match=r"no system 'lfp'.*its blocks are: (zero, lpf|lpf, zero)$"):
        sim.output("lfp", "y")
    with pytest.raises(braver.InputError, match=r"has no output 'z'; its outputs are: y"):
        sim.output("lpf", "z")
    with pytest.raises(braver.InputError, match=r"has no input 'v'; its inputs are: u"):
        sim.fix_input("lpf", "v", [0.0, 0.0])
    with pytest.raises(braver.InputError, match=r"no input 'u'"):
        sim.set_input("u", [0.0, 0.0])
    with pytest.raises(braver.InputError, match=r"'zero' is not a LogSink"):
        sim.log("zero")
    with pytest.raises(braver.InputError, match=r"finite"):
        sim.advance_to(math.nan)


def test_struct_ports_read_as_dicts_and_pointer_ports_are_named_errors():
    d, sim = braver.walk_loop(duration=0.01)
    sim.advance_to(0.01)
    state = sim.output("plant", "state")
    assert state["q"].shape == (13,) and state["v"].shape == (12,)
    assert 0.3 < state["q"][2] < 0.45  # the torso origin stands at its nominal height
    cmd = sim.output("controller/torque_qp", "command")
    assert cmd["tau"].shape == (6,) and cmd["qp_failures"] == 0
    with pytest.raises(braver.InputError, match=r"has type ModelView, which the Python module cannot read"):
        sim.output("controller/robot_model", "model")


def test_fresh_simulators_repeat_a_run():
    d = lowpass_alone()
    runs = []
    for _ in range(2):
        sim = braver.Simulator(d)
        sim.fix_input("lpf", "u", [1.0, 1.0])
        r = sim.advance_to(0.5)
        assert r == {"time": 0.5, "ticks": 1000, "stopped": False, "reason": ""}
        runs.append(sim.output("lpf", "y"))
    np.testing.assert_array_equal(runs[0], runs[1])
