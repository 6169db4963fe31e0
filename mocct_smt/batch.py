"""Sweeps: many instances times engines, each run isolated, on a Dask cluster.

``mocct-smt batch`` and the benchmark scripts in ``bench/`` share one
executor, :func:`execute`. It hands every :class:`Run` (one engine on one
instance) to a Dask cluster: a :class:`distributed.LocalCluster` of
single-threaded worker processes on this machine, or a running cluster given
by its scheduler's address (``dask scheduler`` / ``dask worker`` by hand, or
dask-jobqueue on Slurm/PBS). Results come back to the client as they finish.

On the worker, :func:`run_isolated` starts the run as a child process
(``python -m mocct_smt.batch``) in its own process group:

- the child limits its own address space (``RLIMIT_AS``) and CPU time
  (``RLIMIT_CPU``, a backstop), and asks the kernel to kill it if the worker
  dies (``PR_SET_PDEATHSIG``);
- the worker polls it, and kills its whole process group (planners the
  engine started included) a little after its time limit, or when the
  resident memory of the group passes the memory limit;
- a crash, a limit or a kill therefore ends one run, never the worker.

The worker validates every returned plan itself (:mod:`mocct_smt.validate`)
before it goes back: a plan that fails is a result with status ``invalid``.

:func:`batch` is the command: it expands the instance arguments, skips the
(instance, engine) pairs already in the results file (resume), writes each
finished row at once (one ``write`` of a whole line, then ``fsync``), and
with ``against`` adds the proven optimum and the gap to every row.
"""

from __future__ import annotations

import contextlib
import csv
import glob
import hashlib
import io
import json
import logging
import math
import os
import signal
import sys
import tempfile
import time
from collections.abc import Callable, Iterator, Mapping, Sequence
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

from .errors import InstanceError, MocctError, OutputError, UsageError

__all__ = [
    "RESULT_COLUMNS",
    "Run",
    "RunResult",
    "BatchSummary",
    "batch",
    "dask_client",
    "execute",
    "expand_instances",
    "kill_deadline",
    "run_isolated",
]

#: The columns of a results file, in order; ``--against`` adds AGAINST_COLUMNS.
RESULT_COLUMNS: tuple[str, ...] = (
    "instance", "engine", "status", "cost", "lower_bound", "time_s", "peak_memory_mb",
    "time_limit_s", "memory_limit_mb", "plan", "message", "stats", "finished",
)
AGAINST_COLUMNS: tuple[str, ...] = ("optimum", "gap_percent")

#: Statuses of a results row: the SPEC's four, and the batch's own two.
FAILED_STATUSES = ("invalid", "error")

#: Address space a run may map beyond its memory limit. Python with numpy and
#: z3 maps far more than it touches (VmPeak 509 MB at 140 MB resident after a
#: small z3 solve), so ``RLIMIT_AS`` at the memory limit itself would stop
#: runs that are well within it; the resident limit is enforced by the poll.
ADDRESS_SPACE_HEADROOM_MB = 1024

INSTANCE_SUFFIXES = (".yaml", ".yml", ".json")

#: A run is killed when its resident memory passes this times its limit: the
#: engine watches the limit itself and stops at it with its best plan, so the
#: kill is for a run that does not (a planner, one huge allocation).
MEMORY_KILL_FACTOR = 1.2

#: Seconds to wait for ``--scheduler`` to answer.
SCHEDULER_TIMEOUT_S = 20.0


def kill_deadline(time_limit: float | None) -> float | None:
    """Seconds after its start at which a run is killed (``None``: never).

    The engine stops itself at its time limit and returns its best plan; the
    kill is for a run that does not (a long step that ignores the clock, a
    planner that hangs). The grace covers the child's start-up (imports, the
    instance) and a final expansion: 5 s plus 10 % of the limit.
    """
    if time_limit is None:
        return None
    return time_limit + 5.0 + 0.1 * time_limit


# ---------------------------------------------------------------------- runs


