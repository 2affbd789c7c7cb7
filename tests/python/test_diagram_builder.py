"""braver.DiagramBuilder: the same diagrams and the same build errors as C++."""
import math

import numpy as np
import pytest

import braver
from conftest import REPO


def build_filter_demo():
    """diagrams/specs/filter_demo.yaml written with the Python builder."""
    b = braver.DiagramBuilder("filter_demo")
    b.set_base_step(0.0005)
    b.add("SineSource", "source", size=1, amplitude=1.0, frequency_hz=0.5, period=0.002)
    b.add("GaussianNoise", "noise", size=1, stddev=0.2, seed=1, period=0.002)
    b.add("LowPassFilter", "lowpass", size=1, cutoff_hz=5.0, period=0.002)
    b.add("MovingAverage", "moving_average", size=1, window=25, period=0.002)
    b.add("LogSink", "log", period=0.002, max_duration=10,
          channels=[{"name": n, "size": 1} for n in ("clean", "noisy", "lowpass", "moving_average")])
    for c in ["source.y -> noise.u", "noise.y -> lowpass.u", "lowpass.y -> moving_average.u",
              "source.y -> log.clean", "noise.y -> log.noisy", "lowpass.y -> log.lowpass",
              "moving_average.y -> log.moving_average"]:
        a, z = c.split(" -> ")
        b.connect(a, z)
    return b.build()


def test_spec_built_in_python_has_the_dot_of_the_cpp_build():
    spec = braver.load_spec(str(REPO / "diagrams/specs/filter_demo.yaml"))
    assert build_filter_demo().to_dot() == spec.to_dot()


def test_spec_built_in_python_writes_the_cpp_builds_log_byte_for_byte(tmp_path):
    logs = []
    for d in (build_filter_demo(), braver.load_spec(str(REPO / "diagrams/specs/filter_demo.yaml"))):
        sim = braver.Simulator(d)
        sim.advance_to(3.0)
        path = tmp_path / ("log%d.csv" % len(logs))
        sim.write_log("log", str(path))
        logs.append(path.read_bytes())
    assert len(logs[0]) > 1000
    assert logs[0] == logs[1]
    # The seeded noise is really in it (a log of the clean sine would not test the seed).
    sim = braver.Simulator(build_filter_demo())
    sim.advance_to(3.0)
    log = sim.log()
    assert np.std(log["noisy"] - log["clean"]) == pytest.approx(0.2, rel=0.15)


def test_unknown_block_kind_names_it_and_lists_the_known_ones():
    b = braver.DiagramBuilder()
    with pytest.raises(braver.InputError, match=r"unknown block type 'LowPass'; known types: .*LowPassFilter"):
        b.add("LowPass", "lpf", size=1, cutoff_hz=5.0, period=0.002)


def test_nan_parameter_is_an_error_naming_the_block_and_parameter():
    b = braver.DiagramBuilder()
    with pytest.raises(braver.InputError, match=r"block 'lpf' \(LowPassFilter\): parameter 'cutoff_hz' must be finite"):
        b.add("LowPassFilter", "lpf", size=1, cutoff_hz=math.nan, period=0.002)
    with pytest.raises(braver.InputError, match=r"parameter 'cutoff_hz'"):
        b.add("LowPassFilter", "lpf", size=1, cutoff_hz=-1.0, period=0.002)


def test_unknown_parameter_is_an_error():
    b = braver.DiagramBuilder()
    with pytest.raises(braver.InputError, match=r"cutof_hz"):
        b.add("LowPassFilter", "lpf", size=1, cutoff_hz=5.0, cutof_hz=5.0, period=0.002)


def test_bad_port_name_lists_the_ports():
    b = braver.DiagramBuilder()
    b.add("SineSource", "source", size=1, amplitude=1.0, frequency_hz=0.5, period=0.002)
    b.add("LowPassFilter", "lpf", size=1, cutoff_hz=5.0, period=0.002)
    b.connect("source.y", "lpf.x")
    with pytest.raises(braver.InputError, match=r"system 'lpf' \(LowPassFilter<1>\) has no input named 'x'; its inputs are: u"):
        b.build()


def test_wrong_type_on_connect_names_both_ports_and_types():
    b = braver.DiagramBuilder()
    b.add("SineSource", "source", size=3, amplitude=1.0, frequency_hz=0.5, period=0.002)
    b.add("LowPassFilter", "lpf", size=1, cutoff_hz=5.0, period=0.002)
    b.connect("source.y", "lpf.u")
    with pytest.raises(braver.InputError) as e:
        b.build()
    assert "type mismatch: output 'source.y' (Vector<3>) cannot feed input 'lpf.u' (Vector<1>)" in str(e.value)


def test_every_problem_is_reported_at_once():
    b = braver.DiagramBuilder()
    b.add("LowPassFilter", "lpf", size=1, cutoff_hz=5.0, period=0.002)
    b.add("LowPassFilter", "lpf2", size=1, cutoff_hz=5.0, period=0.0013)
    b.connect("nobody.y", "lpf.u")
    with pytest.raises(braver.InputError) as e:
        b.build()
    text = str(e.value)
    assert "no system named 'nobody'" in text
    assert "lpf2" in text and "multiple of the base step" in text


def test_blocks_lists_every_spec_type_with_a_summary():
    kinds = braver.blocks()
    for k in ("LowPassFilter", "MovingAverage", "BraverPlant", "TorqueQP", "ImuModel", "LogSink"):
        assert k in kinds and kinds[k]


def test_nested_diagram_and_its_exports():
    inner = braver.DiagramBuilder("inner")
    inner.add("Gain", "g", size=2, k=3.0)
    inner.export_input("g.u", "u")
    inner.export_output("g.y", "y")
    outer = braver.DiagramBuilder("outer")
    outer.add("Constant", "c", size=2, value=[1.0, -2.0])
    assert outer.add_diagram(inner) == "inner"
    outer.connect("c.y", "inner.u")
    d = outer.build()
    assert d.leaves() == ["c", "inner/g"]
    sim = braver.Simulator(d)
    sim.advance_to(0.01)
    np.testing.assert_array_equal(sim.output("inner", "y"), [3.0, -6.0])
    np.testing.assert_array_equal(sim.output("inner/g", "y"), [3.0, -6.0])
    assert "cluster" in d.to_dot()


def test_render_svg_and_repr_svg(tmp_path):
    d = build_filter_demo()
    svg = d._repr_svg_()
    assert svg.lstrip().startswith("<?xml") and "<svg" in svg and "moving_average" in svg
    d.render(str(tmp_path / "g.svg"))
    assert (tmp_path / "g.svg").read_text().count("<svg") == 1
    with pytest.raises(braver.InputError):
        d.render(str(tmp_path / "no" / "such" / "dir" / "g.svg"))
