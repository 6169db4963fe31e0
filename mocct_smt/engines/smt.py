"""The ``smt`` engine: bounded-horizon optimization in z3.

One z3 ``Solver`` holds the encoding of :mod:`mocct_smt.encode`, built one
step at a time. The goal is attached to the last step by an assumption
literal. The objective is minimised by bound tightening: each plan found
adds ``cost <= found - 1`` (scaled units) for good, and the search is done
when that is unsatisfiable. A ``Solver`` with bounds is used rather than
``Optimize`` because every unsatisfiable check is then exactly the question
the SMT-LIB export asks another solver, and because the bounds below prune
with the asserted budget.

By default the encoding is built up to the horizon bound ``n`` and checked
once there: idle steps are allowed (and sorted last), so horizon ``n`` holds
every plan of at most ``n`` steps, and the propagator's consequences, which
all name the goal literal of the horizon being solved, stay useful for the
whole search. With ``incremental=True`` the horizons ``1, 2, …`` are solved in
turn, as before, and the search stops early once no longer plan can be
cheaper: after horizon ``T`` is exhausted with incumbent ``U``, every plan not
yet seen has at least ``T + 1`` acting steps, each costing at least ``m``
(the cheapest action's ``g(S) + dist(a, d)``, scaled down), so if
``(T + 1) m >= U`` no horizon up to ``n`` can do better. The single check
falls back to that loop when it has found no plan after
:data:`FIRST_PLAN_SECONDS` (count goals and three robots, where a first plan
at the full horizon can take minutes and small horizons find one at once). Measured in
``bench/proofs.py --variants``: on the Figure 5 instances the single check
is the faster proof; the incremental loop finds its first plans sooner on
instances too big to prove.

Bounds: a user propagator (:mod:`mocct_smt.engines.smt_bounds`) gives z3
the ``astar`` engine's admissible bound on the cost to go of every encoded
state as soon as the trail fixes that state, prices every action by the
cheapest step that contains it, cuts the actions and states the budget
excludes, and steers z3 to decide the steps in order, cheapest first; the
bound of the initial state is a plain constraint. They are engine-only (the
export is the encoding alone) and remove no plan within the budget; the
argument is in ``encodings/README.md``. With ``bounds="static"`` there is no
propagator: the bounds are the encoding's own implied constraints (the ones
the SMT-LIB export states), no search heuristic is imported, and the proofs
are z3's alone: an ``smt`` independent of ``astar``'s heuristic.

Before the encoding, the engine dives from the initial state along those
prices (``dive_seconds``: trials of Learning Real-Time A*, whose learned
bounds the propagator keeps) for a first incumbent and a higher bound of the
initial state. With ``close_gap``, an incumbent whose true cost meets that
bound is optimal and the engine stops (``stats.proof`` is ``"bound"``; z3's
own ``unsat`` proofs say ``"search"``, and only they prove the scaled
optimum ``K``). Every optimal result gives the SMT-LIB export's two
questions: ``stats.scaled_cost`` (the plan's scaled cost: sat at it) and
``stats.scaled_lower_bound`` (unsat one below it; equal to ``scaled_cost``
after a search proof, up to the rounding units below it after a bound
proof). ``stats.phases_s`` says where the time went.
"""

from __future__ import annotations

import dataclasses
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass
from math import floor, inf
from typing import Any, ClassVar

# z3 and ons are imported with the engine (the registry loads it on first use),
# as astar's modules are, so that the engine's time is the solve's
import z3

from .. import interrupt
from ..deadline import Deadline, active
from ..encode import DEFAULT_SCALE, Encoding, Z3Terms
from ..encode.encoding import rounding_units, scaled_plan_cost
from ..errors import DeadlineReached, MocctError, UsageError
from ..model import Combine, Instance
from ..plan import SolveResult, Status, plan_cost
from ..steps import Step, initial_state, is_goal
from ..validate import validate_steps
from .base import EngineOptions, ProgressEvent, ProgressFn
from .options import Options
from .paper import run_ons  # the warm start
from .search import default_memory_limit

__all__ = ["run", "solve_smt"]

#: At most this many seconds (and a tenth of the time limit) of dives before z3 is asked.
DIVE_SECONDS = 1.0



def _z3_stats(solver: Any) -> dict[str, Any]:
    keep = ("conflicts", "decisions", "propagations", "memory", "max memory", "restarts")
    st = solver.statistics()
    names = set(st.keys())
    return {f"z3_{k.replace(' ', '_')}": st.get_key_value(k) for k in keep if k in names}


