"""The ``trips`` engine: the pair-aware improvement search over trips (:mod:`mocct_smt.trips`), anytime.

For the cooperative instances of a lab: objects in clusters, some that only
a docked pair can tow, a goal that sends them to goal sites. Where trips do
not apply (:func:`~mocct_smt.trips.trips_apply`) it returns ``ons``'s result
(``stats.fallback``: ``"lns"``, which starts from ``ons`` and reports a
lower bound), found through the registry.

Start
    The cheapest schedule of the direct trips, PyVRP's routes of a mixed
    fleet of solo robots and pairs (:func:`~mocct_smt.trips.starts.fleet_trips`),
    a greedy insertion, the given plan (``initial``) and ``ons``'s plan
    (through the registry, :data:`ONS_SHARE` of the time, at most
    :data:`ONS_SECONDS`, on at most :data:`ONS_OBJECTS` objects), the last
    two read back as trips. Whichever of them
    is cheapest is the start; the result is never worse than any of them
    (``ons``'s plan and the given one are candidates as they are), nor than
    the direct plan (:func:`~mocct_smt.routing.trivial_plan`), the safety net
    where the limit comes before the search's first schedule (1 000 objects).

Search
    Destroy and repair over trips until the time limit
    (:mod:`mocct_smt.trips.search`): objects move between solo and pair
    trips, trips change whether one pair tows every leg, pairs form and
    re-form in the schedule, bundles merge on the way.

Result
    ``feasible`` with the best plan (``optimal`` when its cost meets the
    lower bound), and the root lower bound of :mod:`.lower`
    (``stats.lower_bound_kind``), computed first within
    :data:`BOUND_SHARE` of the time.

Time limit
    ``--time-limit`` seconds (default :data:`DEFAULT_TIME_LIMIT`). Every
    phase asks one :class:`~mocct_smt.deadline.Deadline`; the search asks it
    once per round (a few milliseconds at 25 objects) and inside the parts
    whose work grows with the objects (the schedules, step by step; the
    insertions, place by place), which at 1 000 objects take seconds.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any, ClassVar

from ..deadline import Deadline, active, now
from ..errors import DeadlineReached
from ..model import Instance
from ..plan import SolveResult, Status
from ..routing import trivial_plan
from ..stats import TripsStats
from ..steps import Step
from ..trips import plan_trips, trips_apply
from ..validate import validate_steps
from .base import EngineOptions
from .lower import root_lower_bound
from .options import Options

__all__ = [
    "BOUND_SHARE", "DEFAULT_TIME_LIMIT", "ONS_OBJECTS", "ONS_SECONDS", "ONS_SHARE", "TripsOptions", "run",
]

#: Seconds of search when no time limit is given.
DEFAULT_TIME_LIMIT = 30.0
#: Share of the time ``ons`` gets for a start, and its seconds at most; and the most objects it is tried on
#: (above, ons finds no plan of its own in seconds: 15 objects, 5 s, the direct plan as its fallback).
ONS_SHARE = 0.1
ONS_SECONDS = 3.0
ONS_OBJECTS = 12
#: Share of the time the lower bound may take (it is computed first).
BOUND_SHARE = 0.1
EPS = 1e-9


@dataclass(frozen=True)
class TripsOptions(Options):
    """The options of ``trips`` (see :func:`run`).

    Attributes
    ----------
    seed
        Seed of the search and of PyVRP's routes (``--seed``).
    max_iterations
        Stop after this many destroy-and-repair rounds (``None``: at the time limit).
    initial
        A valid plan (index form) to start from (``--initial``).
    ons
        Whether ``ons``'s plan is a start.
    fleet
        Whether PyVRP's routes of the mixed fleet are a start.
    """

    engine: ClassVar[str] = "trips"
    seed: int = 0
    max_iterations: int | None = None
    initial: Any = None
    ons: bool = True
    fleet: bool = True

    def check(self) -> None:
        """``max_iterations`` is at least 1."""
        if self.max_iterations is not None and self.max_iterations < 1:
            self.fail("max_iterations", "a whole number >= 1 or none", self.max_iterations)


def run(inst: Instance, opts: EngineOptions) -> SolveResult:
    """The search of the module docstring, until ``opts.deadline`` (tightened by the active one).

    Parameters
    ----------
    inst
        The instance.
    opts
        The deadline (without a time limit, :data:`DEFAULT_TIME_LIMIT`
        seconds), the progress callback and the :class:`TripsOptions`; where
        trips do not apply, all of it but the options goes to lns.

    Returns
    -------
    SolveResult
        ``feasible`` (``optimal`` when the cost meets the lower bound), with
        :class:`~mocct_smt.stats.TripsStats`; lns's result
        (``stats.fallback``) where trips do not apply.
    """
    options = opts.of(TripsOptions)
    deadline = opts.deadline if opts.deadline.at is not None else opts.deadline.within(DEFAULT_TIME_LIMIT)
    t0 = now()
    direct: tuple[tuple[Step, ...], float] | None = None
    with active(deadline) as dl:
        try:
            if not trips_apply(inst):
                return _fallback(inst, dl, t0, opts)
            # the direct plan first, the safety net at the limit: at 1 000 objects the search's first
            # schedule (seconds) may not end before it; this one needs no search (a fifth of a second there)
            direct = trivial_plan(inst)
            lower, kind = _lower_bound(inst, dl)
        except DeadlineReached as exc:  # before the search: the direct plan if there is one (auto keeps its first one)
            return _result(inst, None, [], direct, 0.0, "none (the deadline came first)", t0, str(exc) or "time limit")
        starts: list[tuple[str, Sequence[Step]]] = []
        if options.initial is not None:
            starts.append(("initial", tuple(options.initial)))
        ons = _ons_plan(inst, dl) if options.ons and inst.n_objects <= ONS_OBJECTS else None
        if ons is not None:
            starts.append(("ons", ons))
        found = plan_trips(inst, dl, seed=options.seed, initial=starts, fleet=options.fleet,
                           max_iterations=options.max_iterations, lower_bound=lower)
    return _result(inst, found, starts, direct, lower, kind, t0, None if found is not None else dl.reason())


def _fallback(inst: Instance, dl: Deadline, t0: float, opts: EngineOptions) -> SolveResult:
    """``lns``'s result (through the registry, for the whole time) where trips do not apply (``stats.fallback``).

    lns starts from ons's plan and reports its lower bound, so the gap and
    the bound hold here as in every engine with lower bounds.
    """
    from . import get_engine

    res = get_engine("lns")(inst, EngineOptions(dl, max_expanded=opts.max_expanded, progress=opts.progress))
    stats = TripsStats(time_s=round(now() - t0, 6), fallback="lns")
    if res.stats.stopped is not None:
        stats.stopped = res.stats.stopped
    if res.stats.lower_bound_kind is not None:
        stats.lower_bound_kind = res.stats.lower_bound_kind
    return SolveResult(res.status, res.steps, res.cost, res.lower_bound, "trips", inst.horizon, stats)


def _lower_bound(inst: Instance, dl: Deadline) -> tuple[float, str]:
    """The root lower bound within :data:`BOUND_SHARE` of the time left, and its kind."""
    with active(dl.share(BOUND_SHARE)):
        value, kind = root_lower_bound(inst)
    return value, kind


def _ons_plan(inst: Instance, dl: Deadline) -> tuple[Step, ...] | None:
    """``ons``'s own plan (through the registry) within :data:`ONS_SHARE` of the time, or ``None``."""
    from . import get_engine

    run_ons = get_engine("ons")  # its first import (scipy: a second on a loaded machine) before its share is set
    left = dl.remaining()
    seconds = ONS_SECONDS if left is None else min(ONS_SECONDS, ONS_SHARE * left)
    if seconds <= 0.05:
        return None
    try:
        res = run_ons(inst, EngineOptions(dl.within(seconds)))
    except DeadlineReached:
        return None
    if res.steps is None or res.stats.fallback is not None:
        return None
    return tuple(res.steps)