@dataclass(frozen=True)
class Run:
    """One engine on one instance.

    Attributes
    ----------
    key
        Unique within a sweep; results are matched to runs by it.
    engine
        The engine's name.
    source
        The instance's file name (or a name like ``gen:5:3``), for messages.
    text
        The instance file's text: the worker needs no access to the file.
    time_limit
        Seconds for the engine (its own limit); ``None`` for none.
    memory_limit
        MB for the run; ``None``: the worker's share (its Dask memory limit
        divided by its threads, halved), or half the RAM outside Dask.
    kill_after
        Seconds after the child's start at which it is killed; ``None``:
        :func:`kill_deadline` of the time limit.
    priority
        Higher runs are started first.
    options
        Engine options (``solve(..., **options)``), JSON values.
    """

    key: str
    engine: str
    source: str
    text: str
    time_limit: float | None = None
    memory_limit: float | None = None
    kill_after: float | None = None
    priority: int = 0
    options: Mapping[str, Any] = field(default_factory=dict)


@dataclass(frozen=True)
class RunResult:
    """What one run gave.

    Attributes
    ----------
    status
        ``optimal``, ``feasible``, ``infeasible`` or ``unknown`` (the
        engine's, or ``unknown`` for a run killed at a limit), ``invalid``
        (the plan failed validation) or ``error`` (bad instance, missing
        engine, crash).
    cost, lower_bound
        As the engine returned them (the cost is the validator's).
    time_s
        The engine's wall time (from the call, after imports); for a killed
        run, the time from its start to the kill.
    peak_memory_mb
        Peak resident memory of the run (the child and what it started).
    memory_limit_mb
        The memory limit the run had.
    stats
        The engine's statistics; ``stopped`` says why a killed run stopped.
    plan
        The plan document (SPEC Section 5), or ``None``.
    message
        One line: what went wrong, or ``""``.
    reason
        A machine-readable cause for a non-engine outcome: ``killed-time``,
        ``killed-memory``, ``memory``, ``instance``, ``unavailable``,
        ``engine``, ``crash``, ``invalid``, ``worker``; ``""`` otherwise.
    n_objects, n_robots, horizon
        Of the loaded instance (``None`` if it did not load).
    """

    status: str
    cost: float | None = None
    lower_bound: float | None = None
    time_s: float | None = None
    peak_memory_mb: float | None = None
    memory_limit_mb: float | None = None
    stats: dict[str, Any] = field(default_factory=dict)
    plan: dict[str, Any] | None = None
    message: str = ""
    reason: str = ""
    n_objects: int | None = None
    n_robots: int | None = None
    horizon: int | None = None

    @property
    def failed(self) -> bool:
        """An ``invalid`` or ``error`` result."""
        return self.status in FAILED_STATUSES


def _one_line(text: str, limit: int = 300) -> str:
    line = " ".join(str(text).split())
    return line if len(line) <= limit else line[: limit - 3] + "..."


# ---------------------------------------------------------------------- the child process


def _load_text(text: str, source: str) -> Any:
    """The instance in ``text``, with messages naming ``source`` as the file."""
    from .loader import load_instance

    with tempfile.TemporaryDirectory(prefix="mocct-run-") as d:
        p = Path(d) / (Path(source).name or "instance")
        p.write_text(text, encoding="utf-8")
        try:
            return load_instance(p)
        except InstanceError as exc:
            raise InstanceError(source, exc.field, exc.message, exc.line, exc.detail) from None


def _limit_self(memory_mb: float | None, cpu_s: float | None, parent: int) -> None:
    """Limits the child sets on itself, first thing (no ``preexec_fn``: the worker has threads)."""
    import resource

    def cap(kind: int, soft: int, hard: int | None = None) -> None:
        _, cur_hard = resource.getrlimit(kind)
        want_hard = soft if hard is None else hard
        if cur_hard != resource.RLIM_INFINITY:
            soft, want_hard = min(soft, cur_hard), min(want_hard, cur_hard)
        resource.setrlimit(kind, (soft, want_hard))

    if memory_mb is not None:
        cap(resource.RLIMIT_AS, int((memory_mb + ADDRESS_SPACE_HEADROOM_MB) * 2**20))
    if cpu_s is not None:
        # SIGXCPU at the soft limit; CPU seconds never run ahead of wall seconds
        # in a single-threaded run, so this only fires for an orphan
        cap(resource.RLIMIT_CPU, math.ceil(cpu_s) + 5, math.ceil(cpu_s) + 10)
    if sys.platform.startswith("linux"):
        import ctypes

        with contextlib.suppress(OSError, AttributeError):
            libc = ctypes.CDLL(None, use_errno=True)
            libc.prctl(1, int(signal.SIGKILL))  # PR_SET_PDEATHSIG: die with the worker
    if os.getppid() != parent:  # the worker died before the line above
        os._exit(1)


