"""PyRamp: y = slope * t, a pythonfmu (foreign exporter) source for wiring tests.

Built by tests/pythonfmu_units.py. do_step(t, h) leaves y at the end of the
step, slope * (t + h); after initialization y = slope * startTime.
"""
from pythonfmu import Fmi2Causality, Fmi2Slave, Fmi2Variability, Real


class PyRamp(Fmi2Slave):
    description = "Ramp source y = slope * time (pythonfmu)"

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.slope = 1.0
        self.y = 0.0
        self.start_time = 0.0
        self.register_variable(Real("slope", causality=Fmi2Causality.parameter,
                                    variability=Fmi2Variability.fixed,
                                    description="ramp slope dy/dt"))
        self.register_variable(Real("y", causality=Fmi2Causality.output,
                                    variability=Fmi2Variability.continuous,
                                    description="slope * time"))

    def setup_experiment(self, start_time, stop_time, tolerance):
        self.start_time = start_time

    def exit_initialization_mode(self):
        self.y = self.slope * self.start_time

    def do_step(self, current_time, step_size):
        self.y = self.slope * (current_time + step_size)
        return True
