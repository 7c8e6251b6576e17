"""Ch. 5 test 4 (systems/validation_ch5.toml: Trajectory -> InverseDynamics
-> AgvBody) through agvsim and through the FMPy master of
test_orchestrator_vs_fmpy (same step, same Gauss-Seidel order): the same
pose to 1e-6 m (issue 5)."""
import json
import pathlib
import subprocess

from conftest import agvsim_bin
from test_orchestrator_vs_fmpy import fmpy_master, read_results

SYSTEM = pathlib.Path(__file__).parent.parent / "systems" / "validation_ch5.toml"


def test_test_4_gives_the_same_pose_through_fmpy(tmp_path):
    out = tmp_path / "out"
    done = subprocess.run([agvsim_bin(), "run", str(SYSTEM), "--out", str(out), "--quiet"],
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    order = json.loads((out / "summary.json").read_text())["order"]
    assert order == ["traj", "inv", "body"]
    header, got = read_results(out / "results.csv")
    columns, want = fmpy_master(SYSTEM, "gauss-seidel", order)
    assert header == ["time", *columns] and len(got) == len(want)
    for name in ["body.x", "body.y", "body.psi"]:
        i = header.index(name)
        worst = max(abs(g[i] - w[i]) for g, w in zip(got, want))
        assert worst <= 1e-6, f"{name}: agvsim and FMPy differ by {worst}"
    # The robot drove the test: about 18.5 m of path, a quarter turn.
    end = got[-1]
    assert abs(end[header.index("body.psi")] - 1.5708) < 0.02
    assert end[header.index("body.x")] > 5.0
