"""The ``auto`` engine (the command line's default): anytime, and the fastest proof this project gives.

How it chooses
--------------
0. **A first plan, at once.** The cheapest of a plan the caller gives
   (``initial``), the direct plan (every loose object towed straight to a
   goal site, :func:`~mocct_smt.routing.trivial_plan`) and, on instances with
   a route view of more than :data:`SMALL_ROUTING` customers, PyVRP's routes
   realised as solo chains (:func:`~mocct_smt.routing.route_plan`; half the
   time limit on a pure routing instance, a tenth elsewhere). It is the
   incumbent from then on: astar and smt search only below its cost (an
   astar or smt search that ends without a cheaper plan proves it optimal),
   and on instances of more than :data:`SMT_OBJECTS` objects, where smt has
   no chance, the helper is ``lns``, started from it; on a cooperative
   instance (pairs may act, and plans of trips reach the goal:
   :func:`_cooperative`) the ``trips`` search (pair-aware improvement)
   takes astar's place in this process, started from it, and astar is the
   helper.
1. **astar in this process, for the rest of the time limit.** With its
   delivery-group bound it proves most instances of the paper's settings in
   seconds, faster than starting a second process.
2. **Helpers, when there are two or more cores.** If astar has not finished
   after :data:`QUICK_SECONDS`, the other engines of the race (``smt``) start
   in child processes (``multiprocessing``, *spawn*, so that nothing of this
   process — z3 contexts, threads — is inherited), watched by a thread. The
   first proof wins: a helper's proof stops astar at its next expansion
   (a stop request of its :attr:`EngineOptions.deadline`), and astar's proof kills the helpers. astar
   is never restarted, so the race costs it nothing but the core the helper
   takes (helpers run at a lower priority, :data:`HELPER_NICE`, so that on a
   busy machine they take idle time first). On one core, astar runs alone. With ``race`` not naming astar (a
   test of the helpers), astar runs only ``quick`` seconds first, and hands
   its plan to the helpers as ``upper_bound``: ``smt`` then looks only for
   plans at least as good, and its ``infeasible`` proves that plan optimal.

Why wait before the helpers start: on the Figure 5 setting (n = 8) astar
alone proves the median instance in about 6 s; a helper started at once
takes the second core (on a shared machine, astar's share of the first) and
had not once proven an instance first (bench/proofs.py).

What it returns
---------------
The winner's result, with ``engine: "auto"`` and ``stats["proved_by"]`` naming
the engine that proved it. Without a proof (time limit, Ctrl-C) it returns the
cheapest plan any engine found, with the best (largest) proven lower bound any
of them reported: each is a valid lower bound on the optimum within the
horizon, so their maximum is too. ``stats["engines"]`` gives each engine's
status and time.

Limits: the children get the time limit left; the parent waits a few seconds
more for their answers (start-up, the transfer of the result), then kills
them. Ctrl-C reaches the children too (same process group): each returns its
best plan, which the parent collects briefly before killing any that linger.
"""

from __future__ import annotations

import contextlib
import dataclasses
import math
import multiprocessing as mp
import os
import queue
import signal
import threading
import time
from dataclasses import dataclass
from typing import Any, ClassVar

from .. import interrupt
from ..bounds import applies, obtain
from ..deadline import STOPS, Deadline, now, preempting, stop_reason
from ..errors import DeadlineReached
from ..model import Instance
from ..plan import SolveResult, Status
from ..routing import route_plan, routing_view, trivial_plan
from ..routing.view import RoutingView
from ..stats import AutoStats
from ..steps import Step
from ..trips import trips_apply
from ..validate import validate_steps
from .base import EngineOptions, ProgressEvent
from .options import Options

__all__ = ["HELPER_NICE", "QUICK_SECONDS", "RACE_ENGINES", "available_cores", "run"]

