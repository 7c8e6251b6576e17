"""`cargo xtask fmus --merge`: per-platform folders made here from the built
FirstOrder (this platform's library, plus renamed copies of it standing in
for the other two platforms' builds) are merged into one FMU. FMPy's
validator accepts it, and FMPy simulates it on this platform to exactly the
result of the unmerged FMU (and to y = exp(-t), the unit's defaults x0 = 1,
k = 1, g = 0). A description that differs between the folders in one
variable, or in the GUID, is refused naming the unit and the difference.
Unpacked into a folder with a space, the unit names in its debug log the
resource folder FMPy passed (as a file URI) as the folder FMPy unpacked."""
import json
import math
import os
import pathlib
import re
import subprocess
import sys
import zipfile

import fmpy
import numpy as np
import pytest
from fmpy.validation import validate_fmu

from conftest import fmu_path

UNIT = "FirstOrder"
EXTENSIONS = {"linux64": "so", "win64": "dll", "darwin64": "dylib"}
ROOT = pathlib.Path(__file__).parent.parent


def xtask() -> str:
    """The xtask binary: $AGVSIM_XTASK (`cargo xtask test` sets it), else
    target/debug/xtask."""
    exe = ".exe" if os.name == "nt" else ""
    path = pathlib.Path(os.environ.get("AGVSIM_XTASK", ROOT / "target" / "debug" / f"xtask{exe}"))
    if not path.is_file():
        pytest.fail(f"{path} is missing: run `cargo build -p xtask` first (or set AGVSIM_XTASK)")
    return str(path)


def source():
    """The built unit's entries outside binaries/ and this platform's library."""
    if fmpy.platform not in EXTENSIONS:
        pytest.skip(f"FMPy's platform {fmpy.platform} is none of {sorted(EXTENSIONS)}")
    library = f"binaries/{fmpy.platform}/{UNIT}.{EXTENSIONS[fmpy.platform]}"
    with zipfile.ZipFile(fmu_path(UNIT)) as z:
        shared = {n: z.read(n) for n in z.namelist() if not n.startswith("binaries/")}
        return shared, z.read(library)


def per_platform(tmp_path, edit=None):
    """One folder per platform, each with the unit holding that platform's
    library only; `edit` rewrites win64's modelDescription.xml. The folders."""
    shared, library = source()
    folders = []
    for platform, extension in EXTENSIONS.items():
        folder = tmp_path / platform
        folder.mkdir()
        with zipfile.ZipFile(folder / f"{UNIT}.fmu", "w", zipfile.ZIP_DEFLATED) as z:
            for name, data in shared.items():
                if name == "modelDescription.xml" and platform == "win64" and edit:
                    data = edit(data.decode()).encode()
                z.writestr(name, data)
            z.writestr(f"binaries/{platform}/{UNIT}.{extension}", library)
        folders.append(str(folder))
    return folders


def merge(folders, out):
    return subprocess.run(
        [xtask(), "fmus", "--merge", *folders, "--out", str(out)],
        capture_output=True,
        text=True,
        timeout=60,
    )


def simulate(path):
    return fmpy.simulate_fmu(path, stop_time=1.0, output_interval=0.01)


def test_the_merged_fmu_holds_all_platforms_validates_and_simulates_as_the_unmerged(tmp_path):
    out = tmp_path / "merged"
    run = merge(per_platform(tmp_path), out)
    assert run.returncode == 0, run.stderr
    merged = out / f"{UNIT}.fmu"
    with zipfile.ZipFile(merged) as z:
        binaries = sorted(n for n in z.namelist() if n.startswith("binaries/"))
    assert binaries == sorted(f"binaries/{p}/{UNIT}.{e}" for p, e in EXTENSIONS.items())

    assert validate_fmu(str(merged)) == []
    alone, together = simulate(fmu_path(UNIT)), simulate(str(merged))
    assert alone.dtype.names == together.dtype.names == ("time", "y")
    for name in alone.dtype.names:
        assert np.array_equal(alone[name], together[name]), name
    # The run is the unit's: y = x0 exp(-k t) with the defaults.
    assert len(together) == 101
    assert together["y"][-1] == pytest.approx(math.exp(-1.0), rel=1e-9)


def guid_of(xml):
    return re.search(r'guid="([^"]*)"', xml).group(1)


