"""Shared fixtures: where the packaged FMUs are (`cargo xtask fmus`) and the
`agvsim` binary is (`cargo build -p agvsim`)."""
import os
import pathlib

import pytest

FMU_DIR = pathlib.Path(
    os.environ.get("AGVSIM_FMU_DIR", pathlib.Path(__file__).parent.parent / "target" / "fmus")
)


def agvsim_bin() -> str:
    """The `agvsim` binary: $AGVSIM_BIN, else target/debug/agvsim."""
    path = pathlib.Path(
        os.environ.get("AGVSIM_BIN", pathlib.Path(__file__).parent.parent / "target" / "debug" / "agvsim")
    )
    if not path.is_file():
        pytest.fail(f"{path} is missing: run `cargo build -p agvsim` first (or set AGVSIM_BIN)")
    return str(path)


def toml_path(path) -> str:
    """`path` for a TOML basic string: with forward slashes, which Windows
    takes too, so a Windows path's backslashes are not read as escapes
    (a quoted `D:` path with backslashes is no valid TOML)."""
    return pathlib.Path(path).as_posix()


def fmu_path(model_identifier: str) -> str:
    path = FMU_DIR / f"{model_identifier}.fmu"
    if not path.exists():
        pytest.fail(f"{path} is missing: run `cargo xtask fmus` first")
    return str(path)


@pytest.fixture
def bldc_motor() -> str:
    return fmu_path("BldcMotor")


@pytest.fixture
def gearbox() -> str:
    return fmu_path("Gearbox")
