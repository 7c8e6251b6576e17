"""Trajectory and InverseDynamics under FMPy: both validate; the trajectory
is test 4's nine-phase profile with the wheel references of eq. 5.1, and
with jerk limits its accelerations are continuous; the
inverse dynamics at rest gives test 1's forces, and a hard start tips the
load onto the rear castor."""
import math

import fmpy
import fmpy.validation
import numpy as np
import pytest

from conftest import fmu_path
from slave import Slave

# Test 4 (ch. 5, table 5.1) and the design robot.
V_MAX, A_MAX, OMEGA_MAX, ALPHA_MAX = 1.0, 0.25, 0.35, 0.35
T_REST, T_CRUISE, TURN = 1.0, 4.5, math.pi / 2
R, B1, N = 0.1, 0.25, 25.0


def breakpoints_of_test_4():
    """Phase boundaries and the values of v and omega there: both are
    piecewise linear between them."""
    t_ramp_v, t_ramp_w = V_MAX / A_MAX, OMEGA_MAX / ALPHA_MAX
    t_turn = TURN / OMEGA_MAX - t_ramp_w
    phases = [  # (duration, v at the end, omega at the end)
        (T_REST, 0.0, 0.0),
        (t_ramp_v, V_MAX, 0.0),
        (T_CRUISE, V_MAX, 0.0),
        (t_ramp_w, V_MAX, OMEGA_MAX),
        (t_turn, V_MAX, OMEGA_MAX),
        (t_ramp_w, V_MAX, 0.0),
        (T_CRUISE, V_MAX, 0.0),
        (t_ramp_v, 0.0, 0.0),
        (T_REST, 0.0, 0.0),
    ]
    t, v, w = [0.0], [0.0], [0.0]
    for duration, v_end, w_end in phases:
        t.append(t[-1] + duration)
        v.append(v_end)
        w.append(w_end)
    return np.array(t), np.array(v), np.array(w)


@pytest.fixture
def trajectory() -> str:
    return fmu_path("Trajectory")


@pytest.fixture
def inverse_dynamics() -> str:
    return fmu_path("InverseDynamics")


@pytest.mark.parametrize("model", ["Trajectory", "InverseDynamics"])
def test_fmpy_validation_finds_no_problem(model):
    assert fmpy.validation.validate_fmu(fmu_path(model)) == []


def test_trajectory_is_test_4_with_the_wheel_references_of_eq_5_1(trajectory):
    t_b, v_b, w_b = breakpoints_of_test_4()
    duration = t_b[-1]
    md = fmpy.read_model_description(trajectory)
    assert float(md.defaultExperiment.stopTime) == pytest.approx(duration, rel=1e-12)
    assert duration == pytest.approx(24.488, abs=1e-3)

    r = fmpy.simulate_fmu(trajectory, stop_time=24.49, output_interval=0.01)
    t = r["time"]
    assert t[-1] == pytest.approx(24.49)

    # v and omega are the piecewise-linear profile, within the limits.
    assert r["v"] == pytest.approx(np.interp(t, t_b, v_b), abs=1e-12)
    assert r["omega"] == pytest.approx(np.interp(t, t_b, w_b), abs=1e-12)
    assert r["v"].max() == pytest.approx(V_MAX, abs=1e-15)
    assert r["omega"].max() == pytest.approx(OMEGA_MAX, abs=1e-15)
    assert r["v"].min() >= -1e-15 and r["omega"].min() >= -1e-15
    assert set(np.round(np.abs(r["v_dot"]), 12)) <= {0.0, A_MAX}
    assert set(np.round(np.abs(r["omega_dot"]), 12)) <= {0.0, ALPHA_MAX}
    # The accelerations are the slopes of v and omega: a central difference
    # within a phase equals the sample's acceleration.
    inside = np.array(
        [not np.any(np.abs(t_b - s) < 0.011) for s in t[1:-1]], dtype=bool
    )
    dv = (r["v"][2:] - r["v"][:-2]) / (t[2:] - t[:-2])
    dw = (r["omega"][2:] - r["omega"][:-2]) / (t[2:] - t[:-2])
    assert dv[inside] == pytest.approx(r["v_dot"][1:-1][inside], abs=1e-9)
    assert dw[inside] == pytest.approx(r["omega_dot"][1:-1][inside], abs=1e-9)

    # The 90 degree turn, and a symmetric path (same cruise before and after).
    assert abs(r["psi"][-1] - math.pi / 2) < 1e-9
    assert r["x"][-1] == pytest.approx(r["y"][-1], rel=1e-12)

    # Eq. 5.1 and the gear ratio, at every point.
    v, w = r["v"], r["omega"]
    assert r["omega_L_ref"] == pytest.approx((v - B1 * w) / R, abs=1e-12)
    assert r["omega_R_ref"] == pytest.approx((v + B1 * w) / R, abs=1e-12)
    assert r["omega_mL_ref"] == pytest.approx(N * r["omega_L_ref"], rel=1e-15, abs=1e-12)
    assert r["omega_mR_ref"] == pytest.approx(N * r["omega_R_ref"], rel=1e-15, abs=1e-12)
    vd, wd = r["v_dot"], r["omega_dot"]
    assert r["omega_L_dot_ref"] == pytest.approx((vd - B1 * wd) / R, abs=1e-12)
    assert r["omega_R_dot_ref"] == pytest.approx((vd + B1 * wd) / R, abs=1e-12)


