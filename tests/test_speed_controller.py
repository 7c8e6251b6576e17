"""SpeedController under FMPy: its samples are the Tustin difference equation
of thesis eq. 7.30, computed here in numpy from the factored first-order
sections, whatever the output interval; the inputs are sampled at t = k Ts;
the zero-order-hold method matches the modal form of C(s); the limit holds
and releases at once."""
import math

import fmpy
import numpy as np
import pytest

from conftest import fmu_path
from slave import Slave

TS = 0.05  # s, ch. 7.3
K = 23.75  # V/rad, eq. 7.22
LAGS = [(0.004, 0.001), (0.0004, 0.0001)]  # (z, p) rad/s, eq. 7.30


@pytest.fixture
def speed_controller() -> str:
    return fmu_path("SpeedController")


def tustin_sections():
    """Each factor of C(s) with s = (2/Ts)(1 - q)/(1 + q), q = 1/z, as
    (b0, b1, a1) of (b0 + b1 q)/(1 + a1 q)."""
    c = 2.0 / TS
    sections = [(K * TS / 2, K * TS / 2, -1.0)]
    for z, p in LAGS:
        d0 = 1 + c / p
        sections.append(((1 + c / z) / d0, (1 - c / z) / d0, (1 - c / p) / d0))
    return sections


def cascade(e: np.ndarray) -> np.ndarray:
    """The Tustin sections in cascade on the error samples e, from rest."""
    signal = np.array(e, dtype=float)
    for b0, b1, a1 in tustin_sections():
        out = np.empty_like(signal)
        x_prev = y_prev = 0.0
        for k, x in enumerate(signal):
            out[k] = b0 * x + b1 * x_prev - a1 * y_prev
            x_prev, y_prev = x, out[k]
        signal = out
    return signal


def zoh_modal(e: np.ndarray) -> np.ndarray:
    """The step-invariant equivalent of C(s) = K/s + sum R_i/(s + p_i), mode
    by mode (each exact): R_i = -K (1 - p_i/z_i) prod_j (1 - p_i/z_j)/(1 - p_i/p_j)."""
    u = np.zeros(len(e))
    integral = K * TS * np.concatenate(([0.0], np.cumsum(e)[:-1]))
    u += integral
    for i, (z_i, p_i) in enumerate(LAGS):
        residue = -K * (1 - p_i / z_i)
        for j, (z_j, p_j) in enumerate(LAGS):
            if j != i:
                residue *= (1 - p_i / z_j) / (1 - p_i / p_j)
        r, gain = math.exp(-p_i * TS), -math.expm1(-p_i * TS) / p_i
        y = 0.0
        for k in range(len(e)):
            u[k] += y
            y = r * y + residue * gain * e[k]
    return u


@pytest.mark.parametrize("per_sample", [1, 10])
def test_step_response_is_the_tustin_difference_equation(speed_controller, per_sample):
    h = TS / per_sample
    result = fmpy.simulate_fmu(
        speed_controller,
        start_time=0.0,
        stop_time=10.0,
        output_interval=h,  # FMPy's communication step for Co-Simulation
        start_values={"omega_ref": 1.0},
        output=["V_a", "error"],
    )
    t = result["time"]
    assert len(t) == 200 * per_sample + 1
    k = np.floor(t / TS + 1e-9).astype(int)
    expected = cascade(np.ones(k[-1] + 1))[k]
    assert expected[-1] > 10.0  # a real range for the relative check
    assert np.allclose(result["V_a"], expected, rtol=1e-12, atol=1e-12)
    assert np.all(result["error"] == 1.0)


def test_samples_take_the_inputs_set_at_their_instant(speed_controller):
    per_sample, n = 5, 100
    s = Slave(speed_controller, "varying").start(omega_ref=1.0)

    def meas(t):
        return 0.5 * math.sin(3 * t)

    def u_ff(t):
        return 2 * math.cos(t)

    expected = cascade([1.0 - meas(k * TS) for k in range(n)]) + [u_ff(k * TS) for k in range(n)]
    h = TS / per_sample
    for i in range(n * per_sample):
        t = i * h
        s.set(omega_meas=meas(t), u_ff=u_ff(t))
        assert s.get("V_a")[0] == pytest.approx(expected[i // per_sample], rel=1e-12, abs=1e-12)
        s.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
    s.close()


def test_zoh_method_matches_the_modal_form(speed_controller):
    s = Slave(speed_controller, "zoh")
    s.write("method", 2)  # 1 = tustin, 2 = zoh, 3 = forward-euler, 4 = backward-euler
    s.start(**{"supply.V_max": 0.0}, omega_ref=10.0)
    assert s.read("method") == 2
    expected = zoh_modal(np.full(200, 10.0))
    got = []
    for _ in range(200):
        got.append(s.get("V_a")[0])
        s.step(TS)
    assert got[0] == 0.0  # a hold has no feedthrough
    assert np.allclose(got, expected, rtol=1e-12, atol=1e-12)
    s.close()


def test_the_limit_holds_and_releases_at_once(speed_controller):
    v_max = 12.0
    s = Slave(speed_controller, "limit").start(**{"supply.V_max": v_max}, omega_ref=100.0)
    for _ in range(400):  # 20 s pushed against the limit
        assert abs(s.get("V_a")[0]) <= v_max
        s.step(TS)
    assert s.get("V_a")[0] == v_max and s.read("saturated") == 1.0
    s.set(omega_meas=105.0)  # the error reverses
    after = []
    for _ in range(3):
        after.append(s.get("V_a")[0])
        s.step(TS)
    assert after[0] < v_max and after[2] < after[1] < after[0]
    s.close()


def test_a_step_past_a_sample_is_refused(speed_controller):
    s = Slave(speed_controller, "straddle").start()
    with pytest.raises(Exception, match="fmi2DoStep"):
        s.step(2 * TS)
    s.fmu.freeInstance()