#: Seconds astar runs alone before the helpers start.
QUICK_SECONDS = 5.0
#: The engines raced on two or more cores.
RACE_ENGINES: tuple[str, ...] = ("astar", "smt")
#: Niceness added to the helpers' processes (astar, in this process, keeps its priority).
HELPER_NICE = 5
#: Seconds the parent waits past the time limit for the children's answers
#: (SPEC Section 7: a run ends within max(1 s, 5%) of its limit).
GRACE_SECONDS = 0.5
#: Seconds before the race's deadline at which the children stop, to hand over their answers in time.
CHILD_MARGIN = 0.5
#: Instances with at most this many customers get no PyVRP first plan (astar proves them at once).
SMALL_ROUTING = 8
#: PyVRP's share of the time limit for the first plan: a pure routing instance, any other route view.
ROUTE_SHARE_PURE = 0.5
ROUTE_SHARE_MIXED = 0.1
#: ... and at most this many seconds on an instance that is not pure routing.
ROUTE_SECONDS_MIXED = 1.0
#: Without a time limit, PyVRP's seconds for the first plan on a pure routing instance (at most).
FIRST_PLAN_SECONDS = 5.0
#: Share of the time limit the routing lower bound gets on a pure routing instance, and its seconds without a limit.
BOUND_SHARE = 0.3
BOUND_SECONDS = 60.0
#: Share of the time limit kept back for the end of the run (freeing the search), and its cap in seconds.
TEARDOWN_SHARE = 0.03
TEARDOWN_SECONDS = 2.0
#: Above this many objects with a first plan, the helper is lns (improving it) instead of smt.
SMT_OBJECTS = 12


def available_cores() -> int:
    """The cores this process may run on."""
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:  # not on Linux
        return os.cpu_count() or 1


def _child(engine: str, inst: Instance, opts: dict[str, Any], out: Any) -> None:
    """Run one engine and put ``("result", engine, SolveResult)`` (or an error) on ``out``."""

    def progress(ev: ProgressEvent) -> None:
        out.put(("progress", engine, ev))

    interrupt.exit_with_parent()  # a parent killed by SIGKILL kills no helper: they go by themselves
    if opts.get("nice"):
        # a helper is a backstop: on a busy machine astar keeps its core
        with contextlib.suppress(OSError, AttributeError):
            os.nice(opts["nice"])
    try:
        interrupt.unblock_sigint()  # blocked while this process imported its modules (_Helpers.run)
        from . import get_engine

        # its imports before the clock is read: they take seconds under load (smt imports z3 only when a
        # proof needs it, inside its run: a few hundredths of a second at rest)
        get_engine(engine)
        # the time limit counts from the race's start, not from this process's start-up
        left = None if opts["deadline"] is None else max(0.01, opts["deadline"] - time.time() - CHILD_MARGIN)
        # a Deadline does not cross processes (its clock, its stop request): the child makes its own
        child = EngineOptions(Deadline.after(left, memory_mb=opts["memory_mb"]), max_expanded=opts["max_expanded"],
                              progress=progress if opts["progress"] else None)
        with interrupt.sigint_guard():  # a Ctrl-C that a z3 finalizer swallows still stops the engine
            res = _run_engine(engine, inst, child, dict(opts["extra"]))
        out.put(("result", engine, res))
    except KeyboardInterrupt:
        out.put(("error", engine, "interrupted"))
    except Exception as exc:  # reported by the parent, never silently lost
        out.put(("error", engine, f"{type(exc).__name__}: {exc}"))


def _run_engine(engine: str, inst: Instance, opts: EngineOptions, values: dict[str, Any]) -> SolveResult:
    """One engine from the registry, under ``opts`` (its deadline, node limit, progress), with the options ``values``.

    ``values`` are auto's own choices for the engine (an upper bound, a
    start plan, a seed), made into the engine's typed options here.
    """
    from . import engine_options, get_engine

    return get_engine(engine)(inst, dataclasses.replace(opts, options=engine_options(engine, values)))


def _is_proof(res: SolveResult) -> bool:
    return res.status in (Status.OPTIMAL, Status.INFEASIBLE)


def _finish(
    res: SolveResult, proved_by: str | None, start: float, engines: dict[str, Any], **more: Any
) -> SolveResult:
    """The result as auto's: the engine's statistics and auto's own (:class:`~mocct_smt.stats.AutoStats`)."""
    stats = AutoStats.of(res.stats)
    stats.proved_by = proved_by
    stats.engines = engines
    for key, value in more.items():
        stats[key] = value
    stats.time_s = round(now() - start, 6)
    return dataclasses.replace(res, engine="auto", stats=stats)


