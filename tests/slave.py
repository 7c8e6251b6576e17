"""A small FMPy host for tests that call an FMU step by step."""
import fmpy
from fmpy.fmi2 import FMU2Slave


class Slave:
    """One instance of an FMU, by variable name."""

    def __init__(self, fmu: str, instance_name: str, unzipdir: str | None = None):
        self.md = fmpy.read_model_description(fmu)
        self.unzipdir = unzipdir or fmpy.extract(fmu)
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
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

    def step(self, h: float) -> None:
        self.fmu.doStep(currentCommunicationPoint=self.t, communicationStepSize=h)
        self.t += h

    def close(self) -> None:
        self.fmu.terminate()
        self.fmu.freeInstance()
