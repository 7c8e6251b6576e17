"""Feedforward under FMPy: it validates, and its V_ff is the steady state of
the BLDC armature (thesis eq. 7.17), R_a tau_m / K_m + K_w omega_m, for
table 7.1's design motor (robots/design.toml [motor]), here by hand."""
import fmpy
import fmpy.validation
import pytest

from conftest import fmu_path
from slave import Slave

R_A, K_M, K_W = 0.055, 0.1156, 0.095  # Ohm, N.m/A, V.s/rad (table 7.1)


@pytest.fixture
def feedforward() -> str:
    return fmu_path("Feedforward")


def test_fmpy_validation_finds_no_problem(feedforward):
    assert fmpy.validation.validate_fmu(feedforward) == []


@pytest.mark.parametrize(
    "tau_m, omega_m, by_hand",
    [
        # The end of the ch. 7.4 ramp, 0.5 m/s: 125 rad/s at the motor.
        (0.6, 125.0, 12.160467),
        # Cruise at 1 m/s (250 rad/s) on eq. 6.6's friction alone.
        (0.207 + 0.0042 * (250.0 - 0.01), 250.0, 24.348034),
        # Braking backwards.
        (-0.8, -40.0, -4.180623),
    ],
)
def test_simulated_v_ff_is_eq_7_17_in_steady_state(feedforward, tau_m, omega_m, by_hand):
    assert R_A * tau_m / K_M + K_W * omega_m == pytest.approx(by_hand, abs=1e-6)
    r = fmpy.simulate_fmu(
        feedforward,
        stop_time=0.1,
        output_interval=0.01,
        start_values={"tau_m": tau_m, "omega_m": omega_m},
        output=["V_ff"],
    )
    assert len(r) == 11
    assert r["V_ff"] == pytest.approx(R_A * tau_m / K_M + K_W * omega_m, rel=1e-12)


def test_the_output_follows_the_inputs_and_the_gain(feedforward):
    s = Slave(feedforward, "ff").start(gain=0.5)
    for tau_m, omega_m in [(0.0, 0.0), (0.3, 50.0), (1.2, 125.0)]:
        s.set(tau_m=tau_m, omega_m=omega_m)
        assert s.get("V_ff")[0] == pytest.approx(0.5 * (R_A * tau_m / K_M + K_W * omega_m), rel=1e-12)
        s.step(1e-3)
    s.close()


def test_a_zero_torque_constant_is_refused_by_name(feedforward, capsys):
    with pytest.raises(Exception, match="fmi2ExitInitializationMode"):
        fmpy.simulate_fmu(feedforward, stop_time=0.1, start_values={"motor.K_m": 0.0})
    # FMPy prints the FMU's log message.
    assert "motor.K_m must be finite and > 0" in capsys.readouterr().out