def test_a_spin_in_place_keeps_the_position(trajectory):
    # Test 7: v_max = 0, no cruise.
    r = fmpy.simulate_fmu(
        trajectory,
        stop_time=10.0,
        output_interval=0.05,
        start_values={"v_max": 0.0, "t_cruise": 0.0},
    )
    assert np.all(r["v"] == 0.0) and np.all(r["x"] == 0.0) and np.all(r["y"] == 0.0)
    assert abs(r["psi"][-1] - math.pi / 2) < 1e-12
    assert r["omega_L_ref"] == pytest.approx(-r["omega_R_ref"], abs=1e-15)


def test_a_jerk_limited_run_has_continuous_bounded_accelerations(trajectory):
    # Test 4 with |v''| <= 0.25 m/s^3 and |omega''| <= 0.7 rad/s^3: each v ramp
    # lasts 1/0.25 + 0.25/0.25 = 5 s, each omega ramp 0.35/0.35 + 0.35/0.7 =
    # 1.5 s, and the constant turn is shorter by the 0.5 s they gain.
    J, J_W, h = 0.25, 0.7, 1e-3
    t_v, t_w = V_MAX / A_MAX + A_MAX / J, OMEGA_MAX / ALPHA_MAX + ALPHA_MAX / J_W
    duration = 2 * (T_REST + t_v + T_CRUISE) + TURN / OMEGA_MAX + t_w
    r = fmpy.simulate_fmu(
        trajectory,
        stop_time=27.0,
        output_interval=h,
        start_values={"j_max": J, "j_omega_max": J_W},
    )
    t, v, a, w, al = r["time"], r["v"], r["v_dot"], r["omega"], r["omega_dot"]
    # No acceleration jump larger than the jerk limit allows in a step.
    assert np.abs(np.diff(a)).max() <= J * h * (1 + 1e-9)
    assert np.abs(np.diff(al)).max() <= J_W * h * (1 + 1e-9)
    assert np.abs(a).max() == pytest.approx(A_MAX, abs=1e-12)
    assert np.abs(al).max() == pytest.approx(ALPHA_MAX, abs=1e-12)
    # v and omega are the integrals of the accelerations (trapezoidal rule).
    v_int = np.concatenate([[0.0], np.cumsum((a[1:] + a[:-1]) / 2 * np.diff(t))])
    w_int = np.concatenate([[0.0], np.cumsum((al[1:] + al[:-1]) / 2 * np.diff(t))])
    assert v == pytest.approx(v_int, abs=1e-6)
    assert w == pytest.approx(w_int, abs=1e-6)
    # The first v ramp ends at t_rest + t_v, the last one t_rest before the end.
    assert v[np.searchsorted(t, T_REST + t_v - 0.01)] < V_MAX
    assert v[np.searchsorted(t, T_REST + t_v + 0.01)] == pytest.approx(V_MAX, abs=1e-15)
    stop = duration - T_REST
    assert v[t < stop - 0.01][-1] > 0.0 and np.all(v[t > stop + 1e-9] == 0.0)
    # Still the 90 degree turn, on a path symmetric about the diagonal.
    assert abs(r["psi"][-1] - TURN) < 1e-12
    assert r["x"][-1] == pytest.approx(r["y"][-1], rel=1e-12)


