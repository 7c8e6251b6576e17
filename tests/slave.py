"""A small FMPy host for tests that call an FMU step by step."""
import math

import fmpy
from fmpy.fmi2 import FMU2Slave


class Slave:
    """One instance of an FMU, by variable name."""

    def __init__(self, fmu: str, instance_name: str, unzipdir: str | None = None):
        self.md = fmpy.read_model_description(fmu)
        self.unzipdir = unzipdir or fmpy.extract(fmu)
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.type = {v.name: v.type for v in self.md.modelVariables}
        self.fmu = FMU2Slave(
            guid=self.md.guid,
            unzipDirectory=self.unzipdir,
            modelIdentifier=self.md.coSimulation.modelIdentifier,
            instanceName=instance_name,
        )
        self.fmu.instantiate()
        self.t = 0.0

    def start(self, **values: float) -> "Slave":
        self.fmu.setupExperiment(startTime=0.0)
        self.set(**values)
        self.fmu.enterInitializationMode()
        self.fmu.exitInitializationMode()
        return self

    def set(self, **values: float) -> None:
        if values:
            self.fmu.setReal([self.vr[n] for n in values], list(values.values()))

    def get(self, *names: str) -> list[float]:
        return self.fmu.getReal([self.vr[n] for n in names])

    def read(self, name: str) -> float:
        """One Real, Integer, Enumeration or Boolean variable as a float
        (Booleans as 0 or 1, as agvsim records them)."""
        vr = [self.vr[name]]
        match self.type[name]:
            case "Real":
                return self.fmu.getReal(vr)[0]
            case "Integer" | "Enumeration":
                return float(self.fmu.getInteger(vr)[0])
            case "Boolean":
                return float(self.fmu.getBoolean(vr)[0])
        raise TypeError(f"{name} is a {self.type[name]}")

    def write(self, name: str, value: float | bool) -> None:
        """Sets one variable by its type, converting as agvsim does
        (Integer: rounded, Boolean: nonzero)."""
        vr = [self.vr[name]]
        match self.type[name]:
            case "Real":
                self.fmu.setReal(vr, [float(value)])
            case "Integer" | "Enumeration":
                # Half away from zero, as Rust's f64::round (not Python's round).
                self.fmu.setInteger(vr, [int(math.copysign(math.floor(abs(value) + 0.5), value))])
            case "Boolean":
                self.fmu.setBoolean(vr, [value != 0])
            case _:
                raise TypeError(f"{name} is a {self.type[name]}")

    def step(self, h: float) -> None:
        self.fmu.doStep(currentCommunicationPoint=self.t, communicationStepSize=h)
        self.t += h

    def close(self) -> None:
        self.fmu.terminate()
        self.fmu.freeInstance()
