"""Independent runs fanned out: over local processes, or over a Dask cluster.

Sweep points, batches of simulation runs and learning repeats are independent: each
task carries its own seed, fixed by its place in the work and never by the worker
that runs it, and the results come back in task order, so that the figures are the
same bit for bit whatever the number of workers. One function, :func:`fan_out`,
serves every command; the commands only say how many workers (``--jobs``) or which
cluster (``--scheduler``).
"""

from __future__ import annotations

import os
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import TypeVar

from gkdsl.source.diagnostics import error

T = TypeVar("T")
R = TypeVar("R")


@dataclass(frozen=True)
class Workers:
    """Where tasks run: ``jobs`` local processes (1: in this process), or the Dask
    cluster whose scheduler listens at ``scheduler`` (then ``jobs`` is ignored)."""

    jobs: int = 1
    scheduler: str | None = None

    @property
    def serial(self) -> bool:
        return self.scheduler is None and self.jobs <= 1


SERIAL = Workers()


def default_jobs() -> int:
    """The cores this process may use (the affinity mask, not the machine's count)."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except (AttributeError, OSError):  # not Linux
        return max(1, os.cpu_count() or 1)


def fan_out(work: Callable[[T], R], tasks: Sequence[T], workers: Workers = SERIAL) -> list[R]:
    """``[work(t) for t in tasks]``, computed by ``workers``, in task order.

    ``work`` must be a module-level function (or a ``functools.partial`` of one) and
    the tasks picklable, since they travel to other processes. One task, or one
    worker, runs in this process: a pool would only add its start-up."""
    if not tasks:
        return []
    if workers.scheduler is not None:
        return _on_dask(work, tasks, workers.scheduler)
    if workers.jobs <= 1 or len(tasks) == 1:
        return [work(t) for t in tasks]
    from concurrent.futures import ProcessPoolExecutor

    with ProcessPoolExecutor(max_workers=min(workers.jobs, len(tasks))) as pool:
        return list(pool.map(work, tasks))


def _on_dask(work: Callable[[T], R], tasks: Sequence[T], address: str) -> list[R]:
    try:
        from distributed import Client
    except ImportError:
        raise error("GK004", "--scheduler needs Dask: pip install 'gkdsl[dask]'") from None
    try:
        client = Client(address, timeout=10, set_as_default=False)
    except (OSError, TimeoutError) as exc:
        raise error("GK004", f"cannot reach the Dask scheduler at {address}: {exc}") from None
    with client:
        # pure=False: two equal tasks are still two runs (Dask would otherwise merge them)
        futures = client.map(work, list(tasks), pure=False)
        return list(client.gather(futures))