def solve_smt(
    inst: Instance,
    time_limit: float | None = None,
    *,
    memory_limit: float | None = None,
    scale: int = DEFAULT_SCALE,
    params: dict[str, Any] | None = None,
    symmetry: bool = True,
    cost_to_go: bool = False,
    bounds: bool | str = True,
    lookahead: bool = True,
    steer: bool = True,
    cut: bool = True,
    incremental: bool = False,
    warm_start: bool | None = None,
    merge: bool = True,
    dive_seconds: float = DIVE_SECONDS,
    close_gap: bool = True,
    upper_bound: float | None = None,
    progress: ProgressFn | None = None,
) -> SolveResult:
    """Solve ``inst`` optimally within its horizon with z3.

    Parameters
    ----------
    inst
        The instance; ``inst.horizon`` bounds the steps.
    time_limit
        Wall-clock seconds; at the limit (or on Ctrl-C) the best plan so far
        is returned as ``feasible`` with a proven lower bound, or ``unknown``.
    scale
        Scaled integer units per distance unit.
    params
        Extra z3 solver parameters.
    symmetry, cost_to_go
        Encoding refinements (see :class:`~mocct_smt.encode.Encoding`), switchable
        for the benchmark; ``bench/results/notes/2026-12-13-smt-vs-exact.md``
        has the measurements behind the defaults (symmetry on, cost-to-go off).
    warm_start
        Without ``upper_bound``, first run the paper's Opportunistic
        Neighbourhood Search (``ons``, at most :data:`WARM_SECONDS` or a tenth
        of the limit) and take its plan as the first incumbent: z3 then only
        looks for cheaper plans, and a proof that none exists proves that plan
        optimal. Its time is the engine's time (``stats.warm_start``).
        ``None`` (the default): on under ``combine: max``, the paper's
        objective, where ons takes a fraction of the proof's time (it runs
        only when the dives did not prove the optimum; the cheaper plan is
        kept); off under ``sum``, where ons alone took longer than smt's
        whole proof on the Figure 5 instances
        (``bench/results/notes/2026-12-15-proofs.md``).
    upper_bound
        The cost of a known plan (from another engine): only plans at most
        this expensive are searched for. With it, ``infeasible`` means no plan
        within the horizon costs at most ``upper_bound``, so the caller that
        holds that plan has proven it optimal.
    progress
        Called with a :class:`~mocct_smt.engines.base.ProgressEvent` at each
        horizon and each better plan.
    bounds
        ``True`` or ``"propagator"`` (the default): give z3 the ``astar``
        engine's admissible bounds on the cost to go of every encoded state,
        through a user propagator (:mod:`mocct_smt.engines.smt_bounds`;
        engine-only, not exported). ``"static"``: no propagator (nor dives,
        which need its prices); the bounds are the encoding's own implied
        constraints (:meth:`~mocct_smt.encode.Encoding.remaining_bounds`,
        argued in ``encodings/README.md``, the ones the SMT-LIB export
        states), and no search heuristic is imported: an ``smt``
        independent of ``astar``'s. ``False`` or ``"none"``: no bounds.
    lookahead
        From the second time a state is fixed, bound it by its cheapest
        step plus the heuristic of where that leads (stronger, dearer).
    steer
        Make z3 decide the actions step by step, earliest first (a
        depth-first search whose dead ends the bounds cut), cheapest price
        first when ``cut`` is on.
    cut
        Branch and bound inside the propagator: price every action by the
        cheapest step containing it, and cut the actions and states the
        budget excludes (:class:`~mocct_smt.engines.smt_bounds.StepPrices`).
    incremental
        Solve the horizons 1, 2, … in turn instead of one check at the
        horizon bound. The options are measured side by side in
        ``bench/proofs.py --variants``.
    dive_seconds
        With ``cut``: before encoding, for at most this many seconds (and a
        tenth of the limit), dive from the initial state along the cheapest
        prices (:meth:`~mocct_smt.engines.smt_bounds.StepPrices.dive`, trials
        of Learning Real-Time A*) for a first incumbent and a higher bound
        (``stats.dive``); stops at the first dive that meets the bound
        (``close_gap``). The best plan is kept if cheaper than the warm
        start's; the learned bounds stay with the propagator. 0: no dive.
    close_gap
        Stop, ``optimal``, as soon as the incumbent's true cost meets the
        proven lower bound: the heuristic of the initial state, or its price,
        which rises with the bounds learned during the search (up to the
        float tolerance :data:`CLOSE_TOLERANCE`, far below the encoding's
        rounding slack). Then ``stats.proof`` is ``"bound"``, and z3 has not
        proven the encoding's scaled optimum: ``stats.scaled_cost`` is the
        plan's scaled cost, and ``stats.scaled_lower_bound`` what the bound
        proves in scaled units (the SMT-LIB export one below it is unsat).
        When the dives price the initial state ``inf`` (no plan
        within the horizon), the result is ``infeasible`` with proof
        ``"bound"``. Off, every proof is z3's ``unsat``.

    memory_limit
        Resident memory limit in MB (default: half the machine's RAM,
        ``math.inf``: none), checked while the encoding is built and while z3
        runs; at the limit the best plan so far comes back.

    Returns
    -------
    SolveResult
        ``optimal``, ``infeasible``, ``feasible`` or ``unknown``. Every phase
        (the root heuristic, the dives, the encoding, z3) runs under one
        :class:`~mocct_smt.deadline.Deadline`: at the time or memory limit, or
        on Ctrl-C, the best plan so far comes back with ``stats["stopped"]``.
    """
    start = time.perf_counter()
    static = _bounds_mode(bounds) == "static"
    memory = default_memory_limit() if memory_limit is None else float(memory_limit)
    with active(Deadline.after(time_limit, memory_mb=memory)) as guard:
        try:
            return _solve_smt(
                inst, time_limit, guard, scale=scale, params=params, symmetry=symmetry, cost_to_go=cost_to_go,
                bounds=_bounds_mode(bounds) == "propagator", static=static, lookahead=lookahead, steer=steer, cut=cut, incremental=incremental,
                warm_start=warm_start, merge=merge, dive_seconds=dive_seconds, close_gap=close_gap,
                upper_bound=upper_bound, progress=progress,
            )
        except DeadlineReached as exc:
            return _stopped(inst, start, exc.reason)
        except KeyboardInterrupt:
            return _stopped(inst, start, "interrupted")