@dataclass(frozen=True)
class AutoOptions(Options):
    """The options of ``auto``.

    Attributes
    ----------
    cores
        How many cores to assume (``None``: those available).
    quick
        Seconds astar runs alone before the race.
    race
        The engines raced (astar among them runs in this process).
    initial
        A valid plan (index form) to start from (``--initial``).
    first_plan
        ``False``: no first-plan phase.
    seed
        The seed of PyVRP's routes and of the lns helper (``--seed``).
    """

    engine: ClassVar[str] = "auto"
    cores: int | None = None
    quick: float = QUICK_SECONDS
    race: tuple[str, ...] = RACE_ENGINES
    initial: Any = None
    first_plan: bool = True
    seed: int = 0

    def check(self) -> None:
        """``race`` names engines ``auto`` can run; ``cores`` >= 1, ``quick`` >= 0."""
        from . import engine_names

        raceable = [e for e in engine_names() if e != "auto"]
        unknown = [e for e in self.race if e not in raceable]
        if unknown:
            self.fail("race", f"a list of {', '.join(raceable)}", unknown[0])
        if self.cores is not None and self.cores < 1:
            self.fail("cores", "a whole number >= 1", self.cores)
        if self.quick < 0:
            self.fail("quick", "a number >= 0", self.quick)


def run(inst: Instance, opts: EngineOptions) -> SolveResult:
    """Registry entry: the strategy of the module docstring, with :class:`AutoOptions`."""
    start = now()
    options = opts.of(AutoOptions)
    cores = options.cores if options.cores is not None else available_cores()
    limit = opts.remaining()
    engines: dict[str, Any] = {}
    first = _first_plan(inst, opts, limit, options.initial, options.seed) if options.first_plan else None
    if first is not None:
        engines["first plan"] = {"status": "feasible", "kind": _kind(first), "time_s": first.stats.time_s}
        if opts.progress is not None:
            opts.progress(ProgressEvent("auto", incumbent=first.cost, steps=first.steps))
    try:
        return _after_the_first_plan(inst, opts, options, first, start, engines, cores, limit)
    except STOPS as exc:
        if first is None:
            raise
        # a limit or Ctrl-C in auto's own work after the first plan (choosing the race, the provers'
        # set-up) that no engine caught: the first plan it reported stands
        return _finish(first, None, start, engines, stopped=stop_reason(exc))


def _after_the_first_plan(
    inst: Instance, opts: EngineOptions, options: AutoOptions, first: SolveResult | None, start: float,
    engines: dict[str, Any], cores: int, limit: float | None,
) -> SolveResult:
    """The routing bound on the first plan, then the race of the provers (the module docstring)."""
    race, quick, seed = options.race, options.quick, options.seed
    if first is not None and inst.n_objects > SMT_OBJECTS and "lns" not in race:
        race, quick = _large_race(inst, first, race, quick)
    if first is not None:
        try:
            first = _with_routing_bound(inst, first, opts, limit, start)
        except DeadlineReached as exc:
            # the limit reached inside the bound (or the import of its LP solver): the first plan stands
            return _finish(first, None, start, engines, stopped=exc.reason)
        if first.status is Status.OPTIMAL:
            engines["routing bound"] = {"status": "optimal", "kind": first.stats.of_family(AutoStats).bound_kind}
            return _finish(first, "routing bound", start, engines)
        if first.lower_bound is not None and opts.progress is not None:
            opts.progress(ProgressEvent("auto", incumbent=first.cost, lower_bound=first.lower_bound))
    if first is not None and opts.deadline.stop_requested():
        # a stop request (--gap) met by the first plan and the routing bound: no prover is started
        return _finish(first, None, start, engines, stopped="stop requested")
    # what the provers get: the limit less the first plan's and the bound's time, and a margin for
    # freeing a large search (astar's open list of millions of states takes seconds to free)
    left = None if limit is None else max(0.0, limit - (now() - start) - _teardown(limit))
    if first is not None and interrupt.requested():
        engines["first plan"]["stopped"] = "interrupted"
        return _finish(first, None, start, engines, stopped="interrupted")
    ub = first.cost if first is not None else None
    helper_extra = _helper_extra(ub, first)
    helper_extra.setdefault("lns", {})["seed"] = seed
    helper_extra.setdefault("trips", {})["seed"] = seed
    sub = EngineOptions(opts.deadline.within(left), max_expanded=opts.max_expanded, progress=opts.progress)
    # the engine in this process: astar, or on a large cooperative instance the improvement search
    main = "trips" if "trips" in race else "astar"
    main_extra = helper_extra["trips"] if main == "trips" else ({} if ub is None else {"upper_bound": ub})
    helpers = tuple(e for e in race if e != main)
    if cores < 2 or not helpers:
        res = _run_engine(main, inst, sub, main_extra)
        engines[main] = {"status": res.status.value, "time_s": res.stats.time_s}
        return _settle([(main, res)], first, res, start, engines, _stopped(res) == "interrupted")
    if main not in race:
        return _quick_then_helpers(inst, helpers, quick, sub, start, engines)
    helper_extra.setdefault("astar", {} if ub is None else {"upper_bound": ub})
    return _race(inst, (main, main_extra), helpers, quick, sub, start, engines, first, helper_extra)


