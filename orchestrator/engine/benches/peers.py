"""The peers of `cargo xtask bench --peers`: the same FMUs, step and stop
time through libcosim (libcosimpy) and through FMPy's fixed-step loop in
Python, called by the engine's benches once per measurement (so agvsim
and the peers alternate, A B C A B C ...). The last line printed is the
figure; lines before it are notes.

  peers.py chain libcosim|fmpy FirstOrder.fmu Gain.fmu N STEPS
      FirstOrder (k = 1, g = 0, x0 = 1) feeding a chain of N Gains, each
      Gain's u from the unit before it (N = 1: the master-overhead pair),
      STEPS steps of 1 ms: nanoseconds per step.
  peers.py closed-loop libcosim SYSTEM.ssp STOP
      libcosim's SSP loader and fixed-step master at 1 ms: seconds from
      loading to the stop time.
  peers.py closed-loop fmpy SYSTEM.toml ORDER
      the FMPy master of tests/test_orchestrator_vs_fmpy.py (Gauss-Seidel in
      ORDER, comma-separated): seconds.
"""
import pathlib
import sys
import time

H = 0.001
NANOS = 1_000_000_000


def quiet_libcosim():
    """Errors only: libcosimpy logs at debug level by default, a line per
    FMU call to stderr, which would be timed with the master."""
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level

    log_output_level(CosimLogLevel.ERROR)


def libcosim_chain(first_order, gain, n, steps):
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimSlave import CosimLocalSlave

    quiet_libcosim()
    execution = CosimExecution.from_step_size(step_size=round(H * NANOS))
    refs = {}

    def add(path, name):
        index = execution.add_local_slave(CosimLocalSlave(fmu_path=str(path), instance_name=name))
        refs[index] = {v.name.decode(): v.reference for v in execution.slave_variables(index)}
        return index

    decay = add(first_order, "decay")
    for name, value in {"k": 1.0, "g": 0.0, "x0": 1.0}.items():
        execution.real_initial_value(decay, refs[decay][name], value)
    previous = decay
    for i in range(n):
        g = add(gain, f"gain{i}")
        execution.connect_real_variables(previous, refs[previous]["y"], g, refs[g]["u"])
        previous = g
    execution.step(1)  # initialization and the first step
    began = time.perf_counter()
    execution.step(steps)
    return (time.perf_counter() - began) * 1e9 / steps


def fmpy_chain(first_order, gain, n, steps):
    import fmpy
    from fmpy.fmi2 import FMU2Slave

    def slave(path, name, unzipped):
        md = fmpy.read_model_description(path)
        fmu = FMU2Slave(guid=md.guid, unzipDirectory=unzipped,
                        modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)
        fmu.instantiate()
        fmu.setupExperiment(startTime=0.0)
        return fmu, {v.name: v.valueReference for v in md.modelVariables}

    decay, dvr = slave(first_order, "decay", fmpy.extract(first_order))
    gain_dir = fmpy.extract(gain)
    gains = [slave(gain, f"gain{i}", gain_dir) for i in range(n)]
    decay.setReal([dvr["k"], dvr["g"], dvr["x0"]], [1.0, 0.0, 1.0])
    for fmu in [decay] + [g for g, _ in gains]:
        fmu.enterInitializationMode()
        fmu.exitInitializationMode()
    y = [dvr["y"]]
    began = time.perf_counter()
    for k in range(steps):
        t = k * H
        decay.doStep(t, H)
        x = decay.getReal(y)
        for fmu, vr in gains:
            fmu.setReal([vr["u"]], x)
            fmu.doStep(t, H)
            x = fmu.getReal([vr["y"]])
    return (time.perf_counter() - began) * 1e9 / steps


def libcosim_closed_loop(ssp, stop):
    from libcosimpy.CosimEnums import CosimVariableType
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimObserver import CosimObserver

    quiet_libcosim()
    began = time.perf_counter()
    execution = CosimExecution.from_ssp_file(str(ssp), step_size=round(H * NANOS))
    last = CosimObserver.create_last_value()
    execution.add_observer(last)
    assert execution.simulate_until(round(stop * NANOS)), "libcosim: the run failed"
    elapsed = time.perf_counter() - began
    body = execution.slave_index_from_instance_name("body")
    refs = {v.name.decode(): (v.reference, v.type) for v in execution.slave_variables(body)}
    ref, kind = refs["castor_friction"]
    assert kind == CosimVariableType.BOOLEAN.value
    print(f"libcosim: body.castor_friction = {last.last_boolean_values(body, [ref])[0]} after the run")
    return elapsed


def fmpy_closed_loop(system, order):
    sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[3] / "tests"))
    from test_orchestrator_vs_fmpy import fmpy_master

    began = time.perf_counter()
    fmpy_master(system, "gauss-seidel", order.split(","))
    return time.perf_counter() - began


def main(args):
    match args:
        case ["chain", "libcosim", first_order, gain, n, steps]:
            print(libcosim_chain(first_order, gain, int(n), int(steps)))
        case ["chain", "fmpy", first_order, gain, n, steps]:
            print(fmpy_chain(first_order, gain, int(n), int(steps)))
        case ["closed-loop", "libcosim", ssp, stop]:
            print(libcosim_closed_loop(ssp, float(stop)))
        case ["closed-loop", "fmpy", system, order]:
            print(fmpy_closed_loop(system, order))
        case _:
            sys.exit(__doc__)


main(sys.argv[1:])
