"""The docked truck (issue 14) in another tool: FMPy simulates AgvBody with
a truck set by name, and drives systems/closed_loop_truck.toml (the closed
loop pulling 260 kg) through the FMPy master of test_orchestrator_vs_fmpy,
same step and order as agvsim: every recorded value agrees to 1e-9.

The loop run is the ch. 7.4 ramp cut at 3 s, as test_closed_loop_vs_fmpy's."""
import json
import pathlib
import subprocess

import fmpy

from conftest import FMU_DIR, agvsim_bin, fmu_path
from test_orchestrator_vs_fmpy import fmpy_master, read_results

SYSTEM = pathlib.Path(__file__).parent.parent / "systems" / "closed_loop_truck.toml"
ROBOTS = (pathlib.Path(__file__).parent.parent / "robots").resolve()
G = 9.81  # robots/design.toml


def test_a_truck_set_through_fmpy_stands_on_its_four_castors():
    # 200 kg, its mass centre 0.3 m behind the rod and centred on its
    # castors: at rest each carries a quarter of its weight.
    result = fmpy.simulate_fmu(
        fmu_path("AgvBody"), stop_time=0.2, output_interval=0.01,
        start_values={"m_L": 200.0, "I_Lzz": 30.0, "x_mL": -0.3},
        output=["Fz_truck_FL", "Fz_truck_FR", "Fz_truck_RL", "Fz_truck_RR", "x_truck", "f_tLx"])
    end = result[-1]
    loads = [end[f"Fz_truck_{c}"] for c in ["FL", "FR", "RL", "RR"]]
    assert abs(sum(loads) - 200.0 * G) < 1e-9 * 200.0 * G, loads
    assert all(abs(n - 200.0 * G / 4.0) < 0.05 for n in loads), loads
    assert abs(end["x_truck"] + 0.3) < 1e-3 and abs(end["f_tLx"]) < 0.5


def scenario_file(tmp_path) -> pathlib.Path:
    """closed_loop_truck.toml on the ramp, 3 s, FMUs from FMU_DIR."""
    text = SYSTEM.read_text().replace('"../target/fmus/', f'"{FMU_DIR}/')
    text = text.replace('"../robots/', f'"{ROBOTS}/')
    text = text.replace("stop = 24.5", "stop = 3.0")
    text = text.replace('[components.traj]\nfmu = "', '[components.traj]\nparameters = '
                        '{ turn_angle = 0.0, v_max = 0.5, a_max = 1.0 }\nfmu = "')
    path = tmp_path / "closed_loop_truck.toml"
    path.write_text(text)
    return path


def test_the_truck_loop_through_fmpy_equals_agvsim(tmp_path):
    system = scenario_file(tmp_path)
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
        assert worst <= 1e-9 * max(1.0, max(abs(g[i]) for g in got)), f"{name}: differ by {worst}"
    # The truck's 260 kg stand on its castors; on this 1 m/s2 ramp the
    # driving wheels slide (beyond the stiction speed v_s = 0.01 m/s: the
    # grip gives out from a 14 kg truck on, `cargo xtask truck`).
    end = got[-1]
    loads = sum(end[header.index(f"body.Fz_truck_{c}")] for c in ["FL", "FR", "RL", "RR"])
    assert abs(loads - 260.0 * G) < 1e-6 * 260.0 * G
    slip = header.index("body.slip_L")
    assert max(row[slip] for row in got) > 0.01