def _solve_in_child(spec: Mapping[str, Any]) -> dict[str, Any]:
    """Load, solve and report; every failure becomes a record."""
    from .api import solve
    from .engines import get_engine
    from .errors import EngineUnavailableError, InvalidPlanError
    from .plan import result_to_json

    source, engine = str(spec["source"]), str(spec["engine"])
    try:
        inst = _load_text(str(spec["text"]), source)
    except InstanceError as exc:
        return {"status": "error", "reason": "instance", "message": _one_line(str(exc))}
    sizes = {"n_objects": inst.n_objects, "n_robots": inst.n_robots, "horizon": inst.horizon}
    try:
        # import the engine (z3, unified-planning, ...) before the clock starts
        get_engine(engine)
    except EngineUnavailableError as exc:
        return {"status": "error", "reason": "unavailable", "message": _one_line(str(exc)), **sizes}
    kwargs: dict[str, Any] = dict(spec.get("options") or {})
    # the engine's own limit: it stops with its best plan; the worker kills it above
    kwargs["memory_limit"] = spec.get("memory_limit")
    t0 = time.perf_counter()
    try:
        result = solve(inst, engine, time_limit=spec.get("time_limit"), **kwargs)
    except InvalidPlanError as exc:
        return {"status": "invalid", "reason": "invalid", "message": _one_line(str(exc)),
                "time_s": round(time.perf_counter() - t0, 4), **sizes}
    except MemoryError:
        return {"status": "unknown", "reason": "memory", "stats": {"stopped": "memory limit"},
                "message": f"out of memory (limit {spec.get('memory_limit')} MB)",
                "time_s": round(time.perf_counter() - t0, 4), **sizes}
    except MocctError as exc:
        return {"status": "error", "reason": "engine", "message": _one_line(str(exc)),
                "time_s": round(time.perf_counter() - t0, 4), **sizes}
    except Exception as exc:  # an engine's crash is this run's result, not the worker's
        return {"status": "error", "reason": "crash", "message": _one_line(f"{type(exc).__name__}: {exc}"),
                "time_s": round(time.perf_counter() - t0, 4), **sizes}
    wall = time.perf_counter() - t0
    doc = result_to_json(inst, result)
    return {
        "status": doc["status"],
        "cost": doc["cost"],
        "lower_bound": doc["lower_bound"],
        "time_s": round(wall, 4),
        "stats": doc["stats"],
        "plan": doc if doc["steps"] is not None else None,
        **sizes,
    }


def _child_main() -> int:
    spec = json.loads(sys.stdin.buffer.read().decode("utf-8"))
    _limit_self(spec.get("memory_limit"), spec.get("cpu_limit"), int(spec["parent"]))
    try:
        rec = _solve_in_child(spec)
    except MemoryError:
        rec = {"status": "unknown", "reason": "memory", "stats": {"stopped": "memory limit"},
               "message": f"out of memory (limit {spec.get('memory_limit')} MB)"}
    sys.stdout.write(json.dumps(rec) + "\n")
    sys.stdout.flush()
    return 0


# ---------------------------------------------------------------------- the worker side


def _default_memory_limit() -> float:
    """MB for one run on this worker: half its share of the worker's memory limit."""
    import psutil

    try:
        from distributed import get_worker

        w = get_worker()
        limit = w.memory_manager.memory_limit
        if limit:
            return round(limit / 2**20 / max(1, w.state.nthreads) / 2, 1)
    except (ImportError, ValueError, AttributeError):
        pass
    return round(psutil.virtual_memory().total / 2**20 / 2, 1)


def _tree_rss(pid: int) -> int:
    """Resident bytes of a process and its descendants (0 if it is gone)."""
    import psutil

    try:
        p = psutil.Process(pid)
        procs = [p, *p.children(recursive=True)]
    except psutil.Error:
        return 0
    total = 0
    for q in procs:
        with contextlib.suppress(psutil.Error):
            total += q.memory_info().rss
    return total


def _killpg(pid: int) -> None:
    with contextlib.suppress(ProcessLookupError, PermissionError):
        os.killpg(pid, signal.SIGKILL)


