"""FMPy's SSP simulation against `agvsim run` of the same packaged SSP.

The SSP is `agvsim export-ssp` of the ch. 5 validation system
(systems/validation_ch5.toml: Trajectory -> InverseDynamics -> AgvBody).
The variant keeps within what `fmpy.ssp.simulation.simulate_ssp` does:
it steps every component from the previous point's outputs (Jacobi), so
agvsim runs with algorithm = "jacobi"; it ignores the .ssv and parameter
bindings, so the system's only parameter (body.castor_friction = false) is
the FMU's default; it ignores transformations, units and the
DefaultExperiment, so there are none on the connections and stop time and
step are passed to it; and it starts every connector at 0, which is what
agvsim's initialization gives here, since the robot rests for t_rest = 1 s
and every connected output is 0 at t = 0. The step is 1/64 s so that
FMPy's `time += step` stays exact. FMPy's row at t_k holds the outputs
after the step to t_k + h, agvsim's row k+1. Both run the same FMU
binaries, so the values agree bit for bit.
"""
import csv
import pathlib
import subprocess
import tempfile

from fmpy.ssp.simulation import simulate_ssp

from conftest import FMU_DIR, agvsim_bin, toml_path

SYSTEM = pathlib.Path(__file__).parent.parent / "systems" / "validation_ch5.toml"
ROBOTS = (pathlib.Path(__file__).parent.parent / "robots").resolve()
STEP = 1.0 / 64
STOP = 2.0
COLUMNS = ["traj.v", "traj.psi", "inv.tau_L", "inv.tau_R", "body.x", "body.y", "body.psi", "body.v"]


def test_fmpy_runs_the_exported_ssp_as_agvsim_does_in_jacobi_mode():
    text = SYSTEM.read_text()
    text = text.replace('"../target/fmus/', f'"{toml_path(FMU_DIR.resolve())}/')
    text = text.replace('"../robots/', f'"{toml_path(ROBOTS)}/')
    text = text.replace('algorithm = "gauss-seidel"', 'algorithm = "jacobi"')
    text = text.replace("stop = 24.5", f"stop = {STOP}").replace("step = 1e-3", f"step = {STEP}")
    text = text.replace("every = 10", "every = 1")
    with tempfile.TemporaryDirectory() as tmp:
        tmp = pathlib.Path(tmp)
        toml = tmp / "variant.toml"
        toml.write_text(text)
        ssp = tmp / "variant.ssp"
        subprocess.run([agvsim_bin(), "export-ssp", str(toml), "--out", str(ssp)], check=True)
        out = tmp / "out"
        subprocess.run([agvsim_bin(), "run", str(ssp), "--out", str(out), "--quiet"], check=True)
        with open(out / "results.csv") as f:
            rows = list(csv.DictReader(f))
        fmpy = simulate_ssp(str(ssp), stop_time=STOP, step_size=STEP)

    assert len(rows) == round(STOP / STEP) + 1 == len(fmpy) + 1
    for k, row in enumerate(fmpy):
        for name in COLUMNS:
            assert float(rows[k + 1][name]) == row[name], (name, row["time"])
    # The robot moved: the comparison is not of a robot at rest.
    assert float(rows[-1]["body.x"]) > 0.05
