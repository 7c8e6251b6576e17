"""Benchmark: the same 64-case sweep through `agvsim sweep --jobs 2` and
through agvsim_dask on a LocalCluster of 2 worker processes, alternating
(A B A B ...), the medians and their ratio (issue 15's target: Dask within
25 % of --jobs 2). The cases: systems/closed_loop.toml's first 0.5 s with
the Trajectory's v_max scattered, as `cargo bench -p agvsim --bench sweep`.

    target/venv/bin/python python/agvsim_dask/bench_dask.py [--rounds 5]

It needs the packaged FMUs (`cargo xtask fmus`) and a release agvsim
(`cargo build --release -p agvsim`, or $AGVSIM_BIN)."""
import argparse
import os
import pathlib
import statistics
import subprocess
import tempfile
import time

from distributed import Client, LocalCluster

from agvsim_dask import run_sweep

ROOT = pathlib.Path(__file__).resolve().parents[2]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rounds", type=int, default=5)
    parser.add_argument("--cases", type=int, default=64)
    args = parser.parse_args()
    agvsim = os.environ.get("AGVSIM_BIN", str(ROOT / "target" / "release" / "agvsim"))
    with tempfile.TemporaryDirectory() as tmp:
        tmp = pathlib.Path(tmp)
        sweep = tmp / "sweep.toml"
        sweep.write_text(
            f'system = "{ROOT / "systems" / "closed_loop.toml"}"\nkeep = "none"\n'
            '[[dimension]]\nexperiment = "stop"\nvalues = [0.5]\n'
            f'[[dimension]]\nvariable = "traj.v_max"\nuniform = [0.4, 0.6]\nsamples = {args.cases}\n'
            '[[metric]]\nname = "use_L"\npeak = "body.use_L"\n')
        local, dask = [], []
        with LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                          dashboard_address=None) as cluster, Client(cluster) as client:
            for k in range(args.rounds):
                out = tmp / f"local{k}"
                began = time.perf_counter()
                subprocess.run([agvsim, "sweep", str(sweep), "--jobs", "2", "--out", str(out),
                                "--quiet"], check=True)
                local.append(time.perf_counter() - began)
                began = time.perf_counter()
                run_sweep(sweep, tmp / f"dask{k}", client, agvsim=agvsim, progress_bar=False)
                dask.append(time.perf_counter() - began)
    a, b = statistics.median(local), statistics.median(dask)
    print(f"{args.cases} cases, {args.rounds} rounds: agvsim sweep --jobs 2 {a:.2f} s, "
          f"Dask LocalCluster(2) {b:.2f} s (medians): Dask / --jobs 2 = {b / a:.2f} "
          f"(target <= 1.25)")


if __name__ == "__main__":
    main()
