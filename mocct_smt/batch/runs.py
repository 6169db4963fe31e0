"""A run and its result: one engine on one instance, the limits it has, and loading its text."""

from __future__ import annotations

import tempfile
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from ..errors import InstanceError

#: The options of a run that are :func:`mocct_smt.api.solve`'s own keywords (it hands seed and initial
#: to the engines that take them), not the engine's.
SOLVE_KEYWORDS = frozenset({"max_expanded", "memory_limit", "seed", "initial", "gap"})

#: Statuses of a results row: the SPEC's four, and the batch's own two.
FAILED_STATUSES = ("invalid", "error")

#: Address space a run may map beyond its memory limit. Python with numpy and
#: z3 maps far more than it touches (VmPeak 509 MB at 140 MB resident after a
#: small z3 solve), so ``RLIMIT_AS`` at the memory limit itself would stop
#: runs that are well within it; the resident limit is enforced by the poll.
ADDRESS_SPACE_HEADROOM_MB = 1024

#: A run is killed when its resident memory passes this times its limit: the
#: engine watches the limit itself and stops at it with its best plan, so the
#: kill is for a run that does not (a planner, one huge allocation).
MEMORY_KILL_FACTOR = 1.2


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

    def __post_init__(self) -> None:
        """The engine is registered and its options are its own, checked here rather than in the worker.

        Raises
        ------
        EngineUnavailableError
            For an unknown engine.
        EngineOptionError
            For an option the engine does not have, or a value of the wrong kind.
        """
        from ..engines import engine_options

        engine_options(self.engine, {k: v for k, v in self.options.items() if k not in SOLVE_KEYWORDS})


@dataclass(frozen=True)
class RunResult:
    """What one run gave.

    Attributes
    ----------
    status
        ``optimal``, ``feasible``, ``infeasible`` or ``unknown`` (the
        engine's; for a run killed at a limit, ``feasible`` with the best
        plan it reported, else ``unknown``), ``invalid``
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
        ``killed-memory`` (``feasible`` with the best plan the run had
        reported, else ``unknown``), ``load-time`` (the instance did not load
        within the time limit), ``memory``, ``instance``, ``unavailable``,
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


def _load_text(text: str, source: str) -> Any:
    """The instance in ``text``, with messages naming ``source`` as the file."""
    from ..loader import load_instance

    with tempfile.TemporaryDirectory(prefix="mocct-run-") as d:
        p = Path(d) / (Path(source).name or "instance")
        p.write_text(text, encoding="utf-8")
        try:
            return load_instance(p)
        except InstanceError as exc:
            raise InstanceError(source, exc.field, exc.message, exc.line, exc.detail) from None
