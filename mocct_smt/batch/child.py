"""The child process of a run (``python -m mocct_smt.batch``): its own limits, then load, solve and report.

What the child writes on stdout, one JSON object a line: each better plan
the engine reports while it runs (``{"partial": PLAN}``, the plan document
of SPEC Section 5, validated here), the best lower bound reported since
(``{"partial_lower_bound": X}``), and at the end its record. A run the
worker kills at its hard limit keeps the last partial plan
(:func:`mocct_smt.batch.worker._result_of`).
"""

from __future__ import annotations

import contextlib
import json
import math
import os
import signal
import sys
import threading
import time
from collections.abc import Mapping
from typing import Any

from ..errors import DeadlineReached, InstanceError, MocctError
from .runs import ADDRESS_SPACE_HEADROOM_MB, _load_text, _one_line


class _Partial:
    """Writes each better plan an engine reports, and each better lower bound, as a line on stdout at once."""

    def __init__(self, inst: Any, engine: str) -> None:
        self.inst, self.engine = inst, engine
        self.cost: float | None = None
        self.lower: float | None = None
        self.lock = threading.Lock()  # auto reports from its helpers' thread too

    def report(self, ev: Any) -> None:
        from ..errors import PlanError
        from ..plan import plan_steps_to_ids
        from ..validate import validate_steps

        with self.lock:
            if ev.lower_bound is not None and (self.lower is None or ev.lower_bound > self.lower):
                self.lower = float(ev.lower_bound)
                self._line({"partial_lower_bound": self.lower})
            if ev.steps is None:
                return
            try:
                cost = validate_steps(self.inst, ev.steps).cost
            except PlanError:  # never kept: the worker validates what it keeps again
                return
            if self.cost is not None and cost >= self.cost:
                return
            self.cost = cost
            doc = {"instance": self.inst.name, "engine": self.engine, "status": "feasible", "cost": cost,
                   "lower_bound": None if self.lower is None else min(self.lower, cost),
                   "horizon": self.inst.horizon, "steps": plan_steps_to_ids(self.inst, tuple(ev.steps)), "stats": {}}
            self._line({"partial": doc})

    @staticmethod
    def _line(obj: Mapping[str, Any]) -> None:
        sys.stdout.write(json.dumps(obj) + "\n")
        sys.stdout.flush()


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
    from ..api import solve
    from ..deadline import Deadline, active, preempting
    from ..engines import get_engine
    from ..errors import EngineUnavailableError, InvalidPlanError
    from ..plan import result_to_json

    source, engine = str(spec["source"]), str(spec["engine"])
    limit = spec.get("time_limit")
    # loading is part of the time limit (SPEC Section 7): a file that does not load in time is stopped there
    loading = Deadline.after(limit)
    try:
        with active(loading), preempting(loading):
            inst = _load_text(str(spec["text"]), source)
    except InstanceError as exc:
        return {"status": "error", "reason": "instance", "message": _one_line(str(exc))}
    except DeadlineReached:
        return {"status": "unknown", "reason": "load-time", "time_s": limit,
                "stats": {"stopped": "time limit", "phase": "loading the instance"},
                "message": f"the instance did not load within the time limit of {limit} s"}
    left = loading.remaining()
    sizes = {"n_objects": inst.n_objects, "n_robots": inst.n_robots, "horizon": inst.horizon}
    try:
        # import the engine (z3, unified-planning, ...) before the clock starts
        get_engine(engine)
    except EngineUnavailableError as exc:
        return {"status": "error", "reason": "unavailable", "message": _one_line(str(exc)), **sizes}
    kwargs: dict[str, Any] = dict(spec.get("options") or {})
    # the engine's own limit: it stops with its best plan; the worker kills it above
    kwargs["memory_limit"] = spec.get("memory_limit")
    kwargs["progress"] = _Partial(inst, engine).report
    t0 = time.perf_counter()
    try:
        result = solve(inst, engine, time_limit=None if left is None else max(0.01, left), **kwargs)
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
