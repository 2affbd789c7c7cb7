"""braver.LeafSystem: a block written in Python inside a C++ diagram."""
import math

import numpy as np
import pytest

import braver
from filters import FirstOrderFilter


def noisy_pair(extra):
    b = braver.DiagramBuilder("pair")
    b.add("SineSource", "source", size=3, amplitude=[1.0, 2.0, 0.5], frequency_hz=[0.5, 3.0, 11.0], period=0.002)
    b.add("GaussianNoise", "noise", size=3, stddev=0.3, seed=7, period=0.002)
    b.add("LowPassFilter", "cpp", size=3, cutoff_hz=5.0, period=0.002)
    b.connect("source.y", "noise.u")
    b.connect("noise.y", "cpp.u")
    extra(b)
    b.add("LogSink", "log", period=0.002, max_duration=5,
          channels=[{"name": "cpp", "size": 3}, {"name": "py", "size": 3}])
    b.connect("cpp.y", "log.cpp")
    b.connect("py.y", "log.py")
    return b.build()


def test_python_first_order_filter_equals_the_cpp_low_pass_filter():
    def add(b):
        b.add_system(FirstOrderFilter("py", 5.0, 0.002, 3))
        b.connect("noise.y", "py.u")

    d = noisy_pair(add)
    assert "Python:FirstOrderFilter" in d.to_dot()
    sim = braver.Simulator(d)
    sim.advance_to(4.0)
    log = sim.log()
    cpp = np.stack([log["cpp_%d" % i] for i in range(3)])
    py = np.stack([log["py_%d" % i] for i in range(3)])
    assert cpp.shape == (3, 2000)  # t = 0 .. 3.998 s
    assert np.max(np.abs(cpp)) > 0.5  # a signal, not zeros
    assert np.max(np.abs(py - cpp)) <= 1e-12


def test_python_block_feeds_cpp_blocks_and_runs_again_from_a_fresh_simulator():
    class Ramp(braver.LeafSystem):
        def __init__(self):
            super().__init__("ramp", 0.002)
            self.declare_output("y", 1, lambda ctx: [ctx.time])

    b = braver.DiagramBuilder("ramp")
    b.add_system(Ramp())
    b.add("Gain", "g", size=1, k=2.0)
    b.connect("ramp.y", "g.u")
    d = b.build()
    for _ in range(2):
        sim = braver.Simulator(d)
        sim.advance_to(1.0)
        assert sim.output("g", "y")[0] == pytest.approx(2.0, abs=1e-15)


def test_scalar_ports_and_defaults():
    class Square(braver.LeafSystem):
        def __init__(self):
            super().__init__("sq")
            self.declare_input("u", 0, default=3.0)
            self.declare_output("y", 0, lambda ctx: ctx.input("u") ** 2, feedthrough=["u"])

    b = braver.DiagramBuilder("scalar")
    b.add_system(Square())
    d = b.build()
    assert d.systems()[0]["inputs"] == [{"name": "u", "type": "double", "unit": ""}]
    sim = braver.Simulator(d)
    sim.advance_to(0.001)
    assert sim.output("sq", "y") == 9.0


def test_wrong_type_on_connect_to_a_python_block_is_a_build_error():
    def add(b):
        b.add_system(FirstOrderFilter("py", 5.0, 0.002, 2))
        b.connect("noise.y", "py.u")

    with pytest.raises(braver.InputError, match=r"output 'noise.y' \(Vector<3>\) cannot feed input 'py.u' \(Vector<2>\)"):
        noisy_pair(add)


def test_mistakes_in_a_python_block_are_errors_naming_it():
    class BadSize(braver.LeafSystem):
        def __init__(self):
            super().__init__("bad")
            self.declare_output("y", 2, lambda ctx: [1.0, 2.0, 3.0])

    b = braver.DiagramBuilder()
    b.add_system(BadSize())
    sim = braver.Simulator(b.build())
    with pytest.raises(braver.InputError, match=r"Python block 'bad' output 'y' \(calc returned\): expected 2 numbers"):
        sim.advance_to(0.01)

    class Raises(braver.LeafSystem):
        def __init__(self):
            super().__init__("raises")
            self.declare_output("y", 1, self.calc)

        def calc(self, ctx):
            raise ZeroDivisionError("user bug")

    b = braver.DiagramBuilder()
    b.add_system(Raises())
    sim = braver.Simulator(b.build())
    with pytest.raises(ZeroDivisionError, match="user bug"):
        sim.advance_to(0.01)

    class SetsStateInCalc(braver.LeafSystem):
        def __init__(self):
            super().__init__("cheat")
            self.declare_state("x", [0.0])
            self.declare_output("y", 1, self.calc)

        def calc(self, ctx):
            ctx.set_state("x", [1.0])
            return [0.0]

    b = braver.DiagramBuilder()
    b.add_system(SetsStateInCalc())
    sim = braver.Simulator(b.build())
    with pytest.raises(braver.InputError, match=r"set_state is only allowed in update"):
        sim.advance_to(0.01)

    kept = []

    class KeepsContext(braver.LeafSystem):
        def __init__(self):
            super().__init__("keeps")
            self.declare_output("y", 1, self.calc)

        def calc(self, ctx):
            kept.append(ctx)
            return [0.0]

    b = braver.DiagramBuilder()
    b.add_system(KeepsContext())
    sim = braver.Simulator(b.build())
    sim.advance_to(0.001)
    with pytest.raises(braver.InputError, match=r"valid only during the calc or update"):
        kept[0].time

    class TooBig(braver.LeafSystem):
        def __init__(self):
            super().__init__("big")
            self.declare_input("u", 17)

    with pytest.raises(braver.InputError, match=r"Python block 'big' input 'u': size 17 is not supported"):
        braver.DiagramBuilder().add_system(TooBig())

    class BadFeedthrough(braver.LeafSystem):
        def __init__(self):
            super().__init__("ft")
            self.declare_output("y", 1, lambda ctx: [0.0], feedthrough=["u"])

    with pytest.raises(braver.InputError, match=r"feedthrough names input 'u', which is not declared"):
        braver.DiagramBuilder().add_system(BadFeedthrough())


def test_algebraic_loop_through_a_python_block_is_reported_as_a_path():
    class Pass(braver.LeafSystem):
        def __init__(self, name):
            super().__init__(name)
            self.declare_input("u", 1)
            self.declare_output("y", 1, lambda ctx: ctx.input("u"), feedthrough=["u"])

    b = braver.DiagramBuilder()
    b.add_system(Pass("a"))
    b.add("Gain", "g", size=1, k=1.0)
    b.connect("a.y", "g.u")
    b.connect("g.y", "a.u")
    with pytest.raises(braver.InputError, match=r"algebraic loop.*a\.y"):
        b.build()
