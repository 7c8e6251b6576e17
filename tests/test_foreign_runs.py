"""agvsim runs of the hand-written Foreign FMU against FMPy, the second
opinion: a unit that ends the run (fmi2Discard + fmi2Terminated) stops both
at the same time with the same rows, a String connection between two
instances carries the echo an FMPy master loop gets, and a stop time the
step does not divide ends, as in FMPy, with a shorter last step at stop."""
import csv
import json
import pathlib
import subprocess
import tempfile

import fmpy
import numpy as np
import pytest
from fmpy.fmi2 import FMU2Slave

from conftest import agvsim_bin, fmu_path, toml_path


def agvsim_run(toml: str) -> tuple[list[dict], dict, str]:
    """Runs `toml` (`{Foreign}` replaced by the FMU): rows, summary, stderr."""
    tmp = pathlib.Path(tempfile.mkdtemp())
    (tmp / "system.toml").write_text(toml.replace("{Foreign}", toml_path(fmu_path("Foreign"))))
    out = tmp / "out"
    done = subprocess.run(
        [agvsim_bin(), "run", str(tmp / "system.toml"), "--out", str(out), "--quiet"],
        capture_output=True,
        text=True,
    )
    assert done.returncode == 0, done.stderr
    with open(out / "results.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    return rows, json.loads((out / "summary.json").read_text()), done.stderr


def test_a_unit_that_asks_to_stop_ends_both_runs_at_the_same_time():
    toml = """[experiment]
stop = 2.0
step = 0.1
[components.a]
fmu = "{Foreign}"
parameters = { k = 0.5, t_terminate = 0.55 }
[recording]
variables = ["a.x", "a.counter"]
"""
    rows, summary, stderr = agvsim_run(toml)
    fmpy_result = fmpy.simulate_fmu(
        fmu_path("Foreign"),
        stop_time=2.0,
        output_interval=0.1,
        start_values={"k": 0.5, "t_terminate": 0.55},
        output=["x", "counter"],
    )
    # FMPy records its last time twice (once more, forced, when it stops).
    t_fmpy, keep = np.unique(fmpy_result["time"], return_index=True)
    t = np.array([float(r["time"]) for r in rows])
    assert t[-1] == t_fmpy[-1] == summary["time_reached"]
    np.testing.assert_allclose(t, t_fmpy, rtol=0, atol=1e-12)
    np.testing.assert_allclose([float(r["a.x"]) for r in rows], fmpy_result["x"][keep], rtol=0, atol=1e-12)
    assert [float(r["a.counter"]) for r in rows] == list(fmpy_result["counter"][keep])
    assert summary["status"] == "terminated" and summary["component"] == "a"
    assert "component 'a' ended the run" in stderr


def fmpy_echo_chain(steps: int, h: float) -> list[tuple[str, str]]:
    """Two Foreign instances in a Gauss-Seidel loop by FMPy, b.text = a.echo:
    (a.echo, b.echo) at each communication point."""
    path = fmu_path("Foreign")
    md = fmpy.read_model_description(path)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    unzipped = fmpy.extract(path)
    slaves = {}
    for name, label in [("a", "left, \"quoted\""), ("b", "right")]:
        s = FMU2Slave(guid=md.guid, unzipDirectory=unzipped, modelIdentifier="Foreign", instanceName=name)
        s.instantiate()
        s.setupExperiment(startTime=0.0)
        s.setString([vr["label"]], [label])
        s.enterInitializationMode()
        slaves[name] = s
    a, b = slaves["a"], slaves["b"]
    echo = lambda s: s.getString([vr["echo"]])[0].decode()
    b.setString([vr["text"]], [echo(a)])
    for s in (a, b):
        s.exitInitializationMode()
    seen = [(echo(a), echo(b))]
    for k in range(steps):
        a.doStep(k * h, h)
        b.setString([vr["text"]], [echo(a)])
        b.doStep(k * h, h)
        seen.append((echo(a), echo(b)))
    for s in (a, b):
        s.terminate()
        s.freeInstance()
    return seen


def test_a_string_connection_carries_the_echo_fmpy_gets():
    toml = """[experiment]
stop = 0.3
step = 0.1
[components.a]
fmu = "{Foreign}"
parameters = { label = 'left, "quoted"' }
[components.b]
fmu = "{Foreign}"
parameters = { label = "right" }
connections = ["a.echo -> b.text"]
[recording]
variables = ["a.echo", "b.echo"]
"""
    rows, _, _ = agvsim_run(toml)
    assert [(r["a.echo"], r["b.echo"]) for r in rows] == fmpy_echo_chain(3, 0.1)


def test_a_stop_the_step_does_not_divide_ends_at_stop_as_in_fmpy():
    toml = """[experiment]
stop = 1.05
step = 0.1
[components.a]
fmu = "{Foreign}"
[recording]
variables = ["a.x", "a.counter"]
"""
    rows, summary, _ = agvsim_run(toml)
    fmpy_result = fmpy.simulate_fmu(fmu_path("Foreign"), stop_time=1.05, output_interval=0.1, output=["x", "counter"])
    assert float(rows[-1]["time"]) == 1.05 == summary["time_reached"]
    assert fmpy_result["time"][-1] == pytest.approx(1.05, abs=1e-12)
    assert float(rows[-1]["a.x"]) == pytest.approx(fmpy_result["x"][-1], abs=1e-12)
    assert float(rows[-1]["a.counter"]) == fmpy_result["counter"][-1] == 11
