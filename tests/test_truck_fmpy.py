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


def test_a_towed_truck_through_fmpy_hangs_behind_its_hitch_on_the_stretched_bar():
    # On the tow bar (a pin, 1e5 N/m), hitched 0.35 m behind the logic centre,
    # facing uphill on 3 degrees: the bar carries the truck's weight along the
    # slope, m_L g sin(3 deg) = 102.7 N, pulling the robot back, and the truck
    # hangs 0.6 m behind the hitch plus the bar's stretch, 102.7 N / k.
    import math
    m_L, k, alpha = 200.0, 1e5, math.radians(3.0)
    result = fmpy.simulate_fmu(
        fmu_path("AgvBody"), stop_time=0.01, output_interval=0.01,
        start_values={"m_L": m_L, "I_Lzz": 30.0, "x_mL": -0.6, "tow_bar": True, "k_tow": k,
                      "hitch.x_L": -0.35, "slope_angle": alpha, "slope_direction": math.pi},
        output=["f_tLx", "x_truck", "x", "pitch", "Fz_truck_FL", "Fz_truck_FR", "Fz_truck_RL",
                "Fz_truck_RR", "psi_truck"])
    start = result[0]
    pull = m_L * G * math.sin(alpha)
    assert abs(-start["f_tLx"] - pull) < 1e-3 * pull, start["f_tLx"]
    # The rod's tip 0.3 m above the axle leans with the robot's pitch.
    lean = 0.3 * math.sin(start["pitch"])
    behind = start["x"] + lean - start["x_truck"]
    assert abs(behind - (0.35 + 0.6 + pull / k)) < 5e-5, (behind, lean)
    loads = sum(start[f"Fz_truck_{c}"] for c in ["FL", "FR", "RL", "RR"])
    assert abs(loads - m_L * G * math.cos(alpha)) < 1e-9 * m_L * G
    assert start["psi_truck"] == 0.0
