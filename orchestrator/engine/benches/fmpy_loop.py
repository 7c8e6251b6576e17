"""FMPy's fixed-step loop over the benchmark's 2-unit system (FirstOrder
feeding Gain, Gauss-Seidel order), printing nanoseconds per macro step.

Usage: fmpy_loop.py FirstOrder.fmu Gain.fmu STEPS
"""
import sys
import time

import fmpy
from fmpy.fmi2 import FMU2Slave


def slave(path, name):
    md = fmpy.read_model_description(path)
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=fmpy.extract(path),
                    modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)
    fmu.instantiate()
    fmu.setupExperiment(startTime=0.0)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    return fmu, vr


def main():
    decay_path, gain_path, steps = sys.argv[1], sys.argv[2], int(sys.argv[3])
    decay, dvr = slave(decay_path, "decay")
    gain, gvr = slave(gain_path, "gain")
    decay.setReal([dvr["k"], dvr["g"], dvr["x0"]], [1.0, 0.0, 1.0])
    for fmu in (decay, gain):
        fmu.enterInitializationMode()
        fmu.exitInitializationMode()
    y, u, gy = [dvr["y"]], [gvr["u"]], [gvr["y"]]
    h = 0.001
    began = time.perf_counter()
    for k in range(steps):
        t = k * h
        decay.doStep(t, h)
        x = decay.getReal(y)
        gain.setReal(u, x)
        gain.doStep(t, h)
        gain.getReal(gy)
    elapsed = time.perf_counter() - began
    print(elapsed * 1e9 / steps)


main()
