"""agvsim sweeps on Dask (python/agvsim_dask): a LocalCluster of two worker
processes runs a small sweep to the same runs.csv and sweep.json as
`agvsim sweep --jobs 2` (apart from the timing columns), and a task that
kills its worker is retried and the sweep completes."""
import csv
import json
import os
import pathlib
import subprocess
import sys

import cloudpickle
import pytest
from distributed import Client, LocalCluster

import agvsim_dask
from conftest import agvsim_bin, fmu_path, toml_path

# The workers unpickle this module's task by value (they cannot import it).
cloudpickle.register_pickle_by_value(sys.modules[__name__])

SYSTEM = """[experiment]
stop = 1.0
step = 0.01
[components.src]
fmu = "{fmu}"
"""

# FirstOrder (x' = -k x, y = x): 3 x 2 x 2 = 12 cases.
SWEEP = """system = "system.toml"
require = ["y_end < 0.3"]

[[dimension]]
variable = "src.k"
values = [0.5, 1.0, 2.5]

[[dimension]]
variable = "src.x0"
values = [1, 3]

[[dimension]]
experiment = "stop"
values = [0.5, 1.2]

[[metric]]
name = "y_end"
final = "src.y"
"""


@pytest.fixture(scope="module")
def client():
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                      dashboard_address=None) as cluster, Client(cluster) as c:
        yield c


@pytest.fixture
def sweep_file(tmp_path):
    (tmp_path / "system.toml").write_text(SYSTEM.format(fmu=toml_path(fmu_path("FirstOrder"))))
    path = tmp_path / "sweep.toml"
    path.write_text(SWEEP)
    return path


def without_timing(out):
    """runs.csv without its wall_s column, and sweep.json without wall_s."""
    with open(out / "runs.csv", newline="") as f:
        rows = list(csv.reader(f))
    timing = rows[0].index("wall_s")
    runs = [[c for i, c in enumerate(row) if i != timing] for row in rows]
    summary = json.loads((out / "sweep.json").read_text())
    summary.pop("wall_s")
    return runs, summary


def test_a_local_cluster_gives_the_rows_of_a_local_sweep(client, sweep_file, tmp_path):
    local = tmp_path / "local"
    done = subprocess.run([agvsim_bin(), "sweep", str(sweep_file), "--jobs", "2", "--out",
                           str(local), "--quiet"], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    summary = agvsim_dask.run_sweep(sweep_file, tmp_path / "dask", client, agvsim=agvsim_bin(),
                                    progress_bar=False)
    assert summary["runs"] == 12 and summary["errored"] == 0
    assert without_timing(tmp_path / "dask") == without_timing(local)
    # 3 of the 12 pass `y_end = x0 exp(-k t) < 0.3`: x0 = 1 needs k t > ln(1/0.3) = 1.204
    # (k t = 1.25 and 3), x0 = 3 needs k t > ln(10) = 2.303 (k t = 3).
    rows = without_timing(local)[0]
    assert sum(1 for r in rows[1:] if r[rows[0].index("verdict")] == "pass") == 3


def die_once(agvsim, sweep, shard, shards, part):
    """`run_shard`, but the first attempt of shard 0 kills its worker."""
    flag = pathlib.Path(part).parent.parent / "died"  # beside the sweep's output
    if shard == 0 and not flag.exists():
        flag.write_text("once")
        os._exit(1)
    return agvsim_dask.run_shard(agvsim, sweep, shard, shards, part)


def test_a_task_that_kills_its_worker_is_retried_and_the_sweep_completes(client, sweep_file,
                                                                        tmp_path):
    out = tmp_path / "dask"
    parts = tmp_path / ".dask.parts"
    summary = agvsim_dask.run_sweep(sweep_file, out, client, agvsim=agvsim_bin(), shards=4,
                                    task=die_once, progress_bar=False)
    assert summary["runs"] == 12 and summary["errored"] == 0
    assert (tmp_path / "died").exists(), "shard 0's first attempt killed its worker"
    assert not parts.exists()  # the parts are merged and removed
    with open(out / "runs.csv", newline="") as f:
        assert len(list(csv.reader(f))) == 13
