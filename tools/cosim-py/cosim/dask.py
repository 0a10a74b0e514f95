"""Sweeps on Dask distributed: the plan of ``prr-study sweep`` (grid plus seeded randomized
plants) cut into deterministic chunks, each chunk a Dask task that runs its co-simulations on a
worker; the rows gathered in plan order into the same CSV as the local sweep.

- ``run_tunings``: ``Study.tune`` (``prr-study tune``'s procedure) as one task per tuning.
- ``scheduler="tcp://host:port"`` runs on an existing cluster; with none, a ``LocalCluster``.
- The system file is sent to the workers once (scattered), so they need no shared disk.
- A worker that dies loses nothing: the scheduler runs its tasks again elsewhere, and each
  chunk's rows are taken once, from the chunk's one result (no row twice).
- A co-simulation that fails is a row with its error; a task that fails as a whole (an
  exception on the worker, or retries used up) is reported with its error in the rows of its
  chunk and in ``SweepResult.task_errors``; the others go on.

Command line (``python -m cosim.dask --help``)::

    dask scheduler --host 10.0.0.1 --port 8786 & dask worker tcp://10.0.0.1:8786 --nthreads 1   # on the cluster
    python -m cosim.dask target/ssp/PrrTriangle.ssp --plants 1000 --scheduler tcp://10.0.0.1:8786 --out sweep.csv
"""

from __future__ import annotations

import argparse
import hashlib
import os
import sys
import tempfile
import time
from typing import Callable, Optional, Sequence

from . import Study, SweepResult, _result, grid_specs

# The workers' opened systems, by content hash (one per worker process).
_STUDIES: dict = {}


def _worker_study(digest: str, data: bytes) -> Study:
    study = _STUDIES.get(digest)
    if study is None:
        path = os.path.join(tempfile.gettempdir(), f"cosim-dask-{digest[:16]}.ssp")
        if not os.path.exists(path):
            tmp = f"{path}.{os.getpid()}.part"
            with open(tmp, "wb") as f:
                f.write(data)
            os.replace(tmp, path)
        study = _STUDIES[digest] = Study(path)
    return study


def run_chunk(system: tuple, tasks: list, stop: float, step: float) -> list:
    """A Dask task: the rows of ``tasks`` (one thread: the cluster gives the parallelism)."""
    digest, data = system
    return _worker_study(digest, data).run(tasks, stop, step, 1)


def chunks(tasks: list, size: int) -> list:
    """The plan cut in order into chunks of ``size`` tasks (the last may be shorter)."""
    return [tasks[i : i + size] for i in range(0, len(tasks), size)]


def _digest(data: bytes, tasks: list, stop: float, step: float) -> str:
    h = hashlib.sha256(data)
    h.update(repr((tasks, stop, step)).encode())
    return h.hexdigest()


def run_tasks(
    client,
    system,
    tasks: list,
    stop: float = 0.7,
    step: float = 1e-3,
    chunk: int = 8,
    retries: int = 2,
    progress: Optional[Callable[[int, int], None]] = None,
):
    """Run planned ``tasks`` on ``client``'s cluster; the rows in plan order and the task
    errors as ``[(chunk index, error text)]``."""
    from distributed import as_completed

    with open(system, "rb") as f:
        data = f.read()
    digest = hashlib.sha256(data).hexdigest()
    plan_key = _digest(data, tasks, stop, step)[:16]
    # A key of its own per call: a hashed key could be released by a previous call meanwhile.
    ssp = client.scatter((digest, data), broadcast=True, hash=False)
    parts = chunks(tasks, max(1, chunk))
    futures = [
        client.submit(run_chunk, ssp, part, stop, step, key=f"cosim-sweep-{plan_key}-{i:06d}",
                      retries=retries, pure=False)
        for i, part in enumerate(parts)
    ]
    index = {f.key: i for i, f in enumerate(futures)}
    results: list = [None] * len(parts)
    errors = []
    done = 0
    for fut in as_completed(futures):
        i = index[fut.key]
        if fut.status == "finished":
            results[i] = fut.result()
        else:
            try:
                err = fut.exception()
            except BaseException as e:  # cancelled: no exception to fetch
                err = e
            if err is None:
                text = f"task failed on the cluster: its status is '{fut.status}'"
            else:
                text = f"task failed on the cluster: {type(err).__name__}: {err}"
            errors.append((i, text))
            results[i] = [(s, c, p, None, text) for (s, c, p) in parts[i]]
        done += 1
        if progress:
            progress(done, len(parts))
    rows = [row for part in results for row in part]
    return rows, errors


