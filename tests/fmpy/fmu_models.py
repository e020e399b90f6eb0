"""What the generic FMPy tests need to know of a model, read from its model
description alone (the same rules as the Rust tests' `common::Model`), so
that every model runs the same test code."""

import math

from fmpy import read_model_description

#: Test-signal amplitude per unit: small against the models' static
#: deflections (~mm, mrad) and loads (~50 N), so every model stays linear.
AMPLITUDE = {"m": 2e-5, "rad": 2e-4, "m/s": 2e-3, "rad/s": 2e-2, "N": 2.0}


class Interface:
    """A model's variables as the tests use them."""

    def __init__(self, fmu):
        self.md = read_model_description(fmu)
        self.identifier = self.md.coSimulation.modelIdentifier
        self.variables = {v.name: v for v in self.md.modelVariables}
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.real_outputs = [v.name for v in self.md.modelVariables if v.causality == "output" and v.type == "Real"]
        self.rms = [n for n in self.real_outputs if n.startswith("rms.")]
        # The real inputs that start at 0 (shell motion, loads): driven so
        # that a model without its own excitation moves.
        self.driven = [v.name for v in self.md.modelVariables
                       if v.causality == "input" and v.type == "Real" and float(v.start) == 0.0]

    def refs(self, names):
        return [self.vr[n] for n in names]

    def amplitude(self, name):
        return AMPLITUDE.get(self.variables[name].unit, 0.1)

    def drive(self, slave, t):
        """Every driven input to its 37 Hz test signal at time t (a function of t only)."""
        if self.driven:
            values = [self.amplitude(n) * math.sin(2 * math.pi * 37.0 * t + 0.7 * k)
                      for k, n in enumerate(self.driven)]
            slave.setReal(self.refs(self.driven), values)

    def hold(self, slave):
        """Every driven input to a constant: inputs that do not depend on the steps."""
        if self.driven:
            values = [(1.0 if k % 2 == 0 else -0.5) * self.amplitude(n) for k, n in enumerate(self.driven)]
            slave.setReal(self.refs(self.driven), values)

    def first_ranged_parameter(self):
        """The first real parameter with a declared range."""
        return next(v for v in self.md.modelVariables
                    if v.causality == "parameter" and v.type == "Real" and v.min is not None)