@pytest.mark.parametrize(
    "edit, difference",
    [
        # k's start (the Real with min="0" is k's, the only one).
        (
            lambda xml: xml.replace('<Real min="0" start="1"/>', '<Real min="0" start="2"/>', 1),
            lambda xml: r'ScalarVariable[name="k"]/Real[1]: start is "1" in ',
        ),
        (
            lambda xml: xml.replace(guid_of(xml), "{00000000-0000-0000-0000-000000000000}", 1),
            lambda xml: f'guid is "{guid_of(xml)}" in ',
        ),
    ],
    ids=["variable", "guid"],
)
def test_a_description_that_differs_is_refused_naming_unit_and_difference(tmp_path, edit, difference):
    out = tmp_path / "merged"
    folders = per_platform(tmp_path, edit)
    run = merge(folders, out)
    assert run.returncode != 0
    xml, _ = source()
    xml = xml["modelDescription.xml"].decode()
    assert edit(xml) != xml, "the edit changes nothing"
    assert f"{UNIT}: modelDescription.xml differs between {folders[0]} and {folders[1]}" in run.stderr
    assert difference(xml) in run.stderr, run.stderr
    assert not (out / f"{UNIT}.fmu").exists()



# FMPy (0.3.30) routes every FMI 2.0 logger through a C proxy that keeps the
# Python logger in one process-wide static, s_logger (fmpy/logging,
# native/src/logging/logging.c: `addLoggerProxy` overwrites it, `logMessage`
# calls it). FMPy's default callbacks also go through the proxy, so after
# `simulate_fmu(..., logger=f)` returns and FMPy frees f's ctypes closure,
# the next FMU simulated without a logger that logs anything calls freed
# memory: the segfault that made commit 7e6aea3 drop this test (gdb: frame
# #1 logMessage in FMPy's logging.so, frame #0 the freed closure). A run
# with a logger of its own therefore runs in a Python process of its own.
LOGGED_RUN = """
import json, sys, fmpy
messages = []
def logger(environment, instance, status, category, message):
    messages.append(message.decode())
fmpy.simulate_fmu(sys.argv[1], stop_time=0.1, debug_logging=True, logger=logger)
print(json.dumps(messages))
"""


def messages_of_a_logged_run(path) -> list[str]:
    """What the unit at `path` logs to a Python logger in FMPy with debug
    logging on, run in a child process (see LOGGED_RUN)."""
    run = subprocess.run(
        [sys.executable, "-c", LOGGED_RUN, str(path)], capture_output=True, text=True, timeout=60
    )
    assert run.returncode == 0, run.stderr
    return json.loads(run.stdout.splitlines()[-1])


def test_the_unit_reads_fmpys_resource_location_as_the_folder_fmpy_unpacked(tmp_path):
    """FMPy passes `Path(unzipdir, "resources").as_uri()`, `file:///C:/...`
    on Windows; the unit's debug log names the folder it read from it."""
    out = tmp_path / "merged"
    assert merge(per_platform(tmp_path), out).returncode == 0
    unpacked = tmp_path / "unpacked with spaces"
    fmpy.extract(str(out / f"{UNIT}.fmu"), unzipdir=str(unpacked))
    messages = messages_of_a_logged_run(unpacked)
    said = [m for m in messages if m.startswith("fmi2Instantiate: ")]
    assert len(said) == 1, messages[:5]
    assert said[0].startswith("fmi2Instantiate: resources in "), said
    folder = said[0].removeprefix("fmi2Instantiate: resources in ")
    assert pathlib.Path(folder) == unpacked / "resources"


def test_fmpys_default_callbacks_call_the_last_logger_a_simulation_was_given():
    """Why a logged run runs apart (LOGGED_RUN): after a logger went
    through FMPy's proxy, a message to FMPy's default callbacks reaches
    that logger, not FMPy's printer. Run apart itself, the logger kept
    alive. Should this fail, FMPy keeps loggers per instance and
    `messages_of_a_logged_run` may run in this process again."""
    script = """
import ctypes
from fmpy.fmi2 import defaultCallbacks, fmi2CallbackFunctions, fmi2CallbackLoggerTYPE
from fmpy.logging import addLoggerProxy
got = []
callbacks = fmi2CallbackFunctions()
callbacks.logger = fmi2CallbackLoggerTYPE(lambda *args: got.append(args[4]))
addLoggerProxy(ctypes.byref(callbacks))
defaultCallbacks.logger(None, b"unit", 0, b"logCalls", b"to the default callbacks")
print(got)
"""
    run = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=60)
    assert run.returncode == 0, run.stderr
    assert run.stdout.strip() == "[b'to the default callbacks']"