def _large_race(
    inst: Instance, first: SolveResult, race: tuple[str, ...], quick: float
) -> tuple[tuple[str, ...], float]:
    """The race above :data:`SMT_OBJECTS` objects, where smt has no chance, and its quick phase.

    PyVRP's routes on a routing problem: astar alone (lns would only run
    PyVRP again). A cooperative instance (:func:`_cooperative`): the
    ``trips`` search improves the first plan in this process (no child's
    start-up taken from it), and astar, if raced, is the helper (for a proof
    or a lower bound). Elsewhere ``lns`` is the helper. The helper starts at once.
    """
    if _kind(first) == "routes" and _pure(inst):
        return tuple(e for e in race if e == "astar"), quick
    if _cooperative(inst):
        return ("trips", *(e for e in race if e == "astar")), 0.0
    return tuple("lns" if e == "smt" else e for e in race), 0.0


def _cooperative(inst: Instance) -> bool:
    """Whether ``inst`` has the cooperative shape: pairs may act, and plans of trips reach its goal."""
    return inst.mode.allows_pairs and inst.n_robots >= 2 and trips_apply(inst)


def _teardown(limit: float) -> float:
    """Seconds kept back from the provers at the end of a run of ``limit`` seconds: :data:`TEARDOWN_SHARE`, at most :data:`TEARDOWN_SECONDS`."""
    return min(TEARDOWN_SHARE * limit, TEARDOWN_SECONDS)


def _stopped(res: SolveResult) -> str | None:
    return res.stats.stopped


def _kind(first: SolveResult) -> str | None:
    """Where the first plan came from (:func:`_first_plan`'s ``kind``)."""
    return first.stats.of_family(AutoStats).kind


def _helper_extra(ub: float | None, first: SolveResult | None) -> dict[str, dict[str, Any]]:
    """Each helper's options: smt searches below the first plan, lns starts from it."""
    if ub is None or first is None:
        return {}
    return {"smt": {"upper_bound": ub}, "lns": {"initial": first.steps}, "trips": {"initial": first.steps}}


def _route_seconds(view: RoutingView | None, limit: float | None) -> float:
    """PyVRP's share of the time for the first plan (none on small instances, which astar proves at once)."""
    if view is None or view.n <= SMALL_ROUTING:
        return 0.0
    if limit is None:
        return min(FIRST_PLAN_SECONDS, 0.1 * view.n) if view.pure else min(1.0, 0.05 * view.n)
    return limit * ROUTE_SHARE_PURE if view.pure else min(ROUTE_SECONDS_MIXED, limit * ROUTE_SHARE_MIXED)


def _first_plan(
    inst: Instance, opts: EngineOptions, limit: float | None, initial: Any, seed: int = 0
) -> SolveResult | None:
    """The cheapest of a given plan, the direct plan and (where the instance has a route view) PyVRP's routes.

    ``None`` also when the goal holds at the start (astar proves that at once).
    """
    t0, begun = time.perf_counter(), now()
    progress = opts.progress
    found: list[tuple[float, tuple[Step, ...], str]] = []
    if initial is not None:
        found.append((validate_steps(inst, initial).cost, tuple(initial), "initial"))
    direct = trivial_plan(inst)
    if direct is not None:
        found.append((direct[1], direct[0], "direct"))
    if found and progress is not None:
        # the first incumbent at once, before PyVRP's routes (which take their share of the time)
        best = min(found, key=lambda f: f[0])
        progress(ProgressEvent("auto", incumbent=best[0], steps=best[1]))
    with contextlib.suppress(DeadlineReached):
        view = routing_view(inst)
        if view is not None and view.pure and view.n > SMALL_ROUTING:
            applies(inst, "routing")  # the routing bound's import (scipy: seconds when loaded) before any share
        # PyVRP's share of what is left: the direct plan takes seconds at 1 000 customers
        seconds = _route_seconds(view, None if limit is None else max(0.0, limit - (now() - begun)))
        if seconds > 0 and not interrupt.requested():
            routes = route_plan(inst, view, deadline=opts.deadline.within(seconds), seed=seed)
            if routes is not None:
                found.append((routes[1], routes[0], "routes"))
    if not found:
        return None
    cost, steps, kind = min(found, key=lambda f: f[0])
    if not steps:
        return None
    stats = AutoStats(kind=kind, time_s=round(time.perf_counter() - t0, 6))
    return SolveResult(Status.FEASIBLE, steps, cost, None, "auto", inst.horizon, stats)