def tune_task(system: tuple, job: dict) -> dict:
    """A Dask task: one ``Study.tune`` (keyword arguments ``job``) on one worker thread; its
    result with the wall time in ``seconds``."""
    digest, data = system
    t0 = time.perf_counter()
    r = _worker_study(digest, data).tune(**dict(job, threads=1))
    r["seconds"] = time.perf_counter() - t0
    return r


def run_tunings(client, system, jobs: list, retries: int = 2) -> list:
    """Each of ``jobs`` (keyword arguments of ``Study.tune``) as one Dask task, in the given
    order of submission; the results in the order of ``jobs``, a job that failed as a whole
    as its error text (str)."""
    with open(system, "rb") as f:
        data = f.read()
    ssp = client.scatter((hashlib.sha256(data).hexdigest(), data), broadcast=True, hash=False)
    futures = [client.submit(tune_task, ssp, job, pure=False, retries=retries) for job in jobs]
    out = []
    for fut in futures:
        try:
            out.append(fut.result())
        except Exception as e:  # the others go on; the caller reports it
            out.append(f"task failed on the cluster: {type(e).__name__}: {e}")
    return out


def _client(scheduler: Optional[str], workers: int):
    from distributed import Client, LocalCluster

    if scheduler:
        return Client(scheduler), None
    cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                           dashboard_address=None)
    return Client(cluster), cluster


def sweep(
    system,
    sets: Optional[Sequence[str]] = None,
    grid=None,
    plants: int = 0,
    seed: int = 1,
    stop: float = 0.7,
    step: float = 1e-3,
    out=None,
    scheduler: Optional[str] = None,
    client=None,
    workers: int = os.cpu_count() or 1,
    chunk: int = 8,
    retries: int = 2,
    progress: Optional[Callable[[int, int], None]] = None,
) -> SweepResult:
    """``cosim.sweep`` on a Dask cluster: the same plan, rows and CSV. ``client`` (a
    ``distributed.Client``) or ``scheduler`` (its address) selects the cluster; with neither, a
    ``LocalCluster`` of ``workers`` processes runs it. ``task_errors`` on the result lists the
    chunks that failed as a whole."""
    system = str(system)
    study = Study(system)
    tasks = study.plan(list(sets) if sets else Study.controllers(), grid_specs(grid), plants, seed)
    own = None
    if client is None:
        client, own = _client(scheduler, workers)
    try:
        rows, errors = run_tasks(client, system, tasks, stop, step, chunk, retries, progress)
    finally:
        if own is not None:
            client.close()
            own.close()
    result = _result(study, rows, out)
    result.task_errors = errors
    return result


def main(argv: Optional[Sequence[str]] = None) -> int:
    p = argparse.ArgumentParser(
        prog="python -m cosim.dask",
        description="prr-study sweep on a Dask cluster: the same plan, the same CSV.")
    p.add_argument("system", help="the SSP (e.g. target/ssp/PrrTriangle.ssp)")
    p.add_argument("--sets", default="", help="parameter sets, comma-separated (default: every controller)")
    p.add_argument("--grid", action="append", default=[], help="comp.var=v1,v2,... (repeatable)")
    p.add_argument("--plants", type=int, default=0)
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--stop", type=float, default=0.7)
    p.add_argument("--step", type=float, default=1e-3)
    p.add_argument("--scheduler", help="tcp://host:port of a running scheduler (default: a LocalCluster)")
    p.add_argument("--workers", type=int, default=os.cpu_count() or 1, help="LocalCluster worker processes")
    p.add_argument("--chunk", type=int, default=8, help="co-simulations per Dask task")
    p.add_argument("--out", default="sweep.csv")
    a = p.parse_args(argv)
    t0 = time.perf_counter()
    sets = [s for s in a.sets.split(",") if s]
    r = sweep(a.system, sets or None, a.grid, a.plants, a.seed, a.stop, a.step, a.out,
              scheduler=a.scheduler, workers=a.workers, chunk=a.chunk)
    dt = time.perf_counter() - t0
    failed = r.failed
    print(f"{len(r.rows)} co-simulations in {dt:.2f} s ({len(r.rows) / dt:.1f} per second) on Dask; "
          f"{len(failed)} stopped early; rows in {a.out}")
    for i, e in r.task_errors:
        print(f"error: task {i}: {e}", file=sys.stderr)
    if failed:
        print(f"error: {len(failed)} of the runs stopped early (see the status column)", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
