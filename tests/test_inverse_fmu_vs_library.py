"""The InverseDynamics FMU under FMPy gives the same numbers as the library
(through `agvsim inverse`, which solves with agv_models directly): test 6c's
turn on a slope with a trailing cart, sample by sample."""
import csv
import math
import subprocess

import pytest

from conftest import agvsim_bin, fmu_path
from slave import Slave

CASE = {"slope_deg": 4.0, "slope_direction_deg": 30.0, "cart_mass": 100.0, "cart_x": -0.8, "cart_inertia": 20.0}

# FMU output -> inverse.csv column.
OUTPUTS = {
    "tau_L": "tau_L", "tau_R": "tau_R", "tau_mL": "tau_mL", "tau_mR": "tau_mR",
    "Fx_L": "f_c1x", "Fy_L": "f_c1y", "Fz_L": "f_c1z",
    "Fx_R": "f_c2x", "Fy_R": "f_c2y", "Fz_R": "f_c2z",
    "Fz_castor": "f_t3z", "use_L": "use_L", "use_R": "use_R",
}


def library_rows(tmp_path):
    out = tmp_path / "inverse"
    subprocess.run(
        [agvsim_bin(), "inverse", "--profile", "test6c", "--dt", "0.05", "--out", str(out),
         "--slope-deg", str(CASE["slope_deg"]), "--slope-direction-deg", str(CASE["slope_direction_deg"]),
         "--cart-mass", str(CASE["cart_mass"]), "--cart-x", str(CASE["cart_x"]),
         "--cart-inertia", str(CASE["cart_inertia"])],
        check=True, capture_output=True,
    )
    with open(out / "inverse.csv") as f:
        return [{k: float(v) for k, v in row.items()} for row in csv.DictReader(f)]


def test_the_fmu_equals_the_library_sample_by_sample(tmp_path):
    rows = library_rows(tmp_path)
    assert len(rows) > 100
    fmu = Slave(fmu_path("InverseDynamics"), "inverse").start(
        slope_angle=math.radians(CASE["slope_deg"]),
        slope_direction=math.radians(CASE["slope_direction_deg"]),
        m_L=CASE["cart_mass"], x_mL=CASE["cart_x"], I_Lzz=CASE["cart_inertia"],
    )
    castor_sides = set()
    for row in rows:
        fmu.set(v=row["v"], v_dot=row["v_dot"], omega=row["omega"], omega_dot=row["omega_dot"], psi=row["psi"])
        values = dict(zip(OUTPUTS, fmu.get(*OUTPUTS)))
        for name, column in OUTPUTS.items():
            # A lifted wheel's use is infinite; the FMU reports it as 1e6.
            expected = min(row[column], 1e6)
            assert values[name] == pytest.approx(expected, rel=1e-12, abs=1e-9), (row["time"], name)
        castor_front = fmu.read("castor_front")
        assert castor_front == row["castor_front"]
        assert fmu.read("safe") == row["safe"]
        castor_sides.add(castor_front)
        fmu.step(0.05)
    # Test 6c's 2 m/s^2 start puts the rear castor down, its braking the front.
    assert castor_sides == {0, 1}
    fmu.close()