#: the values of :func:`solve_smt`'s ``bounds`` (besides ``True``, the propagator, and ``False``, none)
BOUNDS = ("propagator", "static", "none")


def _bounds_mode(bounds: bool | str) -> str:
    """``bounds`` as one of :data:`BOUNDS`."""
    if bounds is True or bounds is False:
        return "propagator" if bounds else "none"
    if bounds not in BOUNDS:
        raise UsageError(f"smt's option bounds must be one of {', '.join(BOUNDS)} (or true/false), got {bounds!r}")
    return str(bounds)


def _stopped(inst: Instance, start: float, reason: str) -> SolveResult:
    """The result of a solve stopped before it had a plan or a bound (in the root heuristic, say)."""
    stats = {"time_s": round(time.perf_counter() - start, 6), "horizon_reached": 0, "horizons": [], "stopped": reason}
    return SolveResult(Status.UNKNOWN, None, None, None, "smt", inst.horizon, stats)


def _solve_smt(
    inst: Instance,
    time_limit: float | None,
    guard: Deadline,
    *,
    scale: int,
    params: dict[str, Any] | None,
    symmetry: bool,
    cost_to_go: bool,
    bounds: bool,
    static: bool,
    lookahead: bool,
    steer: bool,
    cut: bool,
    incremental: bool,
    warm_start: bool | None,
    merge: bool,
    dive_seconds: float,
    close_gap: bool,
    upper_bound: float | None,
    progress: ProgressFn | None,
) -> SolveResult:
    """:func:`solve_smt` with its deadline active (``guard``); a limit outside z3 raises :class:`DeadlineReached`."""
    start = time.perf_counter()
    deadline = None if time_limit is None else start + time_limit
    H = inst.horizon
    stats: dict[str, Any] = {"scale": scale, "bounds": "static" if static else ("propagator" if bounds else "none")}
    # wall seconds per phase (stats.phases_s): where a solve's time goes
    phases = {"setup": 0.0, "dive": 0.0, "warm_start": 0.0, "encode": 0.0, "check": 0.0, "decode": 0.0, "budget": 0.0}
    if is_goal(inst, initial_state(inst)):
        # K = 0 is proven too: no plan costs less than nothing
        stats.update(horizon_reached=0, horizons=[], rounding_slack=0.0, scaled_cost=0, scaled_lower_bound=0, proof="bound")
        stats["time_s"] = round(time.perf_counter() - start, 6)
        return SolveResult(Status.OPTIMAL, (), 0.0, 0.0, "smt", H, stats)

    h: Any = None
    need: Any = None
    prices = None
    h0 = 0.0
    if bounds:
        from ..bounds.heuristic import astar_heuristic
        from ..bounds.prices import StepPrices
        from ..bounds.steps_needed import steps_lower_bound

        h = astar_heuristic(inst)
        need = steps_lower_bound(inst)
        h0 = h(initial_state(inst))
        if cut:
            prices = StepPrices(inst, h, need, deadline=deadline)
    # a first plan from the prices, and (close_gap) the proof when it meets the bound
    dived: tuple[tuple[Step, ...], float] | None = None
    proven_lower = h0 if h0 < inf else 0.0  # true-cost lower bound on every plan in the horizon

    def before_z3(status: Status, lower: float | None, **extra: Any) -> SolveResult:
        """The result of a solve that ends before z3 (the dives, or a limit in the encoding), with its statistics."""
        plan, cost = dived if dived is not None and status in (Status.OPTIMAL, Status.FEASIBLE) else (None, None)
        stats.update(extra, horizon_reached=0, horizons=[])
        phases["setup"] = time.perf_counter() - start - phases["dive"] - phases["encode"]
        stats["phases_s"] = {k: round(v, 6) for k, v in phases.items()}
        stats["time_s"] = round(time.perf_counter() - start, 6)
        if cost is not None and lower is not None:
            lower = min(cost, lower)
        return SolveResult(status, plan, cost, lower, "smt", H, stats)

    if prices is not None and dive_seconds > 0 and h0 < inf:
        dived, proven_lower, stats["dive"] = _dive(
            inst, prices, proven_lower, dive_seconds, deadline, close_gap, upper_bound, progress
        )
        phases["dive"] = stats["dive"]["time_s"]

        if close_gap and proven_lower == inf:
            # the initial state's price is inf: no plan within the horizon (a proof, as z3's unsat is)
            return before_z3(Status.INFEASIBLE, None, proof="bound")
        if dived is not None and close_gap and _meets(dived[1], proven_lower):
            proven = _scaled_by_the_bound(inst, dived[0], proven_lower, scale)
            return before_z3(Status.OPTIMAL, proven_lower, proof="bound", lower_bound=proven_lower, **proven)
        if "stopped" in stats["dive"]:
            # Ctrl-C during the dives: the best plan so far, as at the time limit
            return before_z3(Status.FEASIBLE if dived is not None else Status.UNKNOWN, proven_lower,
                             stopped=stats["dive"]["stopped"])

    ctx = z3.Context()
    terms = Z3Terms(ctx)
    if progress is not None:
        progress(ProgressEvent("smt (encoding)", dived[1] if dived is not None else None, proven_lower, "horizon", 0))
    t_enc = time.perf_counter()
    try:
        # the action enumeration asks the active deadline (time, memory, Ctrl-C)
        enc = Encoding(inst, terms, scale, symmetry=symmetry, cost_to_go=cost_to_go, static_bounds=static)
    except (DeadlineReached, KeyboardInterrupt) as exc:
        phases["encode"] = time.perf_counter() - t_enc
        reason = exc.reason if isinstance(exc, DeadlineReached) else "interrupted"
        return before_z3(Status.FEASIBLE if dived is not None else Status.UNKNOWN, proven_lower, stopped=reason)
    phases["encode"] = time.perf_counter() - t_enc
    enc.deadline = deadline
    solver = z3.SolverFor("QF_LIA", ctx=ctx) if not inst.goal_uses_mass else z3.Solver(ctx=ctx)
    # z3 must not take SIGINT over during a check: a Ctrl-C arriving as a check
    # ends is consumed by z3 and lost. Python's handler sees every one and
    # interrupts the context instead (mocct_smt.interrupt, _check below).
    solver.set("ctrl_c", False)
    for k, v in (params or {}).items():
        solver.set(k, v)
    stats["actions"] = len(enc.actions)
    prop = None
    root_units = 0
    if bounds:
        from ..bounds.prices import lookahead_bound
        from .smt_bounds import make_propagator

        # the budget's prices give the lookahead bound on every state they price
        deep = lookahead_bound(inst, h, need) if lookahead and not cut else None
        prop = make_propagator(
            solver, inst, h, deep, need, scale, enc.rounding_units(1), steer=steer,
            prices=prices, step_units=enc.scaled_step_cost if merge else None,
        )
        # the initial state is decided: its bound is a plain constraint (per horizon, below)
        root_units = -1 if h0 == inf else floor(h0 * scale) - 1
    root_lower = max(0, root_units) / scale  # a lower bound on the true optimum

    # a plan's scaled cost is at most its true cost times the scale (one unit for float error)
    ub_units = None if upper_bound is None else floor(upper_bound * scale) + 1

    def lower_now() -> float:
        """The proven lower bound: unseen plans have more than ``done`` acting steps."""
        lower = max((done + 1) * enc.min_step / scale, root_lower, proven_lower)
        return lower if best is None else min(lower, plan_cost(inst, best[1]))

    def closes() -> bool:
        """With ``close_gap``: the incumbent's true cost meets the proven lower bound.

        The bound is the heuristic of the initial state or its price, which
        rises as z3's search teaches :class:`StepPrices` bounds (admissible:
        see there), so every plan within the horizon costs at least it.
        """
        nonlocal proven_lower
        if not close_gap or best is None:
            return False
        if prices is not None:
            try:
                root = prices.h1(initial_state(inst), H)
            except DeadlineReached:
                root = None
            if root is not None:
                proven_lower = max(proven_lower, root)
        return _meets(plan_cost(inst, best[1]), proven_lower)

    def report(T: int) -> None:
        if progress is not None:
            incumbent = plan_cost(inst, best[1]) if best is not None else upper_bound
            progress(ProgressEvent("smt", incumbent, lower_now(), "horizon", T, _conflicts(solver)))
    def tighten(units: int) -> None:
        """Only plans of scaled cost at most ``units`` from now on."""
        t_budget = time.perf_counter()
        solver.add(total <= units)
        if prop is not None:
            for f in prop.set_budget(units):
                solver.add(f)
        phases["budget"] += time.perf_counter() - t_budget

    best: tuple[int, tuple[Step, ...]] | None = None
    per_horizon: list[dict[str, Any]] = []
    done = 0  # horizons exhausted: every plan of at most `done` steps is known
    stopped: str | None = None
    proven_early = False
    fell_back = False  # the single check found no first plan in time (FIRST_PLAN_SECONDS)
    closed = False  # the incumbent met the proven lower bound (close_gap)
    # z3 honours its 'timeout' only at its own check points, and not while the
    # bounds' Python callbacks run: a watchdog interrupts the context at the
    # deadline, so the time limit holds (the result then says 'time limit')
    watchdog = None
    checks: list[threading.Event] = []  # set when each check's thread is done (_check)
    if deadline is not None:
        watchdog = threading.Timer(max(0.0, deadline - time.perf_counter()), ctx.interrupt)
        watchdog.daemon = True
        watchdog.start()
    try:
        if warm_start is None:
            # the cheaper of ons's and the dives' plans is kept: on Figure 5, n = 8, seed 0,
            # ons found the optimum and the dives did not (proof 37 s with it, 61 s without)
            warm_start = inst.combine is Combine.MAX
        if warm_start and upper_bound is None:
            best, stats["warm_start"] = _warm_start(inst, enc, deadline)
        if dived is not None:
            scaled = enc.scaled_cost(dived[0])
            if best is None or scaled < best[0]:
                best = (scaled, dived[0])
        closed = closes()
        lits: dict[int, Any] = {}
        totals: dict[int, Any] = {}

        def build_next() -> None:
            """Encode one more step, its goal literal, and the bounds' registrations (under the deadline)."""
            t_enc = time.perf_counter()
            try:
                encode_step()
            finally:
                phases["encode"] += time.perf_counter() - t_enc
            if progress is not None:
                incumbent = plan_cost(inst, best[1]) if best is not None else upper_bound
                progress(ProgressEvent("smt (encoding)", incumbent, lower_now(), "horizon", enc.horizon))

        def encode_step() -> None:
            enc.add_step()
            T = enc.horizon
            lit = lits[T] = enc.goal_literal()
            for i, f in enumerate(enc.take_new()):
                if not i & 1023:
                    guard.check()
                terms.assert_into(solver, f)
            total = totals[T] = enc.total()
            if prop is not None:
                prop.watch_state(T, enc.x[T], enc.pos[T], enc.dock[T])
                step = enc.steps[T - 1]
                ordered = sorted(step.acts, key=lambda i: enc.actions[i].base)
                prop.watch_actions(T - 1, [(enc.operation(i), step.acts[i]) for i in ordered])
                if root_units < 0:
                    solver.add(z3.Not(lit))
                elif root_units - enc.rounding_units(T) > 0:
                    solver.add(z3.Implies(lit, total >= root_units - enc.rounding_units(T)))

        # the horizons to solve: all of them in turn, or the bound alone (module docstring)
        for T in range(1, H + 1) if incremental else [H]:
            if closed:
                break
            if deadline is not None and time.perf_counter() >= deadline:
                stopped = "time limit"  # before building the next horizon's encoding
                break
            t0 = time.perf_counter()
            while enc.horizon < T:
                build_next()
            lit = lits[T]
            total = totals[T]
            if prop is not None:
                prop.set_horizon([sv.cost for sv in enc.steps[:T]], lit)
            if best is not None:
                tighten(best[0] - 1)
            elif ub_units is not None:
                tighten(ub_units)
            report(T)
            improved = 0
            # a single check at the bound with no plan yet: if z3 finds none soon, fall
            # back to the horizons in turn, which find plans early (stats.first_plan_fallback)
            first_limit = None
            if T == H and not incremental and best is None and ub_units is None:
                first_limit = FIRST_PLAN_SECONDS
                if deadline is not None:
                    first_limit = min(first_limit, (deadline - time.perf_counter()) / 4)
            fall_back = False
            while True:
                left = None if deadline is None else deadline - time.perf_counter()
                if left is not None and left <= 0:
                    stopped = "time limit"
                    break
                wait = left if first_limit is None else (first_limit if left is None else min(left, first_limit))
                solver.set("timeout", 4294967295 if wait is None else max(1, int(wait * 1000)))
                t_check = time.perf_counter()
                res = _check(solver, ctx, lit, checks, guard)
                phases["check"] += time.perf_counter() - t_check
                if prop is not None and prop.error is not None:
                    raise prop.error  # a bug in a callback: never a silent loss of bounds
                if res == z3.sat:
                    first_limit = None
                    t_decode = time.perf_counter()
                    try:
                        plan = enc.decode(_model_truth(solver.model()))
                    except z3.Z3Exception:
                        # the watchdog (deadline) or Ctrl-C interrupted the context just
                        # as the check ended: z3 cancels the model's evaluation too
                        if interrupt.requested():
                            stopped = "interrupted"
                        elif deadline is not None and time.perf_counter() >= deadline - 0.01:
                            stopped = "time limit"
                        else:
                            raise
                        break
                    cost = enc.scaled_cost(plan)
                    phases["decode"] += time.perf_counter() - t_decode
                    best = (cost, plan)
                    improved += 1
                    if closes():
                        closed = True
                        break
                    tighten(cost - 1)
                    report(T)
                elif res == z3.unsat:
                    break
                else:
                    reason = solver.reason_unknown()
                    late = deadline is not None and time.perf_counter() >= deadline - 0.01
                    if first_limit is not None and not late and ("timeout" in reason or "cancel" in reason):
                        fall_back = not interrupt.requested()
                        if fall_back:
                            break
                    if "timeout" in reason or late:
                        stopped = "time limit"
                    elif "cancel" in reason or "interrupt" in reason:
                        # z3 catches Ctrl-C itself during a check and cancels it
                        stopped = "interrupted"
                    else:
                        stopped = reason
                    break
            per_horizon.append(
                {"horizon": T, "time_s": round(time.perf_counter() - t0, 6), "plans": improved}
            )
            if fall_back:
                fell_back = True
                break
            if stopped or closed:
                break
            done = T
            if best is not None and (T + 1) * enc.min_step >= best[0]:
                proven_early = T < H
                break
    except KeyboardInterrupt:
        stopped = "interrupted"
    except DeadlineReached as exc:
        stopped = exc.reason  # inside the next horizon's encoding: that horizon is not counted
    finally:
        if watchdog is not None:
            watchdog.cancel()
        z3_stats = _z3_stats(solver)
        if prop is not None and all(done.is_set() for done in checks):
            # else z3's global table of propagators keeps this solve alive for good
            from .smt_bounds import release_propagators

            release_propagators(solver)

    if fell_back:
        # a fresh solver for the horizons in turn: measured, the loop on the solver the
        # single check left behind was far slower than on a new one (5.4 s against > 60 s)
        spent = time.perf_counter() - start
        again = solve_smt(
            inst, None if time_limit is None else max(0.0, time_limit - spent), scale=scale, params=params,
            symmetry=symmetry, cost_to_go=cost_to_go, bounds="static" if static else bounds, lookahead=lookahead, steer=steer,
            cut=cut, incremental=True, warm_start=False, merge=merge, dive_seconds=0.0, close_gap=close_gap,
            upper_bound=upper_bound, progress=progress,
        )
        merged = {**again.stats, "first_plan_fallback": round(spent, 3)}
        if "dive" in stats:
            merged["dive"] = stats["dive"]  # the fresh solve does not dive again: these are this solve's
        merged["time_s"] = round(time.perf_counter() - start, 6)
        return dataclasses.replace(again, stats=merged)
    stats["horizon_reached"] = enc.horizon
    stats["horizons"] = per_horizon
    stats["proof_stopped_early"] = proven_early
    stats["rounding_slack"] = enc.rounding_slack(enc.horizon)
    stats.update(z3_stats)
    phases["warm_start"] = stats.get("warm_start", {}).get("time_s", 0.0)
    phases["setup"] = (time.perf_counter() - start) - sum(phases.values())  # setup is still 0 here
    stats["phases_s"] = {k: round(v, 6) for k, v in phases.items()}
    if prop is not None:
        stats["bound_propagations"] = prop.propagations
        stats["bound_prunes"] = prop.pruned
        stats["bound_cuts"] = prop.cuts
        stats["merge_cuts"] = prop.merges
    stats["time_s"] = round(time.perf_counter() - start, 6)
    if closed and best is not None:
        # proven by the bound: the encoding's own optimum K was not asked for
        stats.update(proof="bound", lower_bound=proven_lower, **_scaled_by_the_bound(inst, best[1], proven_lower, scale))
        true_cost = plan_cost(inst, best[1])
        return SolveResult(Status.OPTIMAL, best[1], true_cost, min(true_cost, proven_lower), "smt", H, stats)
    if best is not None:
        stats["scaled_cost"] = best[0]
    if stopped:
        stats["stopped"] = stopped
    if stopped is None:
        stats["proof"] = "search"
        if best is not None:
            stats["scaled_lower_bound"] = best[0]  # z3's unsat below it: the scaled optimum
        if best is None:
            return SolveResult(Status.INFEASIBLE, None, None, None, "smt", H, stats)
        return SolveResult(
            Status.OPTIMAL, best[1], plan_cost(inst, best[1]), best[0] / scale, "smt", H, stats
        )
    lower = lower_now()
    if best is not None:
        return SolveResult(Status.FEASIBLE, best[1], plan_cost(inst, best[1]), lower, "smt", H, stats)
    return SolveResult(Status.UNKNOWN, None, None, lower, "smt", H, stats)


