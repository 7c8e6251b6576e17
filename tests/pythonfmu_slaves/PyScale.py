"""PyScale: y = gain * u, a pythonfmu (foreign exporter) unit for wiring tests.

Built by tests/pythonfmu_units.py, which also adds vendor annotations to its
modelDescription.xml. do_step(t, h) leaves y = gain * u for the end of the
step (u held over the step); after initialization y = gain * u.
"""
from pythonfmu import Fmi2Causality, Fmi2Slave, Fmi2Variability, Real


class PyScale(Fmi2Slave):
    description = "Static gain y = gain * u (pythonfmu, vendor-annotated)"

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.u = 0.0
        self.gain = 2.0
        self.y = 0.0
        self.register_variable(Real("u", causality=Fmi2Causality.input,
                                    variability=Fmi2Variability.continuous,
                                    description="input"))
        self.register_variable(Real("gain", causality=Fmi2Causality.parameter,
                                    variability=Fmi2Variability.fixed,
                                    description="gain"))
        self.register_variable(Real("y", causality=Fmi2Causality.output,
                                    variability=Fmi2Variability.continuous,
                                    description="gain * u"))

    def exit_initialization_mode(self):
        self.y = self.gain * self.u

    def do_step(self, current_time, step_size):
        self.y = self.gain * self.u
        return True