def _kill_tree(pid: int) -> None:
    """Kill the child's process group and every descendant, also those in groups of their own.

    (The pddl engines start each planner in a process group of its own, so
    the child's group alone would leave a planner running.)
    """
    import psutil

    try:
        below = psutil.Process(pid).children(recursive=True)
    except psutil.Error:
        below = []
    _killpg(pid)
    for q in below:
        with contextlib.suppress(psutil.Error):
            q.kill()


def _last_line(data: bytes) -> str:
    lines = [ln for ln in data.decode("utf-8", "replace").splitlines() if ln.strip()]
    return _one_line(lines[-1]) if lines else ""


def run_isolated(run: Run) -> RunResult:
    """Run ``run`` in a child process with its limits, and validate its plan.

    Called on a Dask worker by :func:`execute` (or directly). Never raises
    for anything the run does: every outcome is a :class:`RunResult`.
    """
    import subprocess

    memory_mb = run.memory_limit if run.memory_limit is not None else _default_memory_limit()
    kill_at = run.kill_after if run.kill_after is not None else kill_deadline(run.time_limit)
    spec = {
        "source": run.source,
        "text": run.text,
        "engine": run.engine,
        "options": dict(run.options),
        "time_limit": run.time_limit,
        "memory_limit": memory_mb,
        "cpu_limit": None if kill_at is None else kill_at + 5.0,
        "parent": os.getpid(),
    }
    # one core per run: the worker thread is one slot
    env = {**os.environ, "OMP_NUM_THREADS": "1", "OPENBLAS_NUM_THREADS": "1", "MKL_NUM_THREADS": "1"}
    # A JVM (ENHSP) reserves its heap, a 1 GB class space and a malloc arena
    # per GC thread up front, which RLIMIT_AS refuses: size them to the run
    # (a serial collector, two arenas), so that a 1 GB limit still starts it.
    env["MALLOC_ARENA_MAX"] = "2"
    env["JAVA_TOOL_OPTIONS"] = " ".join(filter(None, (
        os.environ.get("JAVA_TOOL_OPTIONS", ""),
        f"-Xmx{max(64, int(memory_mb / 2))}m -XX:+UseSerialGC -XX:CompressedClassSpaceSize=64m",
        "-XX:ReservedCodeCacheSize=64m -XX:MaxMetaspaceSize=256m",
    )))
    killed = ""
    peak = 0
    with tempfile.TemporaryFile() as out, tempfile.TemporaryFile() as err:
        start = time.monotonic()
        proc = subprocess.Popen(
            [sys.executable, "-m", "mocct_smt.batch"],
            stdin=subprocess.PIPE, stdout=out, stderr=err, env=env, start_new_session=True,
        )
        assert proc.stdin is not None
        with contextlib.suppress(BrokenPipeError):
            proc.stdin.write(json.dumps(spec).encode("utf-8"))
        with contextlib.suppress(BrokenPipeError):
            proc.stdin.close()
        pause = 0.01
        while True:
            pid, wstatus, usage = os.wait4(proc.pid, os.WNOHANG)
            if pid:
                break
            elapsed = time.monotonic() - start
            rss = _tree_rss(proc.pid)
            peak = max(peak, rss)
            if kill_at is not None and elapsed > kill_at:
                killed = "time"
            elif rss > MEMORY_KILL_FACTOR * memory_mb * 2**20:
                killed = "memory"
            if killed:
                _kill_tree(proc.pid)
                pid, wstatus, usage = os.wait4(proc.pid, 0)
                break
            time.sleep(pause)
            pause = min(0.2, pause * 1.5)
        elapsed = time.monotonic() - start
        proc.returncode = os.waitstatus_to_exitcode(wstatus)
        _killpg(proc.pid)  # what the run left behind (a planner's subprocess)
        peak_mb = round(max(peak, usage.ru_maxrss * 1024) / 2**20, 1)
        out.seek(0)
        err.seek(0)
        stdout, stderr = out.read(), err.read()
    base: dict[str, Any] = {"peak_memory_mb": peak_mb, "memory_limit_mb": memory_mb}
    if killed == "time":
        return RunResult("unknown", time_s=round(elapsed, 4), stats={"stopped": "killed at the wall-clock limit"},
                         message=f"killed {elapsed:.1f} s after its start (time limit {run.time_limit} s)",
                         reason="killed-time", **base)
    if killed == "memory":
        return RunResult("unknown", time_s=round(elapsed, 4), stats={"stopped": "killed at the memory limit"},
                         message=f"killed: resident memory {peak_mb:g} MB, over {MEMORY_KILL_FACTOR:g} x "
                                 f"the limit of {memory_mb:g} MB",
                         reason="killed-memory", **base)
    try:
        rec = json.loads(stdout.decode("utf-8").strip().splitlines()[-1])
    except (ValueError, IndexError):
        code = proc.returncode
        try:
            how = f"died with signal {signal.Signals(-code).name}" if code < 0 else f"exited with code {code}"
        except ValueError:
            how = f"died with signal {-code}"
        tail = _last_line(stderr)
        return RunResult("error", time_s=round(elapsed, 4), message=f"the run {how}" + (f": {tail}" if tail else ""),
                         reason="crash", **base)
    result = RunResult(
        status=rec["status"],
        cost=rec.get("cost"),
        lower_bound=rec.get("lower_bound"),
        time_s=rec.get("time_s"),
        stats=rec.get("stats") or {},
        plan=rec.get("plan"),
        message=rec.get("message", ""),
        reason=rec.get("reason", ""),
        n_objects=rec.get("n_objects"),
        n_robots=rec.get("n_robots"),
        horizon=rec.get("horizon"),
        **base,
    )
    return _checked(run, result)