def _scaled_by_the_bound(inst: Instance, plan: tuple[Step, ...], lower: float, scale: int) -> dict[str, int]:
    """The export's two questions for a plan proven optimal by a true-cost bound (``stats.proof == "bound"``).

    ``scaled_cost`` is the plan's scaled cost ``K`` (the export at ``K`` has it
    as a model). z3 did not prove ``K`` minimal: another plan of the same true
    cost may round down to less. ``scaled_lower_bound`` is what the bound
    proves in scaled units: every plan within the horizon costs at least
    ``lower``, so at least ``lower * scale`` minus the rounding units, and the
    export at ``scaled_lower_bound - 1`` is unsat (a relative 1e-9 covers the
    floats' error).
    """
    cost = scaled_plan_cost(inst, plan, scale)
    proven = floor(lower * scale * (1 - 1e-9)) - rounding_units(inst, inst.horizon)
    return {"scaled_cost": cost, "scaled_lower_bound": max(0, min(cost, proven))}


#: Relative tolerance of ``close_gap``: a plan within it of the proven lower bound is optimal.
#: The costs and bounds are floats; 1e-9 is the tolerance the results' own check uses
#: (:class:`~mocct_smt.plan.SolveResult`), and far below the encoding's rounding slack.
CLOSE_TOLERANCE = 1e-9


