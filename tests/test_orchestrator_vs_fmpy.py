"""`agvsim run` against the same master written with FMPy.

`fmpy_master` reads the system's TOML (components, parameters, input start
values, connections, experiment, recording) and runs its FMUs as agvsim's
masters are specified to: initialization through the outputs' dependencies,
then fixed macro steps at t = start + k h, Gauss-Seidel (each component
reads the newest outputs, in summary.json's order) or Jacobi (every
component reads the previous point's outputs). Both run the same FMU
binaries, so every recorded value must agree to rounding.
"""
import csv
import json
import os
import pathlib
import subprocess
import tempfile
import tomllib
from typing import NamedTuple

import fmpy
import pytest

from conftest import agvsim_bin
from slave import Slave

SYSTEM = pathlib.Path(__file__).parent.parent / "systems" / "lifted_wheel.toml"


class Link(NamedTuple):
    """`to = factor * from + offset`; ends are (component, variable)."""
    src: tuple[str, str]
    dst: tuple[str, str]
    factor: float
    offset: float


def endpoint(text: str) -> tuple[str, str]:
    component, variable = text.strip().split(".", 1)
    return component, variable


def links_of(system: dict) -> list[Link]:
    """The connections, at the top or (as TOML reads a `connections` key
    after a component's table) inside a component's table."""
    raw = list(system.get("connections", []))
    for c in system["components"].values():
        raw += c.get("connections", [])
    links = []
    for c in raw:
        if isinstance(c, str):
            src, dst = c.split("->")
            c = {"from": src, "to": dst}
        links.append(Link(endpoint(c["from"]), endpoint(c["to"]),
                          c.get("factor", 1.0), c.get("offset", 0.0)))
    return links


def recorded_columns(system: dict, slaves: dict[str, Slave]) -> list[tuple[str, str]]:
    """recording.variables, else every non-String output in description
    order; then the plotted variables not among them."""
    names = system.get("recording", {}).get("variables")
    if names is None:
        columns = [(c, v.name) for c, s in slaves.items() for v in s.md.modelVariables
                   if v.causality == "output" and v.type != "String"]
    else:
        columns = [endpoint(n) for n in names]
    for plot in system.get("plots", []):
        x = plot.get("x", [])
        for name in ([x] if isinstance(x, str) else x) + plot["y"]:
            if endpoint(name) not in columns:
                columns.append(endpoint(name))
    return columns


def depends_on(slave: Slave, output: str) -> set[str]:
    """The inputs `output` depends on directly (ModelStructure/Outputs; no
    dependencies attribute, or not listed: every input)."""
    inputs = {v.name for v in slave.md.modelVariables if v.causality == "input"}
    unknown = next((u for u in slave.md.outputs if u.variable.name == output), None)
    if unknown is None or unknown.dependencies is None:
        return inputs
    return {v.name for v in unknown.dependencies} & inputs


