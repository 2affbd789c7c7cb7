"""A block written in Python for the tests: the paper's eq. 4 from the equation."""
import math

import numpy as np

import braver


class FirstOrderFilter(braver.LeafSystem):
    """y_k = g y_{k-1} + (1 - g) u_k, g = exp(-2 pi f_c dt), y_{-1} = 0 (paper eq. 4)."""

    def __init__(self, name, cutoff_hz, period, size):
        super().__init__(name, period)
        self.g = math.exp(-2.0 * math.pi * cutoff_hz * period)
        self.declare_input("u", size)
        self.declare_state("y_prev", np.zeros(size))
        self.declare_output("y", size, self.calc_y, feedthrough=["u"])

    def calc_y(self, ctx):
        return self.g * ctx.state("y_prev") + (1.0 - self.g) * ctx.input("u")

    def update(self, ctx):
        ctx.set_state("y_prev", self.calc_y(ctx))