def _checked(run: Run, result: RunResult) -> RunResult:
    """The result, or an ``invalid`` one if its plan fails the validator here."""
    if result.plan is None:
        return result
    from .errors import PlanError
    from .plan import plan_from_json
    from .validate import validate_plan

    try:
        inst = _load_text(run.text, run.source)
        checked = validate_plan(inst, plan_from_json(result.plan, f"{run.source} ({run.engine})"))
    except (PlanError, InstanceError) as exc:
        return replace(result, status="invalid", reason="invalid",
                       message=_one_line(f"the plan fails validation: {exc}"))
    cost = result.cost
    if cost is None or not math.isclose(checked.cost, cost, rel_tol=1e-9, abs_tol=1e-6):
        return replace(result, status="invalid", reason="invalid",
                       message=f"the plan costs {checked.cost:.9g}, not the {cost} the engine reported")
    return result


# ---------------------------------------------------------------------- the executor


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


def _progress(total: int, label: str, enabled: bool) -> Any:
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

    with _progress(len(runs), label, progress) as bar:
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


# ---------------------------------------------------------------------- the batch command


def expand_instances(items: Sequence[str]) -> list[str]:
    """Instance files from files, directories (their ``*.yaml``, ``*.yml``, ``*.json``) and globs.

    Raises
    ------
    UsageError
        For a path that does not exist, a glob that matches nothing, or a
        directory without instance files.
    """
    out: list[str] = []

    def add_path(p: str) -> None:
        if os.path.isdir(p):
            found = sorted(
                os.path.join(p, f) for f in os.listdir(p)
                if f.lower().endswith(INSTANCE_SUFFIXES) and os.path.isfile(os.path.join(p, f))
            )
            if not found:
                raise UsageError(f"{p}: a directory without instance files (*.yaml, *.yml, *.json)")
            out.extend(found)
        else:
            out.append(p)

    for item in items:
        if glob.has_magic(item):
            matches = sorted(glob.glob(item, recursive=True))
            if not matches:
                raise UsageError(f"{item}: no file matches")
            for m in matches:
                add_path(m)
        elif os.path.exists(item):
            add_path(item)
        else:
            raise UsageError(f"{item}: no such file or directory")
    seen: set[str] = set()
    unique = []
    for p in out:
        key = os.path.normpath(p)
        if key not in seen:
            seen.add(key)
            unique.append(key)
    return unique


def _plan_dir(results: Path) -> Path:
    return results.with_name(results.stem + ".plans")


def _plan_name(instance: str, engine: str) -> str:
    digest = hashlib.sha1(instance.encode("utf-8")).hexdigest()[:6]
    safe = "".join(c if c.isalnum() or c in "-_" else "_" for c in engine)
    return f"{Path(instance).stem}-{digest}.{safe}.json"