def _result(
    inst: Instance,
    found: Any,
    starts: list[tuple[str, Sequence[Step]]],
    direct: tuple[tuple[Step, ...], float] | None,
    lower: float,
    kind: str,
    t0: float,
    stopped: str | None = None,
) -> SolveResult:
    """The cheapest of the search's plan, the plans it started from and the direct plan (validated, with its cost),
    with the statistics (``stopped``: why the search has no plan, if the deadline says)."""
    stats = TripsStats(lower_bound_kind=kind, stopped=stopped)
    candidates: list[tuple[float, tuple[Step, ...]]] = []
    if found is not None:
        out = found.outcome
        candidates.append((found.cost, found.steps))
        stats.start_cost, stats.start_kind, stats.starts = out.start_cost, out.start_kind, dict(out.starts)
        stats.history, stats.iterations, stats.improvements = out.history, out.iterations, dict(out.improvements)
        if out.stopped is not None:
            stats.stopped = out.stopped
    for _, plan in starts:
        candidates.append((validate_steps(inst, plan).cost, tuple(plan)))
    if direct is not None:
        candidates.append((direct[1], direct[0]))
    stats.time_s = round(now() - t0, 6)
    if not candidates:
        stats.stopped = stats.stopped or "time limit"
        return SolveResult(Status.UNKNOWN, None, None, lower or None, "trips", inst.horizon, stats)
    cost, steps = min(candidates, key=lambda c: c[0])
    status = Status.OPTIMAL if cost <= lower + EPS else Status.FEASIBLE
    return SolveResult(status, steps, cost, min(lower, cost), "trips", inst.horizon, stats)
