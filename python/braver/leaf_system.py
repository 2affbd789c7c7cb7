"""braver.LeafSystem: a block written in Python that runs inside a C++ diagram.

Subclass it, declare ports and state in __init__, return each output from its calc and set
the next state in update. Semantics are the C++ framework's (README, "The framework in five
minutes"): at each sample time of the block (its period; 0: every base step) its outputs are
computed from time, state and inputs, then update(ctx) computes the state of the next sample.

    class FirstOrderFilter(braver.LeafSystem):
        '''y = (1 - g) u + g y_prev, g = exp(-2 pi f_c dt) (paper eq. 4)'''
        def __init__(self, name, cutoff_hz, period):
            super().__init__(name, period)
            self.gamma = math.exp(-2 * math.pi * cutoff_hz * period)
            self.declare_input("u", 1)
            self.declare_state("y_prev", [0.0])
            self.declare_output("y", 1, self.calc_y, feedthrough=["u"])
        def calc_y(self, ctx):
            return (1 - self.gamma) * ctx.input("u") + self.gamma * ctx.state("y_prev")
        def update(self, ctx):
            ctx.set_state("y_prev", self.calc_y(ctx))

    b = braver.DiagramBuilder("d")
    b.add_system(FirstOrderFilter("lpf", 5.0, 0.002))

Ports are vectors: size N (1..16) is the C++ port type Vector<N>, size 0 a double, so they
connect to C++ ports of those types (a mismatch is a build() error naming both ports and types).
State is kept in the simulator's context (float64 vectors), not in the Python object, so one
diagram can run from fresh simulators; keep only constants on `self`.

Cost: every calc and update is a Python call with numpy copies of what it reads, microseconds
per call (python/bench/bench_python.py measures it); C++ blocks cost nanoseconds.
"""


class LeafSystem:
    """Base class of blocks written in Python (see the docstring of the module braver.leaf_system)."""

    def __init__(self, name, period=0.0):
        """`name`: the block's name in its diagram; `period`: its sample period, s (0: every base step)."""
        if not isinstance(name, str) or not name:
            raise TypeError("LeafSystem: name must be a non-empty string, got %r" % (name,))
        self.name = name
        self.period = float(period)
        self.kind_name = type(self).__name__
        self._inputs = []
        self._outputs = []
        self._states = []
        self._has_update = type(self).update is not LeafSystem.update

    def declare_input(self, name, size, unit="", default=None):
        """An input port: size N >= 1 (Vector<N>) or 0 (double); `default` feeds it when
        unconnected (else build() requires a connection). Returns its index."""
        self._inputs.append((name, int(size), unit, default))
        return len(self._inputs) - 1

    def declare_output(self, name, size, calc, unit="", feedthrough=()):
        """An output port computed by calc(ctx) -> its value (`size` numbers, a float for size 0).
        `feedthrough`: names of the inputs calc reads directly (they order the evaluation and find
        algebraic loops; an output that reads only state breaks loops). Returns its index."""
        self._outputs.append((name, int(size), unit, calc, list(feedthrough)))
        return len(self._outputs) - 1

    def declare_state(self, name, initial):
        """A discrete state: a float64 vector equal to `initial` at the start of every run.
        Returns its index."""
        self._states.append((name, [float(x) for x in initial]))
        return len(self._states) - 1

    def update(self, ctx):
        """Override to set the next state: ctx.set_state(name, value), reading ctx.input,
        ctx.state and ctx.time (the values at this sample)."""