def _dive(
    inst: Instance,
    prices: Any,
    lower: float,
    seconds: float,
    deadline: float | None,
    close_gap: bool,
    upper_bound: float | None,
    progress: ProgressFn | None = None,
) -> tuple[tuple[tuple[Step, ...], float] | None, float, dict[str, Any]]:
    """Dives from the initial state (``dive_seconds`` of :func:`solve_smt`).

    Returns the cheapest plan found with its cost (None if none, or none
    cheaper than ``upper_bound``), the proven lower bound (``lower`` raised
    to the initial state's price, admissible: :class:`~mocct_smt.engines.smt_bounds.StepPrices`),
    and the statistics.
    """
    t = time.perf_counter()
    stop = t + seconds if deadline is None else min(t + seconds, t + max(0.0, deadline - t) / 10)
    s0 = initial_state(inst)
    best: tuple[tuple[Step, ...], float] | None = None
    trials = 0
    stopped: str | None = None
    # with the caller's plan, only plans up to its cost are of use (one at its cost too)
    ceiling = inf if upper_bound is None else upper_bound + CLOSE_TOLERANCE * max(1.0, abs(upper_bound))
    try:
        # a dive's expansions stop at the dives' own time too, not only at the deadline
        with prices.until(stop):
            while True:
                shown = (best[1] if best is not None else None, lower)
                trials += 1
                got = prices.dive(s0, inst.horizon, best[1] if best is not None else ceiling)
                root = prices.h1(s0, inst.horizon)
                if root is not None:
                    lower = max(lower, root)
                if got is not None:
                    cost = plan_cost(inst, got[0])
                    if (best is None or cost < best[1]) and (upper_bound is None or cost <= upper_bound):
                        validate_steps(inst, got[0])  # a plan of the step model, or an error here, not a wrong bound
                        best = (got[0], cost)
                if progress is not None and (trials == 1 or shown != (best[1] if best is not None else None, lower)):
                    # the horizon being searched; the incumbent and the bound as they change
                    progress(ProgressEvent("smt", best[1] if best is not None else None, lower, "horizon", inst.horizon))
                if root is None or root == inf or (close_gap and best is not None and _meets(best[1], lower)):
                    break
                if time.perf_counter() >= stop:
                    break
    except DeadlineReached:
        pass  # the dives' time is up (at the deadline, the caller stops before z3)
    except KeyboardInterrupt:
        stopped = "interrupted"
    info: dict[str, Any] = {"time_s": round(time.perf_counter() - t, 6), "trials": trials, "lower_bound": lower}
    if stopped is not None:
        info["stopped"] = stopped
    if best is not None:
        info["cost"] = best[1]
    return best, lower, info