@pytest.mark.parametrize("name", ["j_max", "j_omega_max"])
def test_a_negative_jerk_limit_is_refused(trajectory, name):
    with pytest.raises(Exception):
        fmpy.simulate_fmu(trajectory, stop_time=1.0, start_values={name: -0.1})


def test_inverse_dynamics_at_rest_gives_test_1_and_a_hard_start_the_rear_castor(
    inverse_dynamics,
):
    # Without the castors' mass and geometry (as table A.3): the thesis's
    # mathematical model of test 1, 296.26 / 312.84 / 30.71 N (DESIGN section 8),
    # to the 0.02 N that the contacts' penetrations move by pitching it 0.2 mrad.
    point_castors = {"castor.m_c": 0.0, "castor.b_c": 0.0, "castor.lift": 0.0}
    table_a3 = Slave(inverse_dynamics, "table_a3").start(**point_castors)
    fz_l, fz_r, fz_c = table_a3.get("Fz_L", "Fz_R", "Fz_castor")
    assert fz_l == pytest.approx(296.26, abs=0.04)
    assert fz_r == pytest.approx(312.84, abs=0.04)
    assert fz_c == pytest.approx(30.71, abs=0.04)
    table_a3.close()

    # With them (the design robot, as AgvBody carries it): within 0.5 N of
    # the Adams model's test 1, 296.72 / 313.29 / 33.5 N.
    inv = Slave(inverse_dynamics, "inv").start()
    adams = [296.72, 313.29, 33.5]
    assert inv.get("Fz_L", "Fz_R", "Fz_castor") == pytest.approx(adams, abs=0.5)
    assert inv.read("castor_front") == 1.0
    assert inv.read("safe") == 1.0
    assert inv.get("tau_L", "tau_R") == pytest.approx([0.0, 0.0], abs=1e-12)

    # Test 6c's 2 m/s^2 tips the load onto the rear castor.
    inv.step(1e-3)
    inv.set(v=0.5, v_dot=2.0)
    assert inv.read("castor_front") == 0.0
    assert inv.get("Fz_castor")[0] > 0.0
    inv.close()


def test_trajectory_drives_inverse_dynamics_through_test_6c(trajectory, inverse_dynamics):
    # Test 6c (a_max = 2 m/s^2): the rear castor carries the robot exactly
    # while it accelerates, the front one the rest of the time.
    traj = Slave(trajectory, "traj").start(a_max=2.0)
    inv = Slave(inverse_dynamics, "inv").start()
    names = ["v", "v_dot", "omega", "omega_dot", "psi"]
    h = 0.01
    for _ in range(int(round(20.0 / h))):
        inv.set(**dict(zip(names, traj.get(*names))))
        accelerating = traj.get("v_dot")[0] > 0.0
        assert inv.read("castor_front") == (0.0 if accelerating else 1.0), traj.t
        fz = inv.get("Fz_L", "Fz_R", "Fz_castor")
        assert min(fz) > 0.0
        traj.step(h)
        inv.step(h)
    traj.close()
    inv.close()
