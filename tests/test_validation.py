"""FMPy's own validation finds no problem in any FMU we package."""
import fmpy.validation
import pytest

from conftest import fmu_path

MODELS = ["BldcMotor", "Gearbox", "SpeedController", "Trajectory", "InverseDynamics", "AgvBody", "Feedforward", "FirstOrder", "Gain", "Failing", "Relay"]


@pytest.mark.parametrize("model", MODELS)
def test_fmpy_validation_finds_no_problem(model):
    problems = fmpy.validation.validate_fmu(fmu_path(model))
    assert problems == []