def _pure(inst: Instance) -> bool:
    try:
        view = routing_view(inst)
    except DeadlineReached:
        return False
    return view is not None and view.pure


def _with_routing_bound(
    inst: Instance, first: SolveResult, opts: EngineOptions, limit: float | None, start: float
) -> SolveResult:
    """The first plan with the routing lower bound of a pure routing instance: ``optimal`` when they meet.

    The bound (:func:`~mocct_smt.bounds.routing.routing_lower_bound`,
    obtained with its premises checked) gets
    :data:`BOUND_SHARE` of the time limit (:data:`BOUND_SECONDS` without one),
    and runs only when that much of the limit is left.
    """
    try:
        view = routing_view(inst)
    except DeadlineReached:
        return first
    if view is None or not view.pure or view.n <= SMALL_ROUTING or first.cost is None:
        return first
    if not applies(inst, "routing"):  # its premises (the import of its LP solver, if the first plan did not)
        return first
    seconds = BOUND_SECONDS if limit is None else BOUND_SHARE * limit
    if limit is not None and limit - (now() - start) < seconds:
        # less than its share left: one LP of a 1 000-city tour cannot be stopped inside, and ran 1.5 s past
        # a 0.5 s remainder (the provers, which stop where they are, get the rest instead)
        return first
    until = opts.deadline.within(seconds)
    try:
        # the cut loop's Python (separation, the LP's rows) asks no deadline and ran 8-30 s past an 18 s share
        # at 150 customers: it is stopped at its share's end, and the bound thrown away (the first plan stands)
        with preempting(until):
            bound = obtain(inst, "routing", view=view, deadline=until)
    except DeadlineReached:
        return first
    if bound is None or interrupt.requested() or bound.value <= 0:
        return first
    stats = first.stats.updated(bound_kind=bound.kind)
    cost = first.cost
    if bound.value >= cost - 1e-9 * max(1.0, abs(cost)):
        return dataclasses.replace(first, status=Status.OPTIMAL, lower_bound=cost, stats=stats)
    return dataclasses.replace(first, lower_bound=min(bound.value, cost), stats=stats)


def _settle(
    results: list[tuple[str, SolveResult]],
    first: SolveResult | None,
    fallback: SolveResult,
    start: float,
    engines: dict[str, Any],
    interrupted: bool,
) -> SolveResult:
    """The outcome of the race, with the first plan as one more candidate.

    A prover that searched below the first plan's cost (``upper_bound``) and
    ran to the end without a cheaper plan proved the first plan optimal:
    astar says so with ``unknown`` and the first plan's cost as lower bound,
    smt with ``infeasible``.
    """
    for name, r in results:
        if r.status is Status.OPTIMAL:
            return _finish(r, name, start, engines)
        if first is not None and first.cost is not None and _proves_first(r, first.cost):
            proof = dataclasses.replace(first, status=Status.OPTIMAL, lower_bound=first.cost)
            return _finish(proof, name, start, engines, upper_bound_from="first plan")
        if first is None and r.status is Status.INFEASIBLE:
            return _finish(r, name, start, engines)
    candidates = [*results, ("first plan", first)] if first is not None else results
    return _no_proof(candidates, fallback, start, engines, interrupted)


def _proves_first(res: SolveResult, cost: float) -> bool:
    """Whether ``res``, a search below ``cost``, ended without a cheaper plan and unstopped."""
    if res.steps is not None or res.stats.stopped is not None:
        return False
    if res.status is Status.INFEASIBLE:
        return True
    return res.status is Status.UNKNOWN and res.lower_bound is not None and res.lower_bound >= cost


