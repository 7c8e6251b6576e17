"""Runs an agvsim sweep file on a dask.distributed cluster.

The sweep's cases are split into shards (`agvsim sweep FILE --shard I/N`,
the cases whose index is I modulo N); each shard is one Dask task that runs
the `agvsim` binary on a worker into its own part directory; when all are
done, `agvsim sweep merge` joins the parts into the runs.csv and sweep.json
a local run writes (the same bytes apart from the timing columns). A task
whose worker dies is retried by Dask on another worker; it resumes from
the rows its part already holds (`--resume`).

The workers must see the sweep file, its system, the FMUs and the part
directories at the same paths as the client (a shared file system, or a
LocalCluster), and have `agvsim` on their PATH or at `agvsim=`.

    from dask.distributed import Client, LocalCluster
    from agvsim_dask import run_sweep
    with Client(LocalCluster(n_workers=2, threads_per_worker=1)) as client:
        summary = run_sweep("sweeps/payload_slope.toml", "out/sweep", client)
"""
import json
import os
import pathlib
import shutil
import subprocess

__all__ = ["cases", "run_shard", "run_sweep"]


def _agvsim(agvsim):
    return agvsim or os.environ.get("AGVSIM_BIN") or shutil.which("agvsim") or "agvsim"


def _check(done, what):
    if done.returncode != 0:
        raise RuntimeError(f"{what} failed ({done.returncode}): {done.stderr.strip()}")
    return done


def cases(sweep, agvsim=None):
    """The sweep's cases as `agvsim sweep --list` gives them (dicts with
    `index`, `hash` and `settings`)."""
    done = _check(subprocess.run([_agvsim(agvsim), "sweep", str(sweep), "--list"],
                                 capture_output=True, text=True), f"agvsim sweep {sweep} --list")
    return [json.loads(line) for line in done.stdout.splitlines() if line.strip()]


def run_shard(agvsim, sweep, shard, shards, part):
    """One task: the `shard`-th of `shards` slices of the sweep into `part`,
    one case at a time (`--jobs 1`: Dask gives the parallelism), resuming
    what an earlier attempt left. Returns `part`."""
    args = [agvsim, "sweep", str(sweep), "--shard", f"{shard}/{shards}", "--out", str(part),
            "--jobs", "1", "--quiet"]
    if (pathlib.Path(part) / "runs.csv").exists():
        args.append("--resume")
    _check(subprocess.run(args, capture_output=True, text=True), " ".join(args))
    return str(part)


def run_sweep(sweep, out, client, shards=None, agvsim=None, retries=3, task=run_shard,
              progress_bar=True):
    """Runs the sweep file `sweep` on `client`'s cluster into `out` and
    returns its sweep.json as a dict.

    `shards`: the number of tasks (default: one per case, at most 4 per
    worker thread, so that a slow case does not hold the others back);
    `retries`: how often Dask reruns a failed task; `task`: the function a
    task runs (`run_shard`'s arguments); `progress_bar`: Dask's bar while
    the tasks run."""
    from distributed import as_completed, progress

    agvsim = _agvsim(agvsim)
    sweep = pathlib.Path(sweep).resolve()
    out = pathlib.Path(out).resolve()
    n = len(cases(sweep, agvsim))
    if n == 0:
        raise ValueError(f"{sweep}: the sweep has no cases")
    if shards is None:
        threads = sum(client.nthreads().values()) or 1
        shards = min(n, 4 * threads)
    # A task's part directory: beside `out`, where the workers see it too.
    parts = out.parent / f".{out.name}.parts"
    if parts.exists():
        shutil.rmtree(parts)
    parts.mkdir(parents=True)
    futures = [client.submit(task, agvsim, str(sweep), i, shards, str(parts / str(i)),
                             key=f"agvsim-shard-{i}-of-{shards}-{sweep.name}", retries=retries,
                             pure=False)
               for i in range(shards)]
    if progress_bar:
        progress(futures)
    done = [future.result() for future in as_completed(futures)]
    if out.exists():
        shutil.rmtree(out)
    _check(subprocess.run([agvsim, "sweep", "merge", *sorted(done), "--out", str(out)],
                          capture_output=True, text=True), "agvsim sweep merge")
    shutil.rmtree(parts)
    return json.loads((out / "sweep.json").read_text())