def _meets(cost: float, lower: float) -> bool:
    """``cost`` is at most ``lower`` up to :data:`CLOSE_TOLERANCE` (so the plan is optimal)."""
    return cost <= lower + CLOSE_TOLERANCE * max(1.0, abs(cost))


#: Seconds (at most a quarter of the time left) the single check at the horizon bound
#: may take to find a first plan before the horizons are solved in turn instead.
FIRST_PLAN_SECONDS = 5.0

#: At most this many seconds (and a tenth of the time limit) for the warm start's ons run.
WARM_SECONDS = 5.0


def _warm_start(
    inst: Instance, enc: Encoding, deadline: float | None
) -> tuple[tuple[int, tuple[Step, ...]] | None, dict[str, Any]]:
    """A first incumbent from ``ons`` (the paper's heuristic), in the encoding's scaled cost.

    Its plan is a plan of the step model; if it has at most ``horizon``
    steps, the encoding holds it or a symmetric twin of the same cost (the
    symmetry breaking keeps one of each pair of interchangeable robots), so
    its scaled cost is an upper bound on the encoding's optimum, as any plan
    z3 finds would be.
    """
    t = time.perf_counter()
    limit = WARM_SECONDS if deadline is None else min(WARM_SECONDS, max(0.0, (deadline - t) / 10))
    info: dict[str, Any] = {"engine": "ons"}
    try:
        res = run_ons(inst, EngineOptions(time_limit=limit))
    except (DeadlineReached, MocctError) as exc:
        info.update(status="failed", reason=str(exc), time_s=round(time.perf_counter() - t, 6))
        return None, info
    info.update(status=res.status.value, time_s=round(time.perf_counter() - t, 6))
    if res.steps is None or len(res.steps) > inst.horizon:
        return None, info
    plan = tuple(res.steps)
    validate_steps(inst, plan)  # a plan of the step model, or an error here rather than a wrong bound
    info["cost"] = plan_cost(inst, plan)
    return (enc.scaled_cost(plan), plan), info