def _race(
    inst: Instance,
    main: tuple[str, dict[str, Any]],
    helpers: tuple[str, ...],
    quick: float,
    opts: EngineOptions,
    start: float,
    engines: dict[str, Any],
    first: SolveResult | None,
    helper_extra: dict[str, dict[str, Any]],
) -> SolveResult:
    """The main engine (astar, or trips) with its options in this process, the helpers in child processes after ``quick`` seconds."""
    name, extra = main
    lock = threading.Lock()

    def progress(ev: ProgressEvent) -> None:
        if opts.progress is not None:
            with lock:
                opts.progress(ev)

    watch = _Helpers(inst, helpers, quick, opts, progress, engines, helper_extra)
    thread = threading.Thread(target=watch.run, name="auto-helpers", daemon=True)
    thread.start()
    outcome = "interrupted"
    try:
        # a helper's proof stops the engine here as a stop request does
        sub = EngineOptions(opts.deadline.with_stop(watch.proved.is_set), max_expanded=opts.max_expanded,
                            progress=progress if opts.progress is not None else None)
        res = _run_engine(name, inst, sub, extra)
        proof = _is_proof(res) or (first is not None and first.cost is not None and _proves_first(res, first.cost))
        outcome = "proof" if proof else ("interrupted" if _stopped(res) == "interrupted" else "limit")
        if outcome == "limit" and opts.deadline.stop_requested():
            outcome = "stop"  # a stop request (--gap): the helpers hand over their best plans now
    finally:
        watch.main_done(outcome)
        thread.join()
    engines[name] = {"status": res.status.value, "time_s": res.stats.time_s}
    results = [(name, res), *watch.results]
    return _settle(results, first, res, start, engines, outcome == "interrupted")


def _no_proof(
    results: list[tuple[str, SolveResult]],
    fallback: SolveResult,
    start: float,
    engines: dict[str, Any],
    interrupted: bool,
) -> SolveResult:
    """No engine proved anything: the cheapest plan, with the best lower bound any engine proved."""
    with_plan = [r for _, r in results if r.steps is not None]
    lowers = [r.lower_bound for _, r in results if r.lower_bound is not None]
    best = min(with_plan, key=lambda r: r.cost if r.cost is not None else float("inf")) if with_plan else fallback
    lower = max(lowers) if lowers else None
    if lower is not None and best.cost is not None:
        lower = min(lower, best.cost)
    status = Status.FEASIBLE if best.steps is not None else Status.UNKNOWN
    # why no proof: the first limit an engine stopped at (a time limit that ran out before astar searched too)
    why = "interrupted" if interrupted else next((s for _, r in results if (s := _stopped(r))), None)
    more = {"stopped": why} if why else {}
    return _finish(dataclasses.replace(best, status=status, lower_bound=lower), None, start, engines, **more)


