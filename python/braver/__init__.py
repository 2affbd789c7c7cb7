"""braver: the BRAVER biped's disturbance estimator and whole-body controller (Zhu et al.) as a
Python module over the C++ library: compose, run and analyse diagrams from Python.

    import braver
    braver.blocks()                                  # block types: {type: summary}
    b = braver.DiagramBuilder("demo")
    b.add("SineSource", "source", size=1, amplitude=1.0, frequency_hz=0.5, period=0.002)
    b.add("LowPassFilter", "lowpass", size=1, cutoff_hz=5.0, period=0.002)
    b.connect("source.y", "lowpass.u")
    d = b.build()                                    # braver.InputError names bad ports
    d.render("demo.svg")                             # or d.to_dot(); notebooks show d
    sim = braver.Simulator(d); sim.advance_to(2.0)
    sim.output("lowpass", "y")                       # numpy array

    summary, log = braver.run_walk(speed=0.1, duration=12,
                                   disturbances=["force:y:sine:amp=10:period=2"])
    diagram, sim = braver.walk_loop(speed=0.1)       # the same loop, stepped by you
    model = braver.RobotModel(); model.update(q, v); model.M

Frames and units as in the README: world z up, x forward, y left; SI units; joints left abad,
hip, knee, right abad, hip, knee; floating-base velocity = angular then linear velocity of the
torso origin, both in world. Errors in input are braver.InputError (a ValueError) with the
C++ message naming what is wrong.
"""
from ._braver import (  # noqa: F401
    Context,
    Diagram,
    DiagramBuilder,
    InputError,
    RobotModel,
    Simulator,
    WalkLoop,
    blocks,
    load_spec,
    load_spec_text,
    observers,
    run_walk,
    walk_loop,
)
from .leaf_system import LeafSystem  # noqa: F401

__all__ = [
    "Context", "Diagram", "DiagramBuilder", "InputError", "LeafSystem", "RobotModel", "Simulator",
    "WalkLoop", "blocks", "load_spec", "load_spec_text", "observers", "run_walk", "walk_loop",
]
