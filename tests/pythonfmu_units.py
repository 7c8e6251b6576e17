"""Two FMUs from a foreign exporter, pythonfmu, for the orchestrator's tests.

`build(dest_dir)` packs the slaves in tests/pythonfmu_slaves/ with pythonfmu:

- PyRamp: parameter `slope` (Real, fixed, start 1), output `y` = slope * time.
- PyScale: input `u` (Real, start 0), parameter `gain` (Real, fixed, start 2),
  output `y` = gain * u. Its modelDescription.xml gets vendor annotations
  afterwards: a `<VendorAnnotations>` element (just before ModelVariables, as
  the FMI 2.0 schema orders it) and an `<Annotations>` child in the
  ScalarVariable `u` (after its `<Real>`), as other tools write them.

Both compute their outputs for the end of the step, t + h, in do_step(t, h).

A pythonfmu FMU runs Python inside the host. In a Python host (FMPy in
pytest) it uses the host's interpreter and needs nothing. Its
binaries/linux64/*.so is not linked against libpython, though, so a non-Python
host such as the `agvsim` binary cannot even dlopen it ("undefined symbol:
_Py_NoneStruct") unless libpython is preloaded: pass `runtime_env()` to that
subprocess (pythonfmu's README documents the LD_PRELOAD). pythonfmu 0.7.0
ships binaries for linux64 and win64 only: `skip_where_it_cannot_run` skips
a test that runs the FMUs on another platform (macOS), saying so.
"""
from __future__ import annotations

import os
import pathlib
import shutil
import subprocess
import sys
import sysconfig
import tempfile
import xml.etree.ElementTree as ET
import zipfile

import fmpy
import pytest

SLAVES = pathlib.Path(__file__).parent / "pythonfmu_slaves"

#: The vendor annotation added to PyScale, for tests to look for.
VENDOR_TOOL = "SomeVendorTool"


def build(dest_dir: str | os.PathLike, *, can_get_and_set_state: bool = False) -> dict[str, str]:
    """Build PyRamp.fmu and PyScale.fmu (vendor-annotated) into dest_dir.

    Returns {"PyRamp": path, "PyScale": path}. With can_get_and_set_state the
    descriptions declare canGetAndSetFMUstate and canSerializeFMUstate
    (pythonfmu's --handle-state --serialize-state); by default they say
    false, as pythonfmu does, although its binary implements those calls.
    """
    dest = pathlib.Path(dest_dir)
    dest.mkdir(parents=True, exist_ok=True)
    paths = {}
    for name in ("PyRamp", "PyScale"):
        fmu = dest / f"{name}.fmu"
        cmd = [sys.executable, "-m", "pythonfmu", "build",
               "-f", str(SLAVES / f"{name}.py"), "-d", str(fmu)]
        if can_get_and_set_state:
            cmd += ["--handle-state", "--serialize-state"]
        # Own process: the builder imports the script, which must not stay in
        # the caller's sys.modules, and leaves no __pycache__ in tests/.
        env = {**os.environ, "PYTHONDONTWRITEBYTECODE": "1"}
        done = subprocess.run(cmd, env=env, capture_output=True, text=True)
        if done.returncode != 0 or not fmu.is_file():
            raise RuntimeError(f"pythonfmu build of {name} failed "
                               f"(is pythonfmu installed?):\n{done.stdout}{done.stderr}")
        paths[name] = str(fmu)
    add_vendor_annotations(paths["PyScale"], variable="u")
    return paths


def skip_where_it_cannot_run(fmu: str | os.PathLike) -> None:
    """pytest.skip, naming the platform, unless `fmu` holds a binary for
    the platform FMPy names this machine (binaries/<platform>/)."""
    with zipfile.ZipFile(fmu) as z:
        platforms = sorted({n.split("/")[1] for n in z.namelist()
                            if n.startswith("binaries/") and n.count("/") > 1})
    if fmpy.platform not in platforms:
        pytest.skip(f"pythonfmu built {pathlib.Path(fmu).name} for {', '.join(platforms)} "
                    f"only: no binaries/{fmpy.platform} to run here")


def add_vendor_annotations(fmu: str | os.PathLike, variable: str) -> None:
    """Rewrite fmu's modelDescription.xml with vendor annotations in place.

    Adds <VendorAnnotations> before <ModelVariables> and <Annotations> after
    the type element of the ScalarVariable named `variable`.
    """
    fmu = pathlib.Path(fmu)
    with zipfile.ZipFile(fmu) as z:
        root = ET.fromstring(z.read("modelDescription.xml"))

    def tool() -> ET.Element:
        t = ET.Element("Tool", name=VENDOR_TOOL)
        ET.SubElement(ET.SubElement(t, "Anything", x="1"), "Nested")
        return t

    # fmiModelDescription: ... LogCategories?, DefaultExperiment?,
    # VendorAnnotations?, ModelVariables, ModelStructure
    model_variables = root.find("ModelVariables")
    vendor = ET.Element("VendorAnnotations")
    vendor.append(tool())
    root.insert(list(root).index(model_variables), vendor)

    # ScalarVariable: (Real | Integer | ...), Annotations?
    sv = next(v for v in model_variables if v.get("name") == variable)
    annotations = ET.Element("Annotations")
    annotations.append(tool())
    sv.insert(1, annotations)

    ET.indent(root, space="\t")
    xml = ET.tostring(root, encoding="UTF-8", xml_declaration=True)

    with tempfile.NamedTemporaryFile(dir=fmu.parent, suffix=".fmu", delete=False) as tmp:
        with zipfile.ZipFile(fmu) as src, zipfile.ZipFile(tmp, "w") as dst:
            for info in src.infolist():
                data = xml if info.filename == "modelDescription.xml" else src.read(info)
                dst.writestr(info, data)
    shutil.move(tmp.name, fmu)


def runtime_env() -> dict[str, str]:
    """Environment a non-Python host (the agvsim binary) needs for these FMUs.

    LD_PRELOAD: this interpreter's shared libpython (the FMU's .so leaves the
    Python C API unresolved). PYTHONHOME: this interpreter's installation, so
    the embedded interpreter finds its standard library whatever python3 comes
    first on PATH (without it, PATH=/usr/bin:... picks Debian's Python 3.11.2
    prefix and fails with "No module named 'math'"). The slaves use only the
    standard library; pythonfmu itself is packed inside each FMU.

    Use as subprocess.run(..., env={**os.environ, **runtime_env()}). Not for
    the pytest process itself: FMPy there needs nothing.
    """
    if not sys.platform.startswith("linux"):
        return {}
    libdir = sysconfig.get_config_var("LIBDIR")
    soname = sysconfig.get_config_var("INSTSONAME") or ""
    libpython = pathlib.Path(libdir or "", soname)
    if not sysconfig.get_config_var("Py_ENABLE_SHARED") or not libpython.is_file():
        raise RuntimeError(f"{sys.executable} has no shared libpython ({libpython}): "
                           "a non-Python host cannot run pythonfmu FMUs with it")
    preload = " ".join(p for p in (str(libpython), os.environ.get("LD_PRELOAD", "")) if p)
    home = sys.base_prefix
    if sys.base_exec_prefix != sys.base_prefix:
        home += os.pathsep + sys.base_exec_prefix
    return {"LD_PRELOAD": preload, "PYTHONHOME": home}
