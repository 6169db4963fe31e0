"""The Dask side: the client (a running cluster or a LocalCluster) and the executor every sweep shares."""

from __future__ import annotations

import contextlib
import hashlib
import logging
import os
import sys
import time
from collections.abc import Callable, Iterator, Sequence
from typing import Any

from ..errors import MocctError
from .runs import Run, RunResult, _one_line
from .worker import run_isolated

#: Seconds to wait for ``--scheduler`` to answer.
SCHEDULER_TIMEOUT_S = 20.0


@contextlib.contextmanager
def dask_client(scheduler: str | None, workers: int | None = None, n_runs: int | None = None) -> Iterator[Any]:
    """A Dask client for :func:`execute` (``client=``): on a running cluster, or on a LocalCluster.

    Parameters
    ----------
    scheduler
        A scheduler's address (``tcp://host:8786``), or ``None`` for a
        :class:`distributed.LocalCluster` of single-threaded worker
        processes on 127.0.0.1, closed when the block ends.
    workers
        The local cluster's processes (default: the cores).
    n_runs
        Runs to come: the local cluster starts no more workers than this.

    Raises
    ------
    MocctError
        When the scheduler does not answer within :data:`SCHEDULER_TIMEOUT_S`.
    """
    from distributed import Client, LocalCluster

    if scheduler:
        try:
            client = Client(scheduler, timeout=SCHEDULER_TIMEOUT_S)
        except (OSError, TimeoutError, ValueError) as exc:
            raise MocctError(f"--scheduler {scheduler}: cannot connect ({_one_line(str(exc), 160)})") from None
        try:
            if not client.scheduler_info().get("workers"):
                print(f"mocct-smt: the scheduler at {scheduler} has no workers yet; waiting for one",
                      file=sys.stderr)
            yield client
        finally:
            client.close()
        return
    n = max(1, workers or os.cpu_count() or 1)
    if n_runs is not None:
        n = max(1, min(n, n_runs))
    cluster = LocalCluster(
        n_workers=n, threads_per_worker=1, processes=True, host="127.0.0.1",
        dashboard_address=None, silence_logs=logging.ERROR,
        # no dashboard, but the scheduler's HTTP server still binds 8787 by default, and warns
        # ("Port 8787 is already in use") into the output when another cluster holds it
        scheduler_kwargs={"dashboard_address": ":0"},
    )
    try:
        client = Client(cluster)
        try:
            yield client
        finally:
            client.close()
    finally:
        cluster.close()


def _progress(total: int, enabled: bool) -> Any:
    from rich.console import Console
    from rich.progress import (
        BarColumn,
        MofNCompleteColumn,
        Progress,
        TextColumn,
        TimeElapsedColumn,
        TimeRemainingColumn,
    )

    return Progress(
        TextColumn("{task.description}"),
        BarColumn(),
        MofNCompleteColumn(),
        TextColumn("{task.fields[failed]} failed"),
        TimeElapsedColumn(),
        TextColumn("left"),
        TimeRemainingColumn(),
        console=Console(stderr=True),
        disable=not enabled or total == 0,
        transient=False,
    )


def execute(
    runs: Sequence[Run],
    on_result: Callable[[Run, RunResult], None],
    *,
    scheduler: str | None = None,
    workers: int | None = None,
    label: str = "runs",
    progress: bool = True,
    client: Any = None,
) -> None:
    """Run every run on a Dask cluster; call ``on_result`` in this process as each finishes.

    Parameters
    ----------
    runs
        The runs; each becomes one Dask task calling :func:`run_isolated`.
    on_result
        Called once per run, in the order they finish (write the result here:
        an interrupted sweep keeps what was written).
    scheduler
        A Dask scheduler's address (``tcp://host:8786``); ``None``: a
        :class:`distributed.LocalCluster` of ``workers`` single-threaded
        processes (default: the cores), closed at the end.
    workers
        Size of the local cluster (ignored with ``scheduler``).
    label
        The progress bar's label.
    progress
        Show a progress bar (done/total, failures, time left) on stderr.
    client
        A connected :class:`distributed.Client` to use instead (``scheduler``
        and ``workers`` are then ignored).
    """
    if not runs:
        return
    if client is None:
        with dask_client(scheduler, workers, len(runs)) as own:
            execute(runs, on_result, label=label, progress=progress, client=own)
        return
    from distributed import as_completed

    with _progress(len(runs), progress) as bar:
        task = bar.add_task(label, total=len(runs), failed=0)
        failed = 0
        tag = hashlib.sha1(f"{os.getpid()}-{time.time()}".encode()).hexdigest()[:8]
        pending = {
            client.submit(run_isolated, run, key=f"mocct-run-{tag}-{i}", pure=False, priority=run.priority): run
            for i, run in enumerate(runs)
        }
        try:
            for fut in as_completed(list(pending)):
                run = pending.pop(fut)
                if fut.status == "error":
                    exc = fut.exception()
                    res = RunResult("error", reason="worker",
                                    message=_one_line(f"the worker failed: {type(exc).__name__}: {exc}"))
                elif fut.status == "cancelled":
                    res = RunResult("error", reason="worker", message="the task was cancelled")
                else:
                    res = fut.result()
                failed += res.failed
                on_result(run, res)
                bar.update(task, advance=1, failed=failed)
        except BaseException:
            client.cancel(list(pending))
            raise
