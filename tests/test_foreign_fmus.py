"""agvsim runs FMUs of a foreign exporter, pythonfmu, next to one of ours.

ramp (PyRamp, y = 2 t) -> gain (our Gain, y = 3 u) -> scale (PyScale,
vendor-annotated, y = 0.5 u). Gauss-Seidel steps them in that order, each
reading the newest output of the one before, so every recorded point is
exact: ramp.y = 2 t, gain.y = 6 t, scale.y = 3 t, with no lag.
"""
import csv
import json
import os
import subprocess

import pythonfmu_units
from conftest import agvsim_bin, fmu_path


def close(a: float, b: float) -> bool:
    return abs(a - b) <= 1e-12 * max(1.0, abs(b))


def agvsim(*args: str) -> subprocess.CompletedProcess:
    """agvsim with what a non-Python host needs to load pythonfmu FMUs."""
    cmd = [agvsim_bin(), *args]
    done = subprocess.run(cmd, capture_output=True, text=True,
                          env={**os.environ, **pythonfmu_units.runtime_env()})
    assert done.returncode == 0, f"{' '.join(cmd)} failed:\n{done.stdout}{done.stderr}"
    return done


def test_pythonfmu_units_around_ours_run_without_lag(tmp_path):
    fmus = pythonfmu_units.build(tmp_path / "fmus")
    for fmu in fmus.values():
        pythonfmu_units.skip_where_it_cannot_run(fmu)
    system = tmp_path / "chain.toml"
    # json.dumps: a TOML basic string for any path.
    system.write_text(f"""\
[experiment]
start = 0.0
stop = 1.0
step = 0.1
algorithm = "gauss-seidel"

[components.ramp]
fmu = {json.dumps(fmus["PyRamp"])}
parameters = {{ slope = 2.0 }}

[components.gain]
fmu = {json.dumps(fmu_path("Gain"))}
parameters = {{ K = 3.0 }}

[components.scale]
fmu = {json.dumps(fmus["PyScale"])}
parameters = {{ gain = 0.5 }}

connections = ["ramp.y -> gain.u", "gain.y -> scale.u"]
""")
    out = tmp_path / "out"
    agvsim("run", str(system), "--out", str(out), "--quiet")

    assert json.loads((out / "summary.json").read_text())["order"] == ["ramp", "gain", "scale"]
    with open(out / "results.csv", newline="") as f:
        header, *rows = csv.reader(f)
    assert header == ["time", "ramp.y", "gain.y", "scale.y"]
    rows = [[float(x) for x in row] for row in rows]
    assert [round(row[0], 12) for row in rows] == [round(0.1 * k, 12) for k in range(11)]
    for t, ramp, gain, scale in rows:
        for name, got, want in [("ramp.y", ramp, 2 * t), ("gain.y", gain, 6 * t),
                                ("scale.y", scale, 3 * t)]:
            assert close(got, want), f"{name} at t = {t}: {got!r}, expected {want!r}"


def test_inspect_reads_the_vendor_annotated_description(tmp_path):
    fmus = pythonfmu_units.build(tmp_path)
    listing = agvsim("inspect", fmus["PyScale"]).stdout
    rows = [line.split() for line in listing.splitlines()]
    assert ["gain", "parameter", "Real"] in [r[:3] for r in rows], listing
    assert ["u", "input", "Real"] in [r[:3] for r in rows], listing
    assert ["y", "output", "Real"] in [r[:3] for r in rows], listing
