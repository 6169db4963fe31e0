"""The Python API that the command line wraps."""

from __future__ import annotations

import dataclasses
import threading
import time
from collections.abc import Callable, Sequence
from typing import Any

from .deadline import Deadline, active
from .engines import ENGINE_SPECS, EngineOptions, engine_options, get_engine
from .engines.base import ProgressEvent, ProgressFn
from .errors import DeadlineReached, InvalidPlanError, PlanError
from .interrupt import acknowledge, received, sigint_guard
from .model import Instance
from .plan import SolveResult, Status
from .stats import Stats, with_stats
from .steps import Step
from .validate import validate_steps

__all__ = ["SEEDED_ENGINES", "WARM_STARTED_ENGINES", "backstop", "no_goal_state", "solve", "solve_deadline"]

#: An engine's import that took longer than this counts against the time limit (a module
#: already imported takes microseconds, and the limit is then passed on as given).
IMPORT_SECONDS = 0.05
#: ``stats.stopped`` of a result without a proof whose engine ran to its own end (a heuristic's search, a
#: satisficing planner): every result that is neither ``optimal`` nor ``infeasible`` says why it stopped.
FINISHED = "finished"
#: The engines that randomise (``--seed`` goes to them): those whose capabilities say so.
SEEDED_ENGINES = tuple(n for n, s in ENGINE_SPECS.items() if s.capabilities.randomised)
#: The engines that start from a given plan (``--initial``); the others only compare with it.
WARM_STARTED_ENGINES = tuple(n for n, s in ENGINE_SPECS.items() if s.capabilities.warm_start)


class _GapWatch:
    """Passes progress on, and notices when the gap is small enough to stop.

    The gap is that of the best incumbent and the best lower bound of every
    event so far, not of one event alone: ``auto``'s first plan is one
    phase's incumbent and astar's f-bound another's lower bound (astar,
    searching only below the first plan, has no incumbent of its own), and
    each of them holds for the whole solve.
    """

    def __init__(self, gap: float | None, progress: ProgressFn | None) -> None:
        self.gap, self.inner = gap, progress
        self.reached = threading.Event()
        self.incumbent: float | None = None
        self.lower: float | None = None

    def progress(self, ev: ProgressEvent) -> None:
        if ev.incumbent is not None and (self.incumbent is None or ev.incumbent < self.incumbent):
            self.incumbent = ev.incumbent
        if ev.lower_bound is not None and (self.lower is None or ev.lower_bound > self.lower):
            self.lower = ev.lower_bound
        best = ProgressEvent(ev.engine, self.incumbent, self.lower).gap
        if self.gap is not None and best is not None and best <= self.gap:
            self.reached.set()
        if self.inner is not None:
            self.inner(ev)


def _at_least_the_initial(inst: Instance, result: SolveResult, initial: Sequence[Step]) -> SolveResult:
    """The engine's result, or the given plan where the engine found nothing cheaper."""
    cost = validate_steps(inst, initial).cost
    if result.steps is not None and result.cost is not None and result.cost <= cost:
        return result
    lower = result.lower_bound if result.lower_bound is None else min(result.lower_bound, cost)
    status = Status.OPTIMAL if lower is not None and lower >= cost else Status.FEASIBLE
    stats = with_stats(result.stats, from_initial=True)
    return dataclasses.replace(result, status=status, steps=tuple(initial), cost=cost, lower_bound=lower, stats=stats)


def no_goal_state(inst: Instance) -> bool:
    """Whether no state satisfies the goal at all: it simplifies to false, or its necessary conditions contradict.

    A proof of ``infeasible`` at any horizon, which every engine then gives
    at once (:func:`solve`) instead of searching to its limit.
    """
    from .bounds import site_requirements
    from .goals import Op

    return inst.grounded_goal.op is Op.FALSE or site_requirements(inst).impossible


