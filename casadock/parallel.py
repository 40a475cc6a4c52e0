"""One executor for the studies' independent runs: this process, a local process pool, or Dask.

``run_tasks(fn, items, ...)`` returns ``[fn(*shared, item) for item in items]`` in the items'
order, whatever the backend and the number of workers, so a seeded study gives the same
results on one worker, on two, and on a Dask cluster. Local pools fork where the platform
can (a fast start that inherits models built before it, and no ``__main__`` guard needed in
user scripts), else spawn.
"""

from __future__ import annotations

import contextlib
import os
from concurrent.futures import ProcessPoolExecutor, as_completed
from multiprocessing import get_all_start_methods, get_context
from typing import Any, Callable, Sequence

from . import interrupt
from .errors import NumericalError
from .params import ParameterError

#: A local pool has at most this many processes per core (and never more than batches of work).
WORKERS_PER_CORE = 4


def cores() -> int:
    """The cores this process may run on: its CPU affinity where the platform reports it (a
    container's or a batch job's share), else the machine's count."""
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:  # not on Linux
        return os.cpu_count() or 1


def max_workers() -> int:
    return WORKERS_PER_CORE * cores()

BACKENDS = ("local", "dask")


def _run_batch(fn: Callable, shared: tuple, batch: list[tuple[int, Any]]) -> list[tuple[int, Any]]:
    return [(i, fn(*shared, item)) for i, item in batch]


def _batches(items: Sequence, workers: int) -> list[list[tuple[int, Any]]]:
    """Small batches (a few per worker and round) keep the pool busy with little overhead."""
    indexed = list(enumerate(items))
    size = max(1, min(8, len(indexed) // (4 * workers)))
    return [indexed[i:i + size] for i in range(0, len(indexed), size)]


def run_tasks(fn: Callable, items: Sequence, workers: int = 1, backend: str = "local",
              scheduler: str | None = None, progress: Callable[[int, int], None] | None = None,
              shared: tuple = ()) -> list:
    """``fn(*shared, item)`` for every item, in ``workers`` processes (``backend="local"``;
    one worker runs in this process) or on a ``dask.distributed`` cluster (``backend="dask"``:
    the scheduler at ``scheduler``, or a new LocalCluster of ``workers`` single-threaded
    processes). ``progress(done, total)`` is called as runs complete. ``fn`` and ``shared``
    must pickle for the pools: a module-level function and plain data."""
    if backend not in BACKENDS:
        raise ParameterError(f"backend must be one of {', '.join(BACKENDS)}, not {backend!r}")
    if isinstance(workers, bool) or not isinstance(workers, int) or workers < 1:
        raise ParameterError(f"workers must be an integer >= 1, not {workers!r}")
    if scheduler is not None and backend != "dask":
        raise ParameterError("--scheduler needs --backend dask")
    total = len(items)
    tell = progress or (lambda done, total: None)
    results: dict[int, Any] = {}
    if backend == "dask":
        _dask(fn, shared, _batches(items, workers), workers, scheduler, results, lambda: tell(len(results), total))
    elif workers == 1:
        for i, item in enumerate(items):
            results[i] = fn(*shared, item)
            interrupt.check()  # a signal CasADi turned into a failed run still ends the study
            tell(len(results), total)
    else:
        batches = _batches(items, workers)
        _pool(fn, shared, batches, min(workers, len(batches), max_workers()), results,
              lambda: tell(len(results), total))
    return [results[i] for i in range(total)]


def _run_point(point, item) -> dict:
    """``point(item)``; a numerical failure of this point is its row's ``failure`` (one line),
    so that the other points still run."""
    try:
        return point(item)
    except (NumericalError, RuntimeError) as exc:
        return {"failure": " ".join(str(exc).split()) or type(exc).__name__}


def run_points(point, items: Sequence, workers: int = 1, backend: str = "local",
               scheduler: str | None = None, progress=None) -> list[dict]:
    """``point(item)`` (a JSON object of the point's figures) for every item, on ``workers``
    processes of ``backend`` (:func:`run_tasks`), in the items' order; a point that fails
    numerically is ``{"failure": its one-line message}`` and the others run on (the studies'
    points: casadock sweep, casadock design). ``progress(done, total)``."""
    return run_tasks(_run_point, items, workers=workers, backend=backend, scheduler=scheduler,
                     progress=progress, shared=(point,))


def _worker_init() -> None:
    # A forked worker inherits the parent's handlers; it must die on SIGTERM.
    interrupt.restore_defaults()


def _pool(fn, shared, batches, workers, results, tell) -> None:
    context = get_context("fork" if "fork" in get_all_start_methods() else "spawn")
    with interrupt.handling():  # SIGTERM raises, so that the pool is shut down, its workers not orphaned
        pool = ProcessPoolExecutor(max_workers=workers, mp_context=context, initializer=_worker_init)
        try:
            futures = [pool.submit(_run_batch, fn, shared, b) for b in batches]
            for fut in as_completed(futures):
                results.update(fut.result())
                interrupt.check()
                tell()
        except BaseException:  # Ctrl-C, SIGTERM, a failed run: no worker outlives this call
            _terminate(pool)
            raise
        pool.shutdown(wait=True)


def _terminate(pool: ProcessPoolExecutor) -> None:
    processes = list((getattr(pool, "_processes", None) or {}).values())
    pool.shutdown(wait=False, cancel_futures=True)
    for proc in processes:
        with contextlib.suppress(Exception):
            proc.terminate()
    for proc in processes:
        with contextlib.suppress(Exception):
            proc.join(timeout=5)
            if proc.is_alive():
                proc.kill()


def _dask(fn, shared, batches, workers, scheduler, results, tell) -> None:
    try:
        from dask.distributed import Client, LocalCluster
        from dask.distributed import as_completed as dask_completed
    except ImportError:
        raise ParameterError("the dask backend needs dask.distributed: pip install 'casadock[dask]'") from None
    cluster = None
    if scheduler:
        try:
            client = Client(scheduler, timeout="20s")
        except OSError as exc:
            raise ParameterError(f"cannot reach the Dask scheduler at {scheduler!r}: {exc}") from None
    else:
        cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None)
        client = Client(cluster)
    try:
        scattered = tuple(client.scatter(s, broadcast=True) for s in shared)
        futures = [client.submit(_run_batch, fn, scattered, b, pure=False) for b in batches]
        for fut in dask_completed(futures):
            results.update(fut.result())
            interrupt.check()
            tell()
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
