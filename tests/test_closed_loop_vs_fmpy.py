"""The closed loop of ch. 7.4 (systems/closed_loop.toml: Trajectory, two
SpeedControllers, BldcMotors and Gearboxes, AgvBody) through agvsim and
through the FMPy master of test_orchestrator_vs_fmpy, same step and same
Gauss-Seidel order: every recorded value agrees to 1e-9 (issue 6).

The run is the ch. 7.4 test (straight, 1 m/s2 ramp to 0.5 m/s) cut at 3 s:
the ramp, the controllers' first 60 samples and the start of the cruise,
enough to exercise every coupling while keeping the Python master short."""
import json
import pathlib
import subprocess

from conftest import FMU_DIR, agvsim_bin, toml_path
from test_orchestrator_vs_fmpy import fmpy_master, read_results

SYSTEM = pathlib.Path(__file__).parent.parent / "systems" / "closed_loop.toml"
ROBOTS = (pathlib.Path(__file__).parent.parent / "robots").resolve()

def scenario_file(tmp_path, system=SYSTEM) -> pathlib.Path:
    """`system` (a closed loop) on the ch. 7.4 test cut at 3 s, FMUs from FMU_DIR."""
    text = system.read_text().replace('"../target/fmus/', f'"{toml_path(FMU_DIR)}/')
    text = text.replace('"../robots/', f'"{toml_path(ROBOTS)}/')
    text = text.replace("stop = 24.5", "stop = 3.0")
    text = text.replace('[components.traj]\nfmu = "', '[components.traj]\nparameters = '
                        '{ turn_angle = 0.0, v_max = 0.5, a_max = 1.0 }\nfmu = "')
    path = tmp_path / system.name
    path.write_text(text)
    return path


def agvsim_equals_fmpy(system: pathlib.Path, tmp_path):
    """Runs `system` through agvsim and through the FMPy master; asserts every
    recorded value agrees to 1e-9; returns agvsim's header and rows."""
    out = tmp_path / "out"
    done = subprocess.run([agvsim_bin(), "run", str(system), "--out", str(out), "--quiet"],
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    order = json.loads((out / "summary.json").read_text())["order"]
    header, got = read_results(out / "results.csv")
    columns, want = fmpy_master(system, "gauss-seidel", order)
    assert header == ["time", *columns] and len(got) == len(want)
    for i, name in enumerate(header):
        worst = max(abs(g[i] - w[i]) for g, w in zip(got, want))
        assert worst <= 1e-9, f"{name}: agvsim and FMPy differ by {worst}"
    return header, got


def test_closed_loop_through_fmpy_equals_agvsim(tmp_path):
    header, got = agvsim_equals_fmpy(scenario_file(tmp_path), tmp_path)
    # The loop did its job: both motors follow the 250 rad/s^2 ramp to
    # 125 rad/s (0.5 m/s) within a few rad/s by the end.
    end = got[-1]
    for motor in ["gear_L.omega_m", "gear_R.omega_m"]:
        assert abs(end[header.index(motor)] - 125.0) < 5.0, (motor, end[header.index(motor)])