def _num(x: Any, nd: int = 9) -> Any:
    return round(x, nd) if isinstance(x, float) and math.isfinite(x) else x


class ResultsFile:
    """A CSV or JSONL results file that grows by whole rows.

    Each row is one ``os.write`` of a complete line on a file opened for
    appending, then ``fsync``: a crash or an interrupt leaves only whole rows
    (a torn last line, after a power cut, is dropped when the file is read
    again).
    """

    def __init__(self, path: Path, columns: Sequence[str]):
        suffix = path.suffix.lower()
        if suffix not in (".csv", ".jsonl"):
            raise UsageError(f"-o {path}: the results file must end in .csv or .jsonl")
        # a symlink is written through, to its target
        self.path = Path(os.path.realpath(path)) if path.is_symlink() else path
        self.columns = tuple(columns)
        self.csv = suffix == ".csv"
        self._fd: int | None = None

    def read(self) -> list[dict[str, Any]]:
        """The rows already in the file (a torn last line is cut off)."""
        try:
            data = self.path.read_bytes()
        except FileNotFoundError:
            return []
        except OSError as exc:
            raise OutputError(f"{self.path}: cannot read the results file ({exc.strerror})") from None
        if data and not data.endswith(b"\n"):
            data = data[: data.rfind(b"\n") + 1]
            try:
                with self.path.open("r+b") as fh:
                    fh.truncate(len(data))
            except OSError as exc:
                raise OutputError(f"{self.path}: cannot repair the torn last row ({exc.strerror})") from None
        text = data.decode("utf-8", "replace")
        if not text.strip():
            return []
        if self.csv:
            reader = csv.DictReader(io.StringIO(text))
            if tuple(reader.fieldnames or ()) != self.columns:
                raise UsageError(
                    f"{self.path}: its columns are not this batch's ({', '.join(reader.fieldnames or [])}); "
                    "use --no-resume to start it over, or another -o"
                )
            rows: list[dict[str, Any]] = list(reader)
            return rows
        rows = []
        for lineno, line in enumerate(text.splitlines(), 1):
            if not line.strip():
                continue
            try:
                row = json.loads(line)
            except ValueError:
                raise UsageError(f"{self.path}:{lineno}: not a JSON row; use --no-resume or another -o") from None
            if not isinstance(row, dict) or "instance" not in row or "engine" not in row:
                raise UsageError(f"{self.path}:{lineno}: not a results row; use --no-resume or another -o")
            if tuple(row) != self.columns:
                raise UsageError(
                    f"{self.path}:{lineno}: its columns are not this batch's ({', '.join(row)}); "
                    "use --no-resume to start it over, or another -o"
                )
            rows.append(row)
        return rows

    def start(self, fresh: bool, keep: Sequence[Mapping[str, Any]] | None = None) -> None:
        """Open for appending; ``fresh`` (or a new file) starts with just the header, ``keep`` with these rows only.

        ``keep`` rewrites the file at once (:func:`~mocct_smt.io.write_atomic`):
        the rows of an earlier batch that are kept, as they were.
        """
        from .io import write_atomic

        header = self._line(dict(zip(self.columns, self.columns, strict=True))) if self.csv else ""
        if keep is not None:
            write_atomic(self.path, header + "".join(self._line(r) for r in keep))
        elif fresh or not self.path.exists() or self.path.stat().st_size == 0:
            write_atomic(self.path, header)
        try:
            self._fd = os.open(self.path, os.O_WRONLY | os.O_APPEND)
        except OSError as exc:
            raise OutputError(f"{self.path}: cannot write the file ({exc.strerror})") from None

    def _line(self, row: Mapping[str, Any]) -> str:
        if self.csv:
            def cell(v: Any) -> Any:
                if v is None:
                    return ""
                if isinstance(v, dict):
                    return json.dumps(v, separators=(",", ":"))
                # one row, one line: the torn-row repair in read() cuts at a newline
                return " ".join(v.splitlines()) if isinstance(v, str) else v

            buf = io.StringIO()
            csv.writer(buf, lineterminator="\n").writerow([cell(row.get(c)) for c in self.columns])
            return buf.getvalue()
        return json.dumps({c: row.get(c) for c in self.columns}, separators=(",", ":")) + "\n"

    def append(self, row: Mapping[str, Any]) -> None:
        assert self._fd is not None
        data = self._line(row).encode("utf-8")
        try:
            os.write(self._fd, data)
            os.fsync(self._fd)
        except OSError as exc:
            raise OutputError(f"{self.path}: cannot write the file ({exc.strerror})") from None

    def close(self) -> None:
        if self._fd is not None:
            os.close(self._fd)
            self._fd = None


