"""BldcMotor under FMPy: the RL step response (thesis eq. 7.17, table 7.1),
independent instances, and FMU state round trips."""
import fmpy
import numpy as np
import pytest

from slave import Slave

R_A, L_A, K_W = 0.055, 0.150e-3, 0.095  # table 7.1


def rl_step(t, v_a, omega_m):
    """i_a(t) of the armature circuit from rest, V_a and omega_m held."""
    return (v_a - K_W * omega_m) / R_A * (1.0 - np.exp(-t * R_A / L_A))


@pytest.mark.parametrize("h", [1e-5, 1e-3, 5e-2])
def test_current_is_the_rl_step_response_at_every_output_point(bldc_motor, h):
    v_a, omega_m = 24.0, 50.0
    result = fmpy.simulate_fmu(
        bldc_motor,
        start_time=0.0,
        stop_time=0.2,
        output_interval=h,  # FMPy's communication step for Co-Simulation
        start_values={"V_a": v_a, "omega_m": omega_m},
        output=["i_a", "tau_m", "emf"],
    )
    t = result["time"]
    assert len(t) == round(0.2 / h) + 1
    expected = rl_step(t, v_a, omega_m)
    error = np.abs(result["i_a"] - expected)
    assert np.all(error <= 1e-9 * np.abs(expected) + 1e-9), error.max()
    assert np.allclose(result["tau_m"], 0.1156 * result["i_a"], rtol=1e-15, atol=0)
    assert np.all(result["emf"] == K_W * omega_m)


def test_two_instances_in_one_process_keep_separate_state(bldc_motor):
    a = Slave(bldc_motor, "a").start(V_a=24.0)
    b = Slave(bldc_motor, "b", unzipdir=a.unzipdir).start(V_a=12.0, omega_m=20.0)
    for _ in range(20):
        a.step(1e-4)
        b.step(1e-4)
    t = 20 * 1e-4
    assert a.get("i_a")[0] == pytest.approx(rl_step(t, 24.0, 0.0), rel=1e-12)
    assert b.get("i_a")[0] == pytest.approx(rl_step(t, 12.0, 20.0), rel=1e-12)
    a.close()
    b.close()


def test_get_state_step_set_state_step_repeats_bit_for_bit(bldc_motor):
    s = Slave(bldc_motor, "state").start(V_a=24.0, omega_m=30.0)
    s.step(1e-3)
    state = s.fmu.getFMUstate()
    t0 = s.t
    s.step(1e-3)
    first = s.get("i_a", "tau_m")
    s.step(1e-3)
    assert s.get("i_a") != first[:1]

    s.fmu.setFMUstate(state)
    s.t = t0
    s.step(1e-3)
    assert s.get("i_a", "tau_m") == first  # float equality: bitwise

    data = s.fmu.serializeFMUstate(state)
    s.step(1e-3)
    restored = s.fmu.deSerializeFMUstate(data)
    s.fmu.setFMUstate(restored)
    s.t = t0
    s.step(1e-3)
    assert s.get("i_a", "tau_m") == first
    s.fmu.freeFMUstate(restored)
    s.fmu.freeFMUstate(state)
    s.close()

