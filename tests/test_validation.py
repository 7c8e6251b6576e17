"""FMPy's own validation finds no problem in any of our FMUs."""
import fmpy.validation
import pytest

from conftest import fmu_path


@pytest.mark.parametrize("model", ["BldcMotor", "Gearbox"])
def test_fmpy_validation_finds_no_problem(model):
    problems = fmpy.validation.validate_fmu(fmu_path(model))
    assert problems == []