class _Helpers:
    """The helper engines in child processes, started after ``quick`` seconds.

    Watched by a thread while astar runs (:func:`run`), or run in this thread
    once astar is done (:func:`_quick_then_helpers`): then a Ctrl-C ends the
    wait, and their answers are collected briefly (they got it too).
    """

    def __init__(
        self,
        inst: Instance,
        names: tuple[str, ...],
        quick: float,
        opts: EngineOptions,
        progress: Any,
        engines: dict[str, Any],
        extra: dict[str, dict[str, Any]] | None = None,
    ) -> None:
        self.inst, self.names, self.quick = inst, names, quick
        # the children's instant of opts.deadline, by the wall clock (a Deadline does not cross processes)
        left = opts.remaining()
        self.deadline = None if left is None else time.time() + left
        self.opts, self.progress, self.engines = opts, progress, engines
        self.extra = extra or {}  # per helper: its engine options
        self.proved = threading.Event()  # a helper proved the result: astar stops
        self._done = threading.Event()
        self._outcome = ""
        self.interrupted = False
        self.results: list[tuple[str, SolveResult]] = []

    def main_done(self, outcome: str) -> None:
        """The engine in this process (astar, or trips) returned: ``proof`` (kill the helpers), ``limit`` (wait for
        them), ``interrupted``, or ``stop`` (a stop request: the helpers get Ctrl-C and answer with their best plans)."""
        self._outcome = outcome
        self._done.set()

    def run(self) -> None:
        if self.quick > 0 and self._done.wait(self.quick):
            return
        left = None if self.deadline is None else self.deadline - time.time()
        if left is not None and left <= 0:
            return
        ctx = mp.get_context("spawn")
        out = ctx.Queue()
        clean = dataclasses.replace(self.inst)  # cached compiled goal tests do not pickle
        procs: dict[str, Any] = {}
        common: dict[str, Any] = {
            "deadline": self.deadline,
            "max_expanded": self.opts.max_expanded,
            "memory_mb": self.opts.deadline.memory_mb,
            "progress": self.opts.progress is not None,
            "nice": HELPER_NICE,
        }
        try:
            for name in self.names:
                child_opts = {**common, "extra": dict(self.extra.get(name, {}))}
                p = ctx.Process(target=_child, args=(name, clean, child_opts, out), daemon=True)
                try:
                    with interrupt.sigint_blocked():  # until the child runs _child
                        p.start()
                except Exception as exc:  # no helper then; astar goes on alone
                    self.engines[name] = {"status": "error", "error": f"{type(exc).__name__}: {exc}"}
                    continue
                procs[name] = p
                interrupt.forward_to(p.pid)  # SIGTERM/SIGHUP to the parent reach it as Ctrl-C
            pending = set(procs)
            # once astar is done without a proof: until when the helpers' answers are awaited
            until: float | None = None
            while pending:
                if self._done.is_set():
                    if self._outcome == "proof":
                        break
                    if until is None:
                        if self._outcome == "stop":
                            for name in pending:
                                with contextlib.suppress(OSError):
                                    os.kill(procs[name].pid, signal.SIGINT)  # as Ctrl-C: its best plan, now
                            until = time.time() + 2.0
                        elif self._outcome == "interrupted":
                            until = time.time() + 2.0  # they got the Ctrl-C too
                        elif self.deadline is not None:
                            until = self.deadline + GRACE_SECONDS
                        else:
                            until = math.inf  # no time limit: they may still prove it
                    if time.time() >= until:
                        break
                try:
                    kind, name, payload = out.get(timeout=0.1)
                except queue.Empty:
                    for name in list(pending):
                        if not procs[name].is_alive() and out.empty():
                            pending.discard(name)
                            self.engines[name] = {"status": "died", "exitcode": procs[name].exitcode}
                    continue
                except KeyboardInterrupt:  # only when run in the main thread
                    self.interrupted = True
                    self._outcome = "interrupted"
                    until = time.time() + 2.0  # the helpers got the Ctrl-C too
                    continue
                if kind == "progress":
                    self.progress(payload)
                    continue
                pending.discard(name)
                if kind == "error":
                    self.engines[name] = {"status": "error", "error": payload}
                    continue
                res: SolveResult = payload
                self.engines[name] = {"status": res.status.value, "time_s": res.stats.time_s}
                self.results.append((name, res))
                if _is_proof(res):
                    self.proved.set()
                    break
        finally:
            for name, p in procs.items():
                interrupt.forward_to(p.pid, add=False)
                if p.is_alive():
                    p.kill()
                    self.engines.setdefault(name, {"status": "stopped"})
                p.join(1.0)
            out.close()
            out.join_thread()


def _quick_then_helpers(
    inst: Instance, helpers: tuple[str, ...], quick: float, opts: EngineOptions, start: float, engines: dict[str, Any]
) -> SolveResult:
    """astar for ``quick`` seconds, then the helpers alone, handed its plan as their upper bound."""
    first = _run_engine("astar", inst, dataclasses.replace(opts, deadline=opts.deadline.within(quick)), {})
    engines["astar (quick)"] = {"status": first.status.value, "time_s": first.stats.time_s}
    if _is_proof(first) or first.stats.stopped == "interrupted":
        return _finish(first, "astar" if _is_proof(first) else None, start, engines)
    left = opts.remaining()
    if left is not None and left <= 0:
        return _finish(first, None, start, engines)
    extra = {"smt": {"upper_bound": first.cost}} if first.cost is not None else {}
    watch = _Helpers(inst, helpers, 0.0, opts, opts.progress or (lambda ev: None), engines, extra)
    watch.main_done("limit")  # astar is done: wait for the helpers until the limit
    watch.run()
    results, interrupted = [*watch.results, ("astar (quick)", first)], watch.interrupted
    for name, res in results:
        if _is_proof(res):
            if name == "smt" and res.status is Status.INFEASIBLE and first.steps is not None:
                # smt searched only plans as cheap as the quick pass's: none cheaper exists
                proof = dataclasses.replace(first, status=Status.OPTIMAL, lower_bound=first.cost, engine="auto")
                return _finish(proof, "smt", start, engines, upper_bound_from="astar (quick)")
            return _finish(res, name, start, engines)
    return _no_proof(results, first, start, engines, interrupted)