def solve_deadline(
    time_limit: float | None, memory_limit: float | None = None, stop: Callable[[], bool] | None = None
) -> Deadline:
    """The one deadline of a solve: the time limit from now, the memory limit (default: half the machine's RAM),
    and ``stop`` (``--gap`` reached: every computation that asks the deadline stops, reason ``"stop requested"``).

    The engine receives it (:attr:`EngineOptions.deadline`) and stops
    itself at it with its best plan; every phase and sub-engine it runs
    takes a share of it (:meth:`~mocct_smt.deadline.Deadline.share`,
    :meth:`~mocct_smt.deadline.Deadline.within`).
    """
    from .engines.search import default_memory_limit

    memory = default_memory_limit() if memory_limit is None else float(memory_limit)
    return Deadline.after(time_limit, memory_mb=memory, stop=stop)


def backstop(deadline: Deadline, time_limit: float | None) -> Deadline:
    """The solve's deadline a third of the overrun the SPEC allows later: active around the engine.

    Engines stop themselves at ``deadline``; this one, active around the
    engine (:func:`mocct_smt.deadline.active`), stops whatever long
    computation of the shared core (a bound, a successor enumeration) an
    engine runs past it, so that a solve ends within ``max(1 s, 5 %)`` of
    its limit (SPEC Section 7) even where the engine does not look at the clock.
    """
    return deadline if time_limit is None else deadline.later(max(1.0, 0.05 * time_limit) / 3)


def solve(
    instance: Instance,
    engine: str = "auto",
    *,
    time_limit: float | None = None,
    max_expanded: int | None = None,
    memory_limit: float | None = None,
    progress: ProgressFn | None = None,
    seed: int | None = None,
    initial: Sequence[Step] | None = None,
    gap: float | None = None,
    **extra: Any,
) -> SolveResult:
    """Solve an instance with the named engine.

    Every plan an engine returns is replayed by the independent validator,
    and the result carries the validator's cost.

    Parameters
    ----------
    instance
        The instance.
    engine
        An engine name (see :func:`mocct_smt.engines.engine_names`); ``auto``
        by default, as on the command line.
    time_limit
        Wall-clock seconds; at the limit the best plan so far comes back as
        ``feasible`` (or ``unknown``).
    max_expanded
        For search engines, a limit on expanded states.
    memory_limit
        For search engines, a limit on the process's resident memory in MB
        (default: half the machine's RAM; ``math.inf`` for none); at the limit
        the best plan so far comes back as ``feasible`` (or ``unknown``).
    progress
        Called with a :class:`~mocct_smt.engines.base.ProgressEvent` as the
        incumbent, the lower bound or the horizon/f-bound changes.
    seed
        The seed of the engines that randomise (``lns``, ``auto``); the
        others are deterministic and ignore it.
    initial
        A plan to start from (index form; validate it first, e.g. with
        :func:`~mocct_smt.validate.validate_plan`). ``lns`` and ``auto``
        start from it; every engine returns it when it finds nothing cheaper.
    gap
        Stop once (cost − lower bound) / cost ≤ ``gap`` (engines that report
        progress), with status ``feasible`` and ``stats["stopped"] == "gap"``.
        The incumbent and the lower bound are the best any phase reported
        (``auto`` races several engines).
    **extra
        Engine-specific options.

    Returns
    -------
    SolveResult
        With ``stats["stopped"]`` whenever it is neither ``optimal`` nor
        ``infeasible`` (``time limit``, ``memory limit``, ``interrupted``,
        ``gap``, ..., or ``finished``: the engine ran to its end without a
        proof). ``infeasible`` at once, from every engine, with ``stats["proof"] ==
        "no goal state"``, when no state satisfies the goal at all
        (:func:`no_goal_state`).

    Raises
    ------
    EngineUnavailableError
        The engine is unknown or misses a dependency.
    EngineOptionError
        An option the engine does not have, or a value of the wrong kind
        (:mod:`mocct_smt.engines.options`).
    InvalidPlanError
        The engine returned a plan the validator rejects (a bug).
    """
    entered = time.perf_counter()
    fn = get_engine(engine)
    imported = time.perf_counter() - entered
    if time_limit is not None and imported > IMPORT_SECONDS:
        # the engine's first import (z3, scipy, PyVRP: seconds on a loaded machine) is part of the run
        time_limit = max(0.01, time_limit - imported)
    extra = dict(extra)
    if seed is not None and engine in SEEDED_ENGINES:
        extra["seed"] = int(seed)
    if initial is not None and engine in WARM_STARTED_ENGINES:
        extra["initial"] = tuple(initial)
    # parsed once, here: a misspelt option is a usage error before any work, and the engine gets the typed options
    parsed = engine_options(engine, extra)
    watch = _GapWatch(gap, progress)
    options = EngineOptions(
        solve_deadline(time_limit, memory_limit, watch.reached.is_set if gap is not None else None),
        parsed,
        max_expanded,
        watch.progress if (gap is not None or progress is not None) else None,
    )
    ran = time.perf_counter()
    result = _run_guarded(instance, engine, fn, options, time_limit)
    ran = time.perf_counter() - ran
    if result.stats.stopped == "interrupted" and received() is not None:
        # which signal: Ctrl-C (SIGINT), SIGTERM (timeout, a job scheduler) or SIGHUP (a closed terminal)
        result = dataclasses.replace(result, stats=with_stats(result.stats, signal=received()))
    if initial is not None:
        result = _at_least_the_initial(instance, result, initial)
    if watch.reached.is_set() and result.status is not Status.OPTIMAL:
        result = dataclasses.replace(result, stats=with_stats(result.stats, stopped="gap"))
    return _validated(instance, engine, _said_why(result, time_limit, ran))


