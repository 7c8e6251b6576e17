"""The hand-written Foreign FMU (fmus/test/foreign) through FMPy, the second
opinion on what a standard host makes of it: FMPy's validation finds no
problem, its simulation follows the exact x(t) = x0 + k (t - t0) from a start
set on the output x, it stops where the FMU asks to end the run
(fmi2Discard + fmi2Terminated), and its logger, which formats the variadic
arguments, shows the finished messages."""
import fmpy
import fmpy.validation
import numpy as np
import pytest

from conftest import fmu_path


@pytest.fixture
def foreign() -> str:
    return fmu_path("Foreign")


def test_fmpy_validation_finds_no_problem(foreign):
    assert fmpy.validation.validate_fmu(foreign) == []


def test_x_is_exact_and_the_run_stops_at_t_terminate(foreign):
    x0, k = 2.0, 0.5
    result = fmpy.simulate_fmu(
        foreign,
        start_time=0.0,
        stop_time=2.0,
        output_interval=0.1,
        start_values={"x": x0, "k": k, "t_terminate": 1.0},
        output=["x", "counter"],
    )
    t = result["time"]
    assert t[-1] == pytest.approx(1.0, abs=1e-12), "FMPy stops at fmi2LastSuccessfulTime"
    # FMPy records the last successful time once more (forced) when it stops.
    np.testing.assert_allclose(np.unique(t), np.arange(11) * 0.1, rtol=0, atol=1e-12)
    np.testing.assert_allclose(result["x"], x0 + k * t, rtol=0, atol=1e-12)
    np.testing.assert_array_equal(result["counter"], np.round(t / 0.1))


def test_fmpy_shows_the_formatted_log_messages(foreign):
    messages = []

    def logger(_env, _instance, status, _category, message):
        messages.append((status, message.decode()))

    fmpy.simulate_fmu(
        foreign,
        stop_time=2.0,
        output_interval=0.1,
        start_values={"label": "left", "t_terminate": 0.5},
        logger=logger,
    )
    assert (0, "left has 3 items (0.500)") in messages
    # FMPy names the instance after the model identifier.
    assert (2, "Foreign: the simulation ends at t = 0.5 s") in messages