def fmpy_master(system_toml_path, algorithm: str, order: list[str]):
    """Runs the system with FMPy; returns (column names, rows [t, *values])."""
    path = pathlib.Path(system_toml_path)
    system = tomllib.loads(path.read_text())
    e = system["experiment"]
    start, stop, h = e["start"], e["stop"], e["step"]
    steps = round((stop - start) / h)
    record_every = system.get("recording", {}).get("every", 1)
    components = system["components"]  # in description order
    links = links_of(system)

    with tempfile.TemporaryDirectory() as unpacked:
        slaves: dict[str, Slave] = {}
        try:
            # Instantiated: experiment, parameters, input start values.
            for name, c in components.items():
                fmu = str(path.parent / c["fmu"])
                s = slaves[name] = Slave(fmu, name, fmpy.extract(fmu, os.path.join(unpacked, name)))
                s.fmu.setupExperiment(startTime=start, stopTime=stop)
                for var, value in {**c.get("parameters", {}), **c.get("inputs", {})}.items():
                    s.write(var, value)

            columns = recorded_columns(system, slaves)
            fetched = {name: [] for name in slaves}  # read after each step
            for c, v in [l.src for l in links] + columns:
                if v not in fetched[c]:
                    fetched[c].append(v)
            values: dict[tuple[str, str], float] = {}

            def fetch(name):
                for var in fetched[name]:
                    values[name, var] = slaves[name].read(var)

            def set_inputs(name, sources):
                for l in links:
                    if l.dst[0] == name:
                        slaves[name].write(l.dst[1], l.factor * sources[l.src] + l.offset)

            rows = []

            def record(t):
                rows.append([t] + [values[c] for c in columns])

            # Initialization: each connected output is read once the
            # connected inputs it depends on are set, then drives its input.
            for s in slaves.values():
                s.fmu.enterInitializationMode()
            connected = {l.dst for l in links}
            ready: set[tuple[str, str]] = set()  # connected inputs set so far

            def needs(link):
                component, output = link.src
                return {(component, i) for i in depends_on(slaves[component], output)} & connected

            pending = list(links)
            while pending:
                link = next((l for l in pending if needs(l) <= ready), None)
                assert link is not None, "algebraic loop: agvsim iterates it, this master does not"
                values[link.src] = slaves[link.src[0]].read(link.src[1])
                slaves[link.dst[0]].write(link.dst[1], link.factor * values[link.src] + link.offset)
                ready.add(link.dst)
                pending.remove(link)
            for s in slaves.values():
                s.fmu.exitInitializationMode()
            for name in slaves:
                fetch(name)
            record(start)

            for k in range(steps):
                t = start + k * h
                # Jacobi: every input from the previous point's outputs;
                # Gauss-Seidel: from the newest ones.
                sources = dict(values) if algorithm == "jacobi" else values
                for name in order:  # Jacobi: any order gives the same
                    every = components[name].get("every", 1)
                    if k % every == 0:
                        set_inputs(name, sources)
                        slaves[name].fmu.doStep(currentCommunicationPoint=t,
                                                communicationStepSize=every * h)
                        fetch(name)
                done = k + 1
                if done % record_every == 0 or done == steps:
                    record(start + done * h)
            for s in slaves.values():
                s.fmu.terminate()
        finally:
            for s in slaves.values():
                s.fmu.freeInstance()
    return [f"{c}.{v}" for c, v in columns], rows


def read_results(path: pathlib.Path) -> tuple[list[str], list[list[float]]]:
    with open(path, newline="") as f:
        header, *rows = csv.reader(f)
    return header, [[float(x) for x in row] for row in rows]


def close(a: float, b: float) -> bool:
    return abs(a - b) <= 1e-12 * max(1.0, abs(b))


@pytest.mark.parametrize("algorithm", ["gauss-seidel", "jacobi"])
def test_agvsim_matches_an_fmpy_master(algorithm, tmp_path):
    out = tmp_path / "out"
    cmd = [agvsim_bin(), "run", str(SYSTEM), "--out", str(out), "--quiet"]
    if algorithm == "jacobi":
        cmd += ["--algorithm", "jacobi"]
    done = subprocess.run(cmd, capture_output=True, text=True)
    assert done.returncode == 0, f"{' '.join(cmd)} failed:\n{done.stdout}{done.stderr}"
    summary = json.loads((out / "summary.json").read_text())
    assert summary["algorithm"] == algorithm
    if algorithm == "gauss-seidel":
        assert summary["order"] == ["motor", "gear", "wheel"]
    header, got = read_results(out / "results.csv")

    columns, want = fmpy_master(SYSTEM, algorithm, summary["order"])

    assert header == ["time", *columns]
    assert len(got) == len(want) == 201  # t = 0, then every 10 of 2000 steps
    mismatches = [f"{name} at t = {w[0]}: agvsim {a!r}, FMPy {b!r}"
                  for g, w in zip(got, want)
                  for name, a, b in zip(header, g, w) if not close(a, b)]
    assert not mismatches, f"{len(mismatches)} values differ:\n" + "\n".join(mismatches[:10])
    # The comparison is not between two idle runs: the wheel spins up.
    assert max(abs(row[header.index("gear.omega_m")]) for row in want) > 1.0