def _said_why(result: SolveResult, time_limit: float | None, ran: float) -> SolveResult:
    """``result``, saying why it stopped (``stats.stopped``) where it is neither ``optimal`` nor ``infeasible``.

    An engine says so itself; where one did not, the reason is what this
    solve knows: a signal (``interrupted``), the time limit it ran to
    (``time limit``), else that the engine ran to its end (:data:`FINISHED`).
    """
    if result.status in (Status.OPTIMAL, Status.INFEASIBLE) or result.stats.stopped:
        return result
    if received() is not None:
        why = "interrupted"
    elif time_limit is not None and ran >= time_limit:
        why = "time limit"
    else:
        why = FINISHED
    return dataclasses.replace(result, stats=with_stats(result.stats, stopped=why))


def _run_guarded(
    instance: Instance, engine: str, fn: Any, options: EngineOptions, time_limit: float | None
) -> SolveResult:
    """The engine's run under the Ctrl-C guard and the solve's deadline; ``infeasible`` at once with no goal state."""
    # Ctrl-C stops the engine like the time limit, even when a finalizer swallows it;
    # the solve's deadline is active for everything the engine runs (mocct_smt.deadline)
    start = time.perf_counter()
    with sigint_guard(), active(backstop(options.deadline, time_limit)):
        try:
            try:
                impossible = no_goal_state(instance)
            except DeadlineReached:
                impossible = False  # a limit already reached: the engine stops at it, with its own statistics
            if not impossible:
                return fn(instance, options)
            # no engine need search: no plan of any length reaches the goal (SPEC Section 6: a proof)
            stats = Stats(time_s=round(time.perf_counter() - start, 6), proof="no goal state")
            if engine == "auto":
                stats.proved_by = "no goal state"  # auto's results always name their prover
            return SolveResult(Status.INFEASIBLE, None, None, None, engine, instance.horizon, stats)
        except DeadlineReached as exc:
            # an engine that does not catch the deadline itself: no plan it can vouch for
            stats = Stats(time_s=round(time.perf_counter() - start, 6), stopped=exc.reason)
            return SolveResult(Status.UNKNOWN, None, None, None, engine, instance.horizon, stats)
        finally:
            acknowledge()


def _validated(instance: Instance, engine: str, result: SolveResult) -> SolveResult:
    """``result`` with the validator's cost of its plan (and a lower bound no higher), or InvalidPlanError."""
    if result.steps is None:
        return result
    try:
        checked = validate_steps(instance, result.steps)
    except PlanError as exc:
        raise InvalidPlanError(f"engine '{engine}' returned an invalid plan: {exc}") from None
    lower = result.lower_bound
    if lower is not None and lower > checked.cost:
        lower = checked.cost
    return dataclasses.replace(result, cost=checked.cost, lower_bound=lower)
