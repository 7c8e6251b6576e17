"""report.html in a real browser: headless Chromium loads the report of a
run of the demo's system (systems/closed_loop.toml, cut at 2 s) and renders
it: the screenshot is not blank, every plot is in the page as an SVG
element (they are inline: nothing is fetched), and the browser logs no
console message and no failed load.

Skipped, saying why, where Chromium is not installed (.ci/run installs
Debian's `chromium`)."""
import pathlib
import shutil
import subprocess

import pytest
from PIL import Image

from conftest import FMU_DIR, agvsim_bin, toml_path

ROOT = pathlib.Path(__file__).parent.parent
PLOTS = 7  # systems/closed_loop.toml's [[plots]]


def chromium():
    for name in ["chromium", "chromium-browser", "google-chrome"]:
        path = shutil.which(name)
        if path:
            return path
    pytest.skip("Chromium is not installed (Debian: apt-get install chromium): "
                "the report's browser test needs it")


def browser(exe, *args):
    # --no-sandbox: CI runs as root; --enable-logging: console messages to stderr.
    return subprocess.run(
        [exe, "--headless", "--no-sandbox", "--disable-gpu", "--enable-logging=stderr", "--v=0",
         *args], capture_output=True, text=True, timeout=120)


def test_the_demo_report_renders_in_chromium(tmp_path):
    exe = chromium()
    text = (ROOT / "systems" / "closed_loop.toml").read_text()
    text = text.replace('"../target/fmus/', f'"{toml_path(FMU_DIR)}/')
    text = text.replace('"../robots/', f'"{toml_path(ROOT / "robots")}/')
    system = tmp_path / "closed_loop.toml"
    system.write_text(text)
    out = tmp_path / "out"
    run = subprocess.run([agvsim_bin(), "run", str(system), "--out", str(out), "--stop", "2",
                          "--quiet"], capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    page = (out / "report.html").resolve().as_uri()

    shot = tmp_path / "shot.png"
    r = browser(exe, "--window-size=1200,4000", f"--screenshot={shot}", page)
    assert shot.exists(), r.stderr
    image = Image.open(shot).convert("L")
    levels = image.histogram()  # pixels per grey level, 0 black .. 255 white
    dark, total = sum(levels[:128]), sum(levels)
    # Text, tables and seven plots: far more than a blank or an error page.
    assert dark > 0.01 * total, f"{dark} dark pixels of {total}"
    assert sum(1 for n in levels if n) > 50

    dom = browser(exe, "--dump-dom", page)
    assert dom.stdout.count("<svg") == PLOTS, dom.stdout[:500]
    logged = [line for line in r.stderr.splitlines() + dom.stderr.splitlines()
              if "CONSOLE" in line or "Failed to load" in line or "net::ERR" in line]
    assert logged == [], logged