def _model_truth(model: Any) -> Callable[[Any], bool]:
    """The truth test of ``model``, completed (an unassigned Boolean is false).

    Each term is evaluated by one call of z3's C API, without building Python
    expressions: ``model.eval`` on every action literal took a tenth of a
    proof's time. z3 hash-conses terms, so a true value is z3's ``true``.
    """
    core = z3.z3core
    ctx = model.ctx
    ref = ctx.ref()
    true = z3.BoolVal(True, ctx)  # kept alive while the test is
    true_ptr = true.as_ast().value
    m = model.model
    out = (z3.Ast * 1)()

    def holds(v: Any) -> bool:
        if not core.Z3_model_eval(ref, m, v.as_ast(), True, out):
            raise z3.Z3Exception("failed to evaluate expression in the model")
        return bool(out[0].value == true_ptr)

    return holds


def _conflicts(solver: Any) -> int | None:
    st = solver.statistics()
    names = set(st.keys())
    return int(st.get_key_value("conflicts")) if "conflicts" in names else None


def _check(solver: Any, ctx: Any, lit: Any, finished: list[threading.Event], guard: Deadline | None = None) -> Any:
    """``solver.check(lit)``, interruptible by Ctrl-C and, through ``guard``, by the memory limit.

    Python runs its SIGINT handler only between bytecodes, so a check in the
    main thread would finish before Ctrl-C is seen. The check runs in a
    thread (ctypes releases the GIL); Ctrl-C in the main thread interrupts the
    z3 context, and the check returns ``unknown`` at once.

    The thread's end is an :class:`threading.Event` (appended to
    ``finished``), not ``Thread.join``: in CPython 3.11 a join interrupted by
    Ctrl-C marks the thread as stopped while it still runs (its lock is
    released on the way out), so a later ``join`` returned at once and the
    solve went on, or the process exited, with z3 still searching; that
    aborted the process ("FATAL: exception not rethrown") or crashed it when
    the solver was freed. The caller must not free the solver before every
    event is set.
    """
    out: list[Any] = []
    err: list[BaseException] = []
    done = threading.Event()
    finished.append(done)

    def work() -> None:
        try:
            out.append(solver.check(lit))
        except BaseException as exc:  # re-raised in the caller's thread
            err.append(exc)
        finally:
            done.set()

    def stop() -> None:
        """Interrupt the check and wait until z3 has returned (further Ctrl-C: keep waiting)."""
        while True:
            try:
                ctx.interrupt()
                done.wait()
                return
            except KeyboardInterrupt:
                continue

    th = threading.Thread(target=work, daemon=True)
    th.start()
    try:
        while not done.wait(0.05):
            if interrupt.requested():
                # the flag survives a KeyboardInterrupt lost in a finalizer
                interrupt.acknowledge()
                stop()
                raise KeyboardInterrupt
            if guard is not None and guard.reason() == "memory limit":
                stop()  # the time limit has its watchdog; z3's memory has no other check
                raise DeadlineReached("memory limit")
    except KeyboardInterrupt:
        stop()
        raise
    if err:
        raise err[0]
    return out[0]


