"""The docked truck (issue 14) in another tool: FMPy simulates AgvBody with
a truck set by name, and drives systems/closed_loop_truck.toml (the closed
loop pulling 260 kg) through the FMPy master of test_orchestrator_vs_fmpy,
same step and order as agvsim: every recorded value agrees to 1e-9.

The loop run is the ch. 7.4 ramp cut at 3 s, as test_closed_loop_vs_fmpy's."""
import pathlib

import fmpy

from conftest import fmu_path
from test_closed_loop_vs_fmpy import agvsim_equals_fmpy, scenario_file

SYSTEM = pathlib.Path(__file__).parent.parent / "systems" / "closed_loop_truck.toml"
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


def test_the_truck_loop_through_fmpy_equals_agvsim(tmp_path):
    header, got = agvsim_equals_fmpy(scenario_file(tmp_path, SYSTEM), tmp_path)
    # The truck's 260 kg stand on its castors; on this 1 m/s2 ramp the
    # driving wheels slide (beyond the stiction speed v_s = 0.01 m/s: the
    # grip gives out from a 14 kg truck on, `cargo xtask truck`).
    end = got[-1]
    loads = sum(end[header.index(f"body.Fz_truck_{c}")] for c in ["FL", "FR", "RL", "RR"])
    assert abs(loads - 260.0 * G) < 1e-6 * 260.0 * G
    slip = header.index("body.slip_L")
    assert max(row[slip] for row in got) > 0.01
