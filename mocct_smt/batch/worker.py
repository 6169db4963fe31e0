"""The worker side of a run: the child started in its own process group, polled, killed at its limits, its plan validated."""

from __future__ import annotations

import contextlib
import json
import math
import os
import signal
import sys
import tempfile
import time
from collections.abc import Mapping
from dataclasses import dataclass, replace
from typing import Any

from ..errors import InstanceError
from .runs import MEMORY_KILL_FACTOR, Run, RunResult, _load_text, _one_line, kill_deadline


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
    ended = _run_child(spec, _child_env(memory_mb), kill_at, memory_mb)
    return _result_of(run, ended, memory_mb)


def _child_env(memory_mb: float) -> dict[str, str]:
    """The child's environment: one core, and a JVM (a planner's) sized to the memory limit."""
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
    return env


@dataclass(frozen=True)
class _Ended:
    """How the child ended: killed (``"time"``, ``"memory"``, ``""``), after how long, its peak, code and output."""

    killed: str
    elapsed: float
    peak_mb: float
    returncode: int
    stdout: bytes
    stderr: bytes


def _run_child(spec: Mapping[str, Any], env: Mapping[str, str], kill_at: float | None, memory_mb: float) -> _Ended:
    """Start the child in a session of its own, poll it, kill it at its limits, and collect what it left."""
    import subprocess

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
        killed, peak, wstatus, usage = _poll(proc.pid, start, kill_at, memory_mb)
        elapsed = time.monotonic() - start
        proc.returncode = os.waitstatus_to_exitcode(wstatus)
        _killpg(proc.pid)  # what the run left behind (a planner's subprocess)
        peak_mb = round(max(peak, usage.ru_maxrss * 1024) / 2**20, 1)
        out.seek(0)
        err.seek(0)
        stdout, stderr = out.read(), err.read()
    return _Ended(killed, elapsed, peak_mb, proc.returncode, stdout, stderr)


def _poll(pid: int, start: float, kill_at: float | None, memory_mb: float) -> tuple[str, int, int, Any]:
    """Wait for the child, killing its tree past ``kill_at`` or the memory limit: (killed, peak rss, status, usage)."""
    killed = ""
    peak = 0
    pause = 0.01
    while True:
        got, wstatus, usage = os.wait4(pid, os.WNOHANG)
        if got:
            break
        elapsed = time.monotonic() - start
        rss = _tree_rss(pid)
        peak = max(peak, rss)
        if kill_at is not None and elapsed > kill_at:
            killed = "time"
        elif rss > MEMORY_KILL_FACTOR * memory_mb * 2**20:
            killed = "memory"
        if killed:
            _kill_tree(pid)
            got, wstatus, usage = os.wait4(pid, 0)
            break
        time.sleep(pause)
        pause = min(0.2, pause * 1.5)
    return killed, peak, wstatus, usage


def _lines(stdout: bytes) -> tuple[dict[str, Any] | None, dict[str, Any] | None, float | None]:
    """The child's record, its last partial plan and its last partial lower bound (each ``None`` if it wrote none).

    A line cut short by a kill, or any other line that is not a JSON object, is skipped.
    """
    record = partial = lower = None
    for line in stdout.decode("utf-8", "replace").splitlines():
        try:
            obj = json.loads(line)
        except ValueError:
            continue
        if not isinstance(obj, dict):
            continue
        if "partial" in obj:
            partial = obj["partial"]
        elif "partial_lower_bound" in obj:
            lower = obj["partial_lower_bound"]
        elif "status" in obj:
            record = obj
    return record, partial, lower


def _killed(run: Run, ended: _Ended, memory_mb: float, partial: dict[str, Any] | None, lower: float | None) -> RunResult:
    """A run killed at its hard limit: ``unknown``, or ``feasible`` with the best plan it reported (then validated)."""
    elapsed, peak_mb = ended.elapsed, ended.peak_mb
    base: dict[str, Any] = {"peak_memory_mb": peak_mb, "memory_limit_mb": memory_mb}
    if ended.killed == "time":
        stats = {"stopped": "killed at the wall-clock limit"}
        message = f"killed {elapsed:.1f} s after its start (time limit {run.time_limit} s)"
        reason = "killed-time"
    else:
        stats = {"stopped": "killed at the memory limit"}
        message = (f"killed: resident memory {peak_mb:g} MB, over {MEMORY_KILL_FACTOR:g} x "
                   f"the limit of {memory_mb:g} MB")
        reason = "killed-memory"
    if partial is None or not isinstance(partial.get("cost"), int | float):
        return RunResult("unknown", time_s=round(elapsed, 4), stats=stats, message=message, reason=reason, **base)
    cost = float(partial["cost"])
    low = None if lower is None else min(float(lower), cost)
    plan = {**partial, "lower_bound": low, "stats": stats}
    result = RunResult("feasible", cost=cost, lower_bound=low, time_s=round(elapsed, 4), stats=stats, plan=plan,
                       message=f"{message}; kept the best plan it reported", reason=reason, **base)
    return _checked(run, result)


def _result_of(run: Run, ended: _Ended, memory_mb: float) -> RunResult:
    """The run's result from how its child ended: a kill, a crash, or its record (then validated)."""
    elapsed, peak_mb = ended.elapsed, ended.peak_mb
    base: dict[str, Any] = {"peak_memory_mb": peak_mb, "memory_limit_mb": memory_mb}
    rec, partial, lower = _lines(ended.stdout)
    if ended.killed:
        return _killed(run, ended, memory_mb, partial, lower)
    if rec is None:
        code = ended.returncode
        try:
            how = f"died with signal {signal.Signals(-code).name}" if code < 0 else f"exited with code {code}"
        except ValueError:
            how = f"died with signal {-code}"
        tail = _last_line(ended.stderr)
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
    from ..errors import PlanError
    from ..plan import plan_from_json
    from ..validate import validate_plan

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