@dataclass(frozen=True)
class SmtOptions(Options):
    """The options of ``smt``: the keyword arguments of :func:`solve_smt` (see there).

    ``z3_params`` is :func:`solve_smt`'s ``params``; ``bounds`` is ``True``,
    ``False`` or a name of :data:`BOUNDS`.
    """

    engine: ClassVar[str] = "smt"
    scale: int = DEFAULT_SCALE
    z3_params: Any = None
    symmetry: bool = True
    cost_to_go: bool = False
    bounds: bool | str = True
    lookahead: bool = True
    steer: bool = True
    cut: bool = True
    incremental: bool = False
    warm_start: bool | None = None
    merge: bool = True
    dive_seconds: float = DIVE_SECONDS
    close_gap: bool = True
    upper_bound: float | None = None

    def check(self) -> None:
        """``bounds`` names a mode; ``scale`` and ``dive_seconds`` are positive."""
        if isinstance(self.bounds, str) and self.bounds not in BOUNDS:
            self.fail("bounds", f"one of {', '.join(BOUNDS)} (or true/false)", self.bounds)
        if self.scale < 1:
            self.fail("scale", "a whole number >= 1", self.scale)
        if self.dive_seconds < 0:
            self.fail("dive_seconds", "a number >= 0", self.dive_seconds)
        if self.z3_params is not None and not isinstance(self.z3_params, dict):
            self.fail("z3_params", "a mapping of z3 parameters", self.z3_params)


def run(inst: Instance, opts: EngineOptions) -> SolveResult:
    """Registry entry: :func:`solve_smt` with :class:`SmtOptions`."""
    o = SmtOptions.parse(opts.extra)
    return solve_smt(
        inst,
        opts.time_limit,
        scale=o.scale,
        params=o.z3_params,
        symmetry=o.symmetry,
        cost_to_go=o.cost_to_go,
        bounds=o.bounds,
        lookahead=o.lookahead,
        steer=o.steer,
        cut=o.cut,
        incremental=o.incremental,
        warm_start=o.warm_start,
        merge=o.merge,
        dive_seconds=o.dive_seconds,
        close_gap=o.close_gap,
        upper_bound=o.upper_bound,
        progress=opts.progress,
        memory_limit=opts.memory_limit,
    )