@dataclass
class BatchSummary:
    """What :func:`batch` did.

    Attributes
    ----------
    rows
        Every row of the results file, the resumed ones included, as written.
    ran, resumed
        Runs done now, and rows found from an earlier batch.
    exit_code
        0, or 1 if a row is ``invalid`` or ``error`` (or its cost is below
        the proven optimum of ``--against``, which proves a bug).
    """

    rows: list[dict[str, Any]]
    ran: int
    resumed: int
    exit_code: int

    def counts(self) -> dict[str, int]:
        out: dict[str, int] = {}
        for r in self.rows:
            out[r["status"]] = out.get(r["status"], 0) + 1
        return out


def _as_float(x: Any) -> float | None:
    if x is None or x == "":
        return None
    try:
        return float(x)
    except (TypeError, ValueError):
        return None


def batch(
    instances: Sequence[str],
    engines: Sequence[str],
    output: str | Path,
    *,
    against: str | None = None,
    time_limit: float | None = None,
    memory_limit: float | None = None,
    workers: int | None = None,
    scheduler: str | None = None,
    resume: bool = True,
    progress: bool = True,
) -> BatchSummary:
    """Solve every instance with every engine; write one row per run to ``output``.

    Parameters
    ----------
    instances
        Files, directories (their ``*.yaml``, ``*.yml``, ``*.json``) or globs.
    engines
        Engine names.
    output
        ``RESULTS.csv`` or ``RESULTS.jsonl``; plans go to ``RESULTS.plans/``.
    against
        An engine that can prove optimality (not one of
        :data:`mocct_smt.engines.NEVER_PROVE`); it runs on every instance
        too, and every row gets its proven optimum (where the reference
        proved one: ``pddl:symk-opt`` proves only under ``combine: sum``)
        and the gap.
    time_limit, memory_limit
        Per run (seconds, MB); see :class:`Run`.
    workers, scheduler
        Where the runs go; see :func:`execute`.
    resume
        Keep the rows already in ``output`` and run only the missing
        (instance, engine) pairs and those whose row is an ``error`` (the
        file may have been fixed; the old row is dropped); ``False`` starts
        the file over.
    progress
        A progress bar on stderr.

    Returns
    -------
    BatchSummary

    Raises
    ------
    UsageError
        Unknown engine, a non-proving ``against``, instances that do not
        exist, a results file of another kind.
    """
    from .engines import NEVER_PROVE, get_engine

    out = Path(output)
    engines = list(dict.fromkeys(e.strip() for e in engines if e.strip()))
    if not engines:
        raise UsageError("--engine: give at least one engine")
    if against is not None:
        get_engine(against)
        if against in NEVER_PROVE:
            raise UsageError(
                f"--against {against}: not an engine that proves optimality; "
                "use an optimal engine (exact, astar, smt, pddl:symk-opt)"
            )
        if against not in engines:
            engines.append(against)
    for e in engines:
        get_engine(e)  # an unknown engine is a usage error before anything runs
    paths = expand_instances(instances)
    from .io import InputTooLarge, check_output, read_input

    check_output(out, paths)  # the rules of every -o: not an input, a folder that exists, ...
    columns = RESULT_COLUMNS + (AGAINST_COLUMNS if against else ())
    results = ResultsFile(out, columns)
    previous = results.read() if resume else []
    # an error row (a file that could not be read, a crash) is run again: the file may have been fixed
    retried = [r for r in previous if r["status"] == "error"]
    previous = [r for r in previous if r["status"] != "error"]
    done = {(r["instance"], r["engine"]) for r in previous}
    rows: list[dict[str, Any]] = list(previous)
    plan_dir = _plan_dir(out)

    # the proven optimum of each instance, from the reference rows
    optimum: dict[str, float | None] = {}
    if against:
        for r in previous:
            if r["engine"] == against:
                optimum[r["instance"]] = _as_float(r["cost"]) if r["status"] == "optimal" else None

    todo: list[Run] = []
    bad_rows: list[dict[str, Any]] = []
    for p in paths:
        pending = [e for e in engines if (p, e) not in done]
        if not pending:
            continue
        try:
            text = read_input(p).decode("utf-8")
        except (OSError, UnicodeDecodeError, InputTooLarge) as exc:
            if isinstance(exc, InputTooLarge):
                msg = f"{p}: {exc.rule}"
            else:
                msg = f"{p}: cannot read the file ({getattr(exc, 'strerror', None) or type(exc).__name__})"
            bad_rows += [{"engine": e, "instance": p, "res": RunResult("error", reason="instance", message=msg)}
                         for e in pending]
            continue
        for e in pending:
            todo.append(Run(key=f"{p}\0{e}", engine=e, source=p, text=text, time_limit=time_limit,
                            memory_limit=memory_limit, priority=1 if e == against else 0))

    held: dict[str, list[dict[str, Any]]] = {}  # rows waiting for their instance's optimum

    def row_of(instance: str, engine: str, res: RunResult) -> dict[str, Any]:
        plan_rel = ""
        if res.plan is not None:
            from .io import write_atomic

            name = _plan_name(instance, engine)
            try:
                plan_dir.mkdir(exist_ok=True)  # the batch's own folder, beside the results
            except OSError as exc:
                raise OutputError(f"{plan_dir}: cannot make the plans folder ({exc.strerror})") from None
            write_atomic(plan_dir / name, json.dumps(res.plan, indent=1) + "\n")
            plan_rel = os.path.join(plan_dir.name, name)
        return {
            "instance": instance,
            "engine": engine,
            "status": res.status,
            "cost": _num(res.cost),
            "lower_bound": _num(res.lower_bound),
            "time_s": res.time_s,
            "peak_memory_mb": res.peak_memory_mb,
            "time_limit_s": time_limit,
            "memory_limit_mb": res.memory_limit_mb,
            "plan": plan_rel,
            "message": res.message,
            "stats": res.stats,
            "finished": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
        }

    def with_gap(row: dict[str, Any]) -> dict[str, Any]:
        opt = optimum.get(row["instance"])
        cost = _as_float(row["cost"])
        row["optimum"] = _num(opt)
        row["gap_percent"] = None
        if opt is not None and cost is not None:
            if opt > 0:
                row["gap_percent"] = round(100.0 * (cost - opt) / opt, 6)
            elif cost == opt:
                row["gap_percent"] = 0.0
            if cost < opt - 1e-6 * max(1.0, opt):
                note = f"cost below the proven optimum of {against} (a bug in one of the two engines)"
                row["message"] = f"{row['message']}; {note}" if row["message"] else note
        return row

    def emit(row: dict[str, Any]) -> None:
        results.append(row)
        rows.append(row)

    def record(instance: str, engine: str, res: RunResult) -> None:
        row = row_of(instance, engine, res)
        if not against:
            emit(row)
            return
        if engine == against:
            optimum[instance] = res.cost if res.status == "optimal" else None
            emit(with_gap(row))
            for r in held.pop(instance, []):
                emit(with_gap(r))
        elif instance in optimum:
            emit(with_gap(row))
        else:
            held.setdefault(instance, []).append(row)

    # connect first: a scheduler that does not answer leaves the results as they were
    with dask_client(scheduler, workers, len(todo)) if todo else contextlib.nullcontext() as client:
        results.start(fresh=not resume, keep=previous if retried else None)
        try:
            for b in bad_rows:
                record(b["instance"], b["engine"], b["res"])
            if todo:
                what = f"{len(todo)} run(s)" + (f", {len(previous)} resumed" if previous else "")
                print(f"mocct-smt: batch: {what} -> {out}", file=sys.stderr)
                execute(todo, lambda run, res: record(run.source, run.engine, res), label="batch",
                        progress=progress, client=client)
        finally:
            results.close()
    failed = any(r["status"] in FAILED_STATUSES or "below the proven optimum" in str(r.get("message", ""))
                 for r in rows)
    return BatchSummary(rows=rows, ran=len(todo) + len(bad_rows), resumed=len(previous), exit_code=int(failed))


if __name__ == "__main__":
    raise SystemExit(_child_main())
