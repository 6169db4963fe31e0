"""The ``smt`` engine: bounded-horizon optimization in z3.

One z3 ``Solver`` holds the encoding of :mod:`mocct_smt.encode`, built one
step at a time. The goal is attached to the last step by a literal, assumed
while later horizons may follow and asserted at the last one
(``goal_asserted``). The objective is minimised by bound tightening: each plan found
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
import enum
import gc
import threading
import time
from dataclasses import dataclass
from math import floor, inf
from typing import Any, ClassVar

from .. import interrupt
from ..core import Core, smt_trail
from ..deadline import Deadline, active, now
from ..encode import DEFAULT_SCALE, Encoding, Z3Terms
from ..encode.encoding import rounding_units, scaled_plan_cost
from ..errors import DeadlineReached, MocctError
from ..model import Combine, Instance
from ..plan import SolveResult, Status, plan_cost
from ..stats import SmtStats
from ..steps import Step, initial_state, is_goal
from ..validate import validate_steps
from . import get_engine
from .base import EngineOptions, ProgressEvent, ProgressFn, no_cyclic_gc
from .options import Options

__all__ = ["Bounds", "Pricing", "SmtOptions", "SmtRun", "WarmStart", "run"]

# z3 (and ons, the warm start's engine) are imported when first needed, not with the engine: a
# solve the dives prove by the bound (most under combine: sum) asks neither, and their imports
# were a fifth of its CPU time (Figure 5 n = 8, sum: 0.05 of 0.18 CPU-s). api.solve counts an
# engine's imports as part of the run either way.

#: At most this many seconds (and a tenth of the time limit) of dives before z3 is asked.
DIVE_SECONDS = 1.0


#: z3's search counters, summed over the checks of a solve (:class:`_Z3Counters`)
_COUNTERS = ("conflicts", "decisions", "propagations", "restarts")


class _Z3Counters:
    """z3's search counters summed over the checks of one solver.

    ``SolverFor`` answers a first check without assumptions with its tactic
    solver, and every check after a later assertion with its incremental
    core; each keeps its own counters (the core's grow across its checks),
    and ``statistics()`` shows the current one's only, leaving out those at
    zero. A snapshot whose ``num checks`` did not grow is a new solver's: the
    previous one's counts are kept as an offset.
    """

    def __init__(self) -> None:
        self.offset = dict.fromkeys(_COUNTERS, 0)
        self.last: dict[str, int] = {}  # the latest snapshot; empty until a check searched

    def after_check(self, solver: Any) -> None:
        """Take the counters after a check of ``solver``."""
        st = solver.statistics()
        names = set(st.keys())
        if "num checks" not in names:
            return  # the tactic answered, or was stopped, before any search: no counters
        snap = {k: st.get_key_value(k) for k in (*_COUNTERS, "num checks") if k in names}
        if snap["num checks"] <= self.last.get("num checks", 0):
            for k in _COUNTERS:
                self.offset[k] += self.last.get(k, 0)
        self.last = snap

    def total(self, key: str) -> int | None:
        """The sum over the checks (None: no check searched)."""
        return self.offset[key] + self.last.get(key, 0) if self.last else None


def _z3_stats(solver: Any, counters: _Z3Counters, stats: SmtStats) -> None:
    """z3's own counters into ``stats``: the search's summed over its checks, memory from ``solver``."""
    st = solver.statistics()
    names = set(st.keys())

    def get(key: str) -> Any:
        return st.get_key_value(key) if key in names else None

    stats.z3_conflicts = counters.total("conflicts")
    stats.z3_decisions = counters.total("decisions")
    stats.z3_propagations = counters.total("propagations")
    stats.z3_memory = get("memory")
    stats.z3_max_memory = get("max memory")
    stats.z3_restarts = counters.total("restarts")


class Bounds(enum.StrEnum):
    """What bounds z3 is given (:attr:`SmtOptions.bounds`)."""

    PROPAGATOR = "propagator"
    STATIC = "static"
    BOTH = "both"
    NONE = "none"


class Pricing(enum.StrEnum):
    """How the propagator asks which actions are over the budget (:attr:`SmtOptions.pricing`)."""

    THRESHOLD = "threshold"
    ENUMERATE = "enumerate"


class WarmStart(enum.StrEnum):
    """Whether ons's plan is the first incumbent (:attr:`SmtOptions.warm_start`)."""

    AUTO = "auto"
    ON = "on"
    OFF = "off"


def _stopped(inst: Instance, start: float, reason: str) -> SolveResult:
    """The result of a solve stopped before it had a plan or a bound (in the root heuristic, say)."""
    stats = SmtStats(time_s=round(time.perf_counter() - start, 6), horizon_reached=0, horizons=[], stopped=reason)
    return SolveResult(Status.UNKNOWN, None, None, None, "smt", inst.horizon, stats)


class SmtRun:
    """One solve of :func:`run`, phase by phase (the module docstring's order).

    :meth:`solve` runs the phases under one deadline: the bounds
    (:meth:`_prepare_bounds`), the dives (:meth:`_run_dives`), the encoding and
    the solver (:meth:`_build_encoding`, :meth:`_build_solver`), the warm
    start and the horizon loop (:meth:`_search`, :meth:`_solve_horizon`,
    :meth:`_minimise`), the fallback to the horizons in turn
    (:meth:`_fall_back`) and the result (:meth:`_result`). The state of the
    search (the incumbent, the proven bound, the horizons done, why it
    stopped) is this object's.
    """

    def __init__(
        self,
        inst: Instance,
        options: SmtOptions,
        deadline: Deadline | None = None,
        *,
        progress: ProgressFn | None = None,
    ) -> None:
        self.inst = inst
        self.options = options
        self.deadline = deadline if deadline is not None else Deadline()
        self.progress = progress
        self.mode = options.bounds
        self.H = inst.horizon
        self.start = 0.0
        # the deadline in force (``deadline`` tightened by the one active around the run), set by solve()
        self.guard = self.deadline
        self.stats = SmtStats(scale=options.scale, bounds=self.mode.value)
        # wall seconds per phase (stats.phases_s): where a solve's time goes
        self.phases = {"setup": 0.0, "dive": 0.0, "warm_start": 0.0, "encode": 0.0, "check": 0.0, "decode": 0.0,
                       "budget": 0.0}
        # the bounds (bounds="propagator")
        self.h: Any = None
        self.need: Any = None
        self.prices: Any = None
        self.h0 = 0.0
        # a first plan from the prices, and the true-cost lower bound on every plan in the horizon
        self.dived: tuple[tuple[Step, ...], float] | None = None
        self.proven_lower = 0.0
        # z3
        self.ctx: Any = None
        self.terms: Any = None
        self.enc: Any = None
        self.solver: Any = None
        self.prop: Any = None
        self.root_units = 0
        self.root_lower = 0.0
        self.ub_units: int | None = None
        self.lits: dict[int, Any] = {}
        self.totals: dict[int, Any] = {}
        self.total: Any = None  # the total cost term of the horizon being solved
        # the search
        self.best: tuple[int, tuple[Step, ...]] | None = None  # scaled cost, plan
        self.per_horizon: list[dict[str, Any]] = []
        self.done = 0  # horizons exhausted: every plan of at most `done` steps is known
        self.stopped: str | None = None
        self.proven_early = False
        self.fell_back = False  # the single check found no first plan in time (FIRST_PLAN_SECONDS)
        self.closed = False  # the incumbent met the proven lower bound (close_gap)
        self.checks: list[threading.Event] = []  # set when each check's thread is done (_check)
        self.counters = _Z3Counters()

    # -------------------------------------------------- the run
    def solve(self) -> SolveResult:
        """The result, every phase under the run's deadline; a limit outside z3 gives the best so far."""
        self.start = time.perf_counter()
        # without the cyclic collector, as astar's search: the memo tables of the prices, the
        # propagator and the heuristic hold millions of tuples, and each full collection walked
        # them all (10 % of a proof on Figure 5 n = 8, py-spy); the young generation is collected
        # after each dive and, rarely, by the propagator (smt_bounds.GC_EVERY)
        with active(self.deadline) as guard, no_cyclic_gc():
            self.guard = guard
            try:
                return self._run()
            except DeadlineReached as exc:
                return _stopped(self.inst, self.start, exc.reason)
            except KeyboardInterrupt:
                return _stopped(self.inst, self.start, "interrupted")

    def _run(self) -> SolveResult:
        """The phases in turn (a limit outside z3 raises :class:`DeadlineReached`)."""
        if is_goal(self.inst, initial_state(self.inst)):
            return self._goal_at_start()
        self._prepare_bounds()
        early = self._run_dives()
        if early is None:
            early = self._build_encoding()
        if early is not None:
            return early
        self._build_solver()
        self._search()
        if self.fell_back:
            return self._fall_back()
        return self._result()

    def _goal_at_start(self) -> SolveResult:
        """The initial state is a goal state: the empty plan (K = 0 is proven too: no plan costs less)."""
        st = self.stats
        st.horizon_reached, st.horizons, st.rounding_slack = 0, [], 0.0
        st.scaled_cost, st.scaled_lower_bound, st.proof = 0, 0, "bound"
        st.time_s = round(time.perf_counter() - self.start, 6)
        return SolveResult(Status.OPTIMAL, (), 0.0, 0.0, "smt", self.H, st)

    @property
    def uses_propagator(self) -> bool:
        """Whether the astar-priced user propagator is attached (``bounds`` propagator or both)."""
        return self.mode in (Bounds.PROPAGATOR, Bounds.BOTH)

    @property
    def states_static(self) -> bool:
        """Whether the encoding states its static bounds and the earliest order (``bounds`` static or both)."""
        return self.mode in (Bounds.STATIC, Bounds.BOTH)

    def _prepare_bounds(self) -> None:
        """The heuristic, the steps bound and the step prices (the propagator's; none without it)."""
        if self.uses_propagator:
            from ..bounds import obtain

            core = Core(self.options.core).value
            self.h = obtain(self.inst, "astar", core=core)
            self.need = obtain(self.inst, "steps")
            self.h0 = self.h(initial_state(self.inst))
            if self.options.cut:
                self.prices = obtain(self.inst, "prices", h=self.h, steps_needed=self.need,
                                     pricing=Pricing(self.options.pricing).value, core=core)
        self.proven_lower = self.h0 if self.h0 < inf else 0.0

    # -------------------------------------------------- before z3
    def _run_dives(self) -> SolveResult | None:
        """The dives (``dive_seconds``); the result when they end the solve (a proof, or Ctrl-C)."""
        o = self.options
        if self.prices is None or o.dive_seconds <= 0 or self.h0 == inf:
            return None
        self.dived, self.proven_lower, info = _dive(
            self.inst, self.prices, self.proven_lower, o.dive_seconds, self.guard, o.close_gap,
            o.upper_bound, self.progress, stall=self._warm_wanted() or o.upper_bound is not None,
        )
        self.stats.dive = info
        self.phases["dive"] = info["time_s"]
        if o.close_gap and self.proven_lower == inf:
            # the initial state's price is inf: no plan within the horizon (a proof, as z3's unsat is)
            return self._before_z3(Status.INFEASIBLE, None, proof="bound")
        if self.dived is not None and o.close_gap and _meets(self.dived[1], self.proven_lower):
            self.stats.lower_bound = self.proven_lower
            self._scaled_by_the_bound(self.dived[0])
            return self._before_z3(Status.OPTIMAL, self.proven_lower, proof="bound")
        if "stopped" in info:
            # Ctrl-C during the dives: the best plan so far, as at the time limit
            return self._before_z3(self._plan_status(self.dived), self.proven_lower, stopped=info["stopped"])
        return None

    @staticmethod
    def _plan_status(plan: Any) -> Status:
        """``feasible`` with a plan, ``unknown`` without."""
        return Status.FEASIBLE if plan is not None else Status.UNKNOWN

    def _before_z3(
        self, status: Status, lower: float | None, *, proof: str | None = None, stopped: str | None = None
    ) -> SolveResult:
        """The result of a solve that ends before z3 (the dives, or a limit in the encoding), with its statistics."""
        with_plan = self.dived is not None and status in (Status.OPTIMAL, Status.FEASIBLE)
        plan, cost = self.dived if with_plan and self.dived is not None else (None, None)
        st = self.stats
        if proof is not None:
            st.proof = proof
        if stopped is not None:
            st.stopped = stopped
        st.horizon_reached, st.horizons = 0, []
        self.phases["setup"] = time.perf_counter() - self.start - self.phases["dive"] - self.phases["encode"]
        st.phases_s = {k: round(v, 6) for k, v in self.phases.items()}
        st.time_s = round(time.perf_counter() - self.start, 6)
        if cost is not None and lower is not None:
            lower = min(cost, lower)
        return SolveResult(status, plan, cost, lower, "smt", self.H, st)

    def _build_encoding(self) -> SolveResult | None:
        """The encoding (its actions; no step yet); the result when a limit stops it."""
        from .z3compat import Context

        o = self.options
        self.ctx = Context()  # z3compat: a Ctrl-C inside its constructor is quiet
        self.terms = Z3Terms(self.ctx)
        if self.progress is not None:
            incumbent, steps = (self.dived[1], self.dived[0]) if self.dived is not None else (None, None)
            self.progress(ProgressEvent("smt (encoding)", incumbent, self.proven_lower, "horizon", 0, steps=steps))
        t_enc = time.perf_counter()
        try:
            # the action enumeration asks the active deadline (time, memory, Ctrl-C)
            self.enc = Encoding(self.inst, self.terms, o.scale, symmetry=o.symmetry, cost_to_go=o.cost_to_go,
                                static_bounds=self.states_static,
                                earliest=self.states_static and o.earliest,
                                group_bound=o.groups)
        except (DeadlineReached, KeyboardInterrupt) as exc:
            self.phases["encode"] = time.perf_counter() - t_enc
            reason = exc.reason if isinstance(exc, DeadlineReached) else "interrupted"
            return self._before_z3(self._plan_status(self.dived), self.proven_lower, stopped=reason)
        self.phases["encode"] = time.perf_counter() - t_enc
        return None

    def _build_solver(self) -> None:
        """The z3 solver, and the propagator with the bounds (``bounds="propagator"``)."""
        import z3

        o, inst = self.options, self.inst
        ctx = self.ctx
        self.solver = solver = z3.SolverFor("QF_LIA", ctx=ctx) if not inst.goal_uses_mass else z3.Solver(ctx=ctx)
        # z3 must not take SIGINT over during a check: a Ctrl-C arriving as a check
        # ends is consumed by z3 and lost. Python's handler sees every one and
        # interrupts the context instead (mocct_smt.interrupt, _check below).
        solver.set("ctrl_c", False)
        for k, v in (o.z3_params or {}).items():
            solver.set(k, v)
        self.stats.actions = len(self.enc.actions)
        if self.uses_propagator:
            from ..bounds import obtain
            from .smt_bounds import StateBoundPropagator

            # the budget's prices give the lookahead bound on every state they price
            deep = obtain(inst, "lookahead", h=self.h, steps_needed=self.need) if o.lookahead and not o.cut else None
            self.prop = StateBoundPropagator(
                solver, inst, self.h, deep, self.need, o.scale, self.enc.rounding_units(1), steer=o.steer,
                prices=self.prices, step_units=self.enc.scaled_step_cost if o.merge else None,
                trail_class=smt_trail(Core(o.core).value, inst.n_robots),
            )
            # the initial state is decided: its bound is a plain constraint (per horizon, _encode_step)
            self.root_units = -1 if self.h0 == inf else floor(self.h0 * o.scale) - 1
        self.root_lower = max(0, self.root_units) / o.scale  # a lower bound on the true optimum
        # a plan's scaled cost is at most its true cost times the scale (one unit for float error)
        self.ub_units = None if o.upper_bound is None else floor(o.upper_bound * o.scale) + 1

    # -------------------------------------------------- what the search knows
    def _lower_now(self) -> float:
        """The proven lower bound: unseen plans have more than ``done`` acting steps."""
        lower = max((self.done + 1) * self.enc.min_step / self.options.scale, self.root_lower, self.proven_lower)
        return lower if self.best is None else min(lower, plan_cost(self.inst, self.best[1]))

    def _closes(self) -> bool:
        """With ``close_gap``: the incumbent's true cost meets the proven lower bound.

        The bound is the heuristic of the initial state or its price, which
        rises as z3's search teaches :class:`StepPrices` bounds (admissible:
        see there), so every plan within the horizon costs at least it.
        """
        if not self.options.close_gap or self.best is None:
            return False
        if self.prices is not None:
            try:
                root = self.prices.h1(initial_state(self.inst), self.H)
            except DeadlineReached:
                root = None
            if root is not None:
                self.proven_lower = max(self.proven_lower, root)
        return _meets(plan_cost(self.inst, self.best[1]), self.proven_lower)

    def _incumbent_cost(self) -> float | None:
        """The incumbent's true cost, else the caller's upper bound (what progress shows)."""
        return plan_cost(self.inst, self.best[1]) if self.best is not None else self.options.upper_bound

    def _report(self, T: int) -> None:
        if self.progress is not None:
            self.progress(ProgressEvent("smt", self._incumbent_cost(), self._lower_now(), "horizon", T,
                                        self.counters.total("conflicts"), steps=self._incumbent_steps()))

    def _incumbent_steps(self) -> tuple[Step, ...] | None:
        """The incumbent's plan, for progress (a batch run keeps it if it is killed)."""
        return self.best[1] if self.best is not None else None

    def _tighten(self, units: int) -> None:
        """Only plans of scaled cost at most ``units`` from now on."""
        t_budget = time.perf_counter()
        self.solver.add(self.total <= units)
        if self.prop is not None:
            for f in self.prop.set_budget(units):
                self.solver.add(f)
        self.phases["budget"] += time.perf_counter() - t_budget

    # -------------------------------------------------- the search
    def _search(self) -> None:
        """The warm start and the horizons, under the watchdog; z3's statistics, the propagator released."""
        # z3 honours its 'timeout' only at its own check points, and not while the
        # bounds' Python callbacks run: a watchdog interrupts the context at the
        # deadline, so the time limit holds (the result then says 'time limit')
        watchdog = None
        left = self.guard.remaining()
        if left is not None:
            watchdog = threading.Timer(left, self.ctx.interrupt)
            watchdog.daemon = True
            watchdog.start()
        try:
            self._first_incumbent()
            # the horizons to solve: all of them in turn, or the bound alone (module docstring)
            for T in range(1, self.H + 1) if self.options.incremental else [self.H]:
                if self.closed:
                    break
                if self._late():
                    self.stopped = "time limit"  # before building the next horizon's encoding
                    break
                if self._solve_horizon(T):
                    break
        except KeyboardInterrupt:
            self.stopped = "interrupted"
        except DeadlineReached as exc:
            self.stopped = exc.reason  # inside the next horizon's encoding: that horizon is not counted
        finally:
            if watchdog is not None:
                watchdog.cancel()
            _z3_stats(self.solver, self.counters, self.stats)
            if self.prop is not None and all(done.is_set() for done in self.checks):
                # else z3's global table of propagators keeps this solve alive for good
                from .z3compat import release_propagators

                release_propagators(self.solver)

    def _warm_wanted(self) -> bool:
        """Whether ons's warm start runs (:attr:`SmtOptions.warm_start`; never with the caller's upper bound)."""
        if self.options.upper_bound is not None:
            return False
        if self.options.warm_start is WarmStart.AUTO:
            # the cheaper of ons's and the dives' plans is kept: on Figure 5, n = 8, seed 0,
            # ons found the optimum and the dives did not (proof 37 s with it, 61 s without).
            # Without the propagator nothing else gives z3 a first plan (no dives), so on
            # under both combines there (SmtOptions.warm_start)
            return self.inst.combine is Combine.MAX or not self.uses_propagator
        return self.options.warm_start is WarmStart.ON

    def _first_incumbent(self) -> None:
        """The warm start's plan and the dives', the cheaper; the gap closed already, perhaps."""
        if self._warm_wanted():
            self.best, self.stats.warm_start = _warm_start(self.inst, self.enc, self.guard)
        if self.dived is not None:
            scaled = self.enc.scaled_cost(self.dived[0])
            if self.best is None or scaled < self.best[0]:
                self.best = (scaled, self.dived[0])
        self.closed = self._closes()

    def _build_next(self) -> None:
        """Encode one more step, its goal literal, and the bounds' registrations (under the deadline)."""
        t_enc = time.perf_counter()
        try:
            self._encode_step()
        finally:
            self.phases["encode"] += time.perf_counter() - t_enc
        if self.progress is not None:
            self.progress(ProgressEvent("smt (encoding)", self._incumbent_cost(), self._lower_now(), "horizon",
                                        self.enc.horizon, steps=self._incumbent_steps()))

    def _encode_step(self) -> None:
        import z3

        enc, solver, prop = self.enc, self.solver, self.prop
        assert self.guard is not None
        enc.add_step()
        T = enc.horizon
        lit = self.lits[T] = enc.goal_literal()
        for i, f in enumerate(enc.take_new()):
            if not i & 1023:
                self.guard.check()
            self.terms.assert_into(solver, f)
        total = self.totals[T] = enc.total()
        if prop is not None:
            prop.watch_state(T, enc.x[T], enc.pos[T], enc.dock[T])
            step = enc.steps[T - 1]
            ordered = sorted(step.acts, key=lambda i: enc.actions[i].base)
            prop.watch_actions(T - 1, [(enc.operation(i), step.acts[i]) for i in ordered])
            if self.root_units < 0:
                solver.add(z3.Not(lit))
            elif self.root_units - enc.rounding_units(T) > 0:
                solver.add(z3.Implies(lit, total >= self.root_units - enc.rounding_units(T)))

    def _solve_horizon(self, T: int) -> bool:
        """Minimise at horizon ``T`` (encoding it first); True when no later horizon is to be solved."""
        t0 = time.perf_counter()
        while self.enc.horizon < T:
            self._build_next()
        lit = self.lits[T]
        self.total = self.totals[T]
        if self.prop is not None:
            self.prop.set_horizon([sv.cost for sv in self.enc.steps[:T]], lit)
        if self.best is not None:
            self._tighten(self.best[0] - 1)
        elif self.ub_units is not None:
            self._tighten(self.ub_units)
        self._report(T)
        improved, fall_back = self._minimise(T, self._attach_goal(T, lit))
        self.per_horizon.append({"horizon": T, "time_s": round(time.perf_counter() - t0, 6), "plans": improved})
        if fall_back:
            self.fell_back = True
            return True
        if self.stopped or self.closed:
            return True
        self.done = T
        if self.best is not None and (T + 1) * self.enc.min_step >= self.best[0]:
            self.proven_early = T < self.H
            return True
        return False

    def _attach_goal(self, T: int, lit: Any) -> Any:
        """Assert ``T``'s goal literal if ``T`` is the last horizon; the assumption its checks need (None: none).

        At the last horizon (the only one unless ``incremental``) no later
        check assumes another goal, so with ``goal_asserted`` the literal is
        asserted and z3 checks without assumptions. z3's ``SolverFor`` then
        answers the first check with its QF_LIA tactic and preprocessing
        (the goal's units and the budget at level 0); a check with
        assumptions, and any check after a later assertion, goes to its
        incremental core. The first check is often the proof itself (the
        warm start's plan is optimal). On Figure 5 n = 6 (``max``,
        ``bounds="static"``, 10 seeds) 8 were proven, median 19.3 s, against
        7 and 37.3 s with the goal assumed
        (``bench/results/notes/2026-12-24-goal-asserted.md``).
        """
        if T != self.H or not self.options.goal_asserted:
            return lit
        self.solver.add(lit)
        return None

    def _late(self, margin: float = 0.0) -> bool:
        """Whether the time limit is at most ``margin`` seconds away."""
        left = self.guard.remaining()
        return left is not None and left <= margin

    def _first_plan_limit(self, T: int) -> float | None:
        """A single check at the bound with no plan yet: seconds to find one before the fallback (else None)."""
        o = self.options
        if T != self.H or o.incremental or self.best is not None or self.ub_units is not None:
            return None
        left = self.guard.remaining()
        return FIRST_PLAN_SECONDS if left is None else min(FIRST_PLAN_SECONDS, left / 4)

    def _minimise(self, T: int, lit: Any) -> tuple[int, bool]:
        """Check (assuming ``lit``, unless None) and tighten until unsat, a limit, or the closed gap.

        Returns the plans found, and whether to fall back.

        With no plan yet at the bound, if z3 finds none soon the caller falls
        back to the horizons in turn, which find plans early
        (``stats.first_plan_fallback``).
        """
        import z3

        first_limit = self._first_plan_limit(T)
        improved = 0
        while True:
            left = self.guard.remaining()
            if left is not None and left <= 0:
                self.stopped = "time limit"
                return improved, False
            wait = left if first_limit is None else (first_limit if left is None else min(left, first_limit))
            self.solver.set("timeout", 4294967295 if wait is None else max(1, int(wait * 1000)))
            t_check = time.perf_counter()
            res = _check(self.solver, self.ctx, lit, self.checks, self.guard)
            self.counters.after_check(self.solver)
            self.phases["check"] += time.perf_counter() - t_check
            if self.prop is not None and self.prop.error is not None:
                raise self.prop.error  # a bug in a callback: never a silent loss of bounds
            if res == z3.unsat:
                return improved, False
            if res != z3.sat:
                return improved, self._unknown(first_limit)
            first_limit = None
            if not self._take_model():
                return improved, False
            improved += 1
            if self._closes():
                self.closed = True
                return improved, False
            assert self.best is not None
            self._tighten(self.best[0] - 1)
            self._report(T)

    def _take_model(self) -> bool:
        """The model's plan as the incumbent; False when z3 cancelled its evaluation (``stopped`` says why)."""
        import z3

        from .z3compat import model_truth

        t_decode = time.perf_counter()
        try:
            plan = self.enc.decode(model_truth(self.solver.model()))
        except z3.Z3Exception:
            # the watchdog (deadline) or Ctrl-C interrupted the context just
            # as the check ended: z3 cancels the model's evaluation too
            if interrupt.requested():
                self.stopped = "interrupted"
            elif self._late(0.01):
                self.stopped = "time limit"
            else:
                raise
            return False
        cost = self.enc.scaled_cost(plan)
        self.phases["decode"] += time.perf_counter() - t_decode
        self.best = (cost, plan)
        return True

    def _unknown(self, first_limit: float | None) -> bool:
        """z3 said ``unknown``: True to fall back (the first plan's time is up), else ``stopped`` says why."""
        reason = self.solver.reason_unknown()
        late = self._late(0.01)
        if first_limit is not None and not late and ("timeout" in reason or "cancel" in reason) \
                and not interrupt.requested():
            return True
        if "timeout" in reason or late:
            self.stopped = "time limit"
        elif "cancel" in reason or "interrupt" in reason:
            # z3 catches Ctrl-C itself during a check and cancels it
            self.stopped = "interrupted"
        else:
            self.stopped = reason
        return False

    # -------------------------------------------------- the result
    def _fall_back(self) -> SolveResult:
        """A fresh solve of the horizons in turn (no dives, no warm start), with this solve's dives and time.

        Measured, the loop on the solver the single check left behind was far
        slower than on a new one (5.4 s against > 60 s).
        """
        spent = time.perf_counter() - self.start
        options = dataclasses.replace(self.options, incremental=True, warm_start=WarmStart.OFF, dive_seconds=0.0)
        again = SmtRun(self.inst, options, self.deadline, progress=self.progress).solve()
        assert isinstance(again.stats, SmtStats)
        # the fresh solve does not dive again: the dives' statistics are this solve's
        merged = again.stats.updated(first_plan_fallback=round(spent, 3), dive=self.stats.dive)
        merged.time_s = round(time.perf_counter() - self.start, 6)
        return dataclasses.replace(again, stats=merged)

    def _result(self) -> SolveResult:
        """The result of the search: its status, plan, bounds and statistics."""
        inst, enc, st, best, H = self.inst, self.enc, self.stats, self.best, self.H
        st.horizon_reached = enc.horizon
        st.horizons = self.per_horizon
        st.proof_stopped_early = self.proven_early
        st.rounding_slack = enc.rounding_slack(enc.horizon)
        self.phases["warm_start"] = st.warm_start.get("time_s", 0.0) if st.warm_start is not None else 0.0
        self.phases["setup"] = (time.perf_counter() - self.start) - sum(self.phases.values())  # setup is still 0 here
        st.phases_s = {k: round(v, 6) for k, v in self.phases.items()}
        if self.prop is not None:
            st.bound_propagations = self.prop.propagations
            st.bound_prunes = self.prop.pruned
            st.bound_cuts = self.prop.cuts
            st.merge_cuts = self.prop.merges
        st.time_s = round(time.perf_counter() - self.start, 6)
        if self.closed and best is not None:
            # proven by the bound: the encoding's own optimum K was not asked for
            st.proof, st.lower_bound = "bound", self.proven_lower
            self._scaled_by_the_bound(best[1])
            true_cost = plan_cost(inst, best[1])
            return SolveResult(Status.OPTIMAL, best[1], true_cost, min(true_cost, self.proven_lower), "smt", H, st)
        if best is not None:
            st.scaled_cost = best[0]
        if self.stopped:
            st.stopped = self.stopped
        if self.stopped is None:
            st.proof = "search"
            if best is None:
                return SolveResult(Status.INFEASIBLE, None, None, None, "smt", H, st)
            st.scaled_lower_bound = best[0]  # z3's unsat below it: the scaled optimum
            return SolveResult(Status.OPTIMAL, best[1], plan_cost(inst, best[1]), best[0] / self.options.scale,
                               "smt", H, st)
        lower = self._lower_now()
        if best is not None:
            return SolveResult(Status.FEASIBLE, best[1], plan_cost(inst, best[1]), lower, "smt", H, st)
        return SolveResult(Status.UNKNOWN, None, None, lower, "smt", H, st)

    def _scaled_by_the_bound(self, plan: tuple[Step, ...]) -> None:
        """``stats.scaled_cost`` and ``stats.scaled_lower_bound`` of a plan proven optimal by the bound."""
        self.stats.scaled_cost, self.stats.scaled_lower_bound = _scaled_by_the_bound(
            self.inst, plan, self.proven_lower, self.options.scale
        )


def _scaled_by_the_bound(inst: Instance, plan: tuple[Step, ...], lower: float, scale: int) -> tuple[int, int]:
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
    return cost, max(0, min(cost, proven))


#: Relative tolerance of ``close_gap``: a plan within it of the proven lower bound is optimal.
#: The costs and bounds are floats; 1e-9 is the tolerance the results' own check uses
#: (:class:`~mocct_smt.plan.SolveResult`), and far below the encoding's rounding slack.
CLOSE_TOLERANCE = 1e-9


def _dive(
    inst: Instance,
    prices: Any,
    lower: float,
    seconds: float,
    deadline: Deadline,
    close_gap: bool,
    upper_bound: float | None,
    progress: ProgressFn | None = None,
    *,
    stall: bool = False,
) -> tuple[tuple[tuple[Step, ...], float] | None, float, dict[str, Any]]:
    """Dives from the initial state (:attr:`SmtOptions.dive_seconds`).

    Returns the cheapest plan found with its cost (None if none, or none
    cheaper than ``upper_bound``), the proven lower bound (``lower`` raised
    to the initial state's price, admissible: :class:`~mocct_smt.bounds.prices.StepPrices`),
    and the statistics.

    With ``stall`` (another source gives z3 its first plan: ons's warm start,
    or the caller's ``upper_bound``), the dives end once they stop paying
    (:func:`_stalled`: ``info["stalled"]``): their bound, rising at its mean
    rate so far, would not meet the incumbent in the time left, so the time
    left could not prove it (the bound only decides when it closes the gap).
    """
    t = time.perf_counter()
    t_clock = now()  # the deadlines' clock (a test's fake one), for the rate of the bound
    # the dives' own time: dive_seconds, at most a tenth of the time left
    stop = deadline.share(0.1, cap=seconds)
    s0 = initial_state(inst)
    best: tuple[tuple[Step, ...], float] | None = None
    trials = 0
    stopped: str | None = None
    start_lower, stalled = lower, False
    # with the caller's plan, only plans up to its cost are of use (one at its cost too)
    ceiling = inf if upper_bound is None else upper_bound + CLOSE_TOLERANCE * max(1.0, abs(upper_bound))
    try:
        # a dive's expansions stop at the dives' own time too, not only at the deadline
        with prices.until(stop):
            while True:
                shown = (best[1] if best is not None else None, lower)
                trials += 1
                gc.collect(0)  # the young generation (the cyclic collector is off: SmtRun.solve)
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
                    progress(ProgressEvent("smt", best[1] if best is not None else None, lower, "horizon", inst.horizon,
                                           steps=best[0] if best is not None else None))
                if root is None or root == inf or (close_gap and best is not None and _meets(best[1], lower)):
                    break
                if stop.reason() is not None:
                    break
                if stall and close_gap and trials >= 2 and _stalled(
                        start_lower, lower, best[1] if best is not None else upper_bound, now() - t_clock,
                        stop.remaining()):
                    stalled = True
                    break
    except DeadlineReached:
        pass  # the dives' time is up (at the deadline, the caller stops before z3)
    except KeyboardInterrupt:
        stopped = "interrupted"
    info: dict[str, Any] = {"time_s": round(time.perf_counter() - t, 6), "trials": trials, "lower_bound": lower}
    if stopped is not None:
        info["stopped"] = stopped
    if stalled:
        info["stalled"] = True
    if best is not None:
        info["cost"] = best[1]
    return best, lower, info


def _stalled(start: float, lower: float, incumbent: float | None, elapsed: float, left: float | None) -> bool:
    """Whether the dives' bound, risen from ``start`` to ``lower`` in ``elapsed`` seconds, stops paying.

    It does when, rising on at its mean rate so far for the ``left`` seconds
    of the dives' time, it would still not meet ``incumbent``. Learning
    Real-Time A*'s bound rises fastest in its first trials (each learns the
    cheapest corrections first), so the mean rate overestimates what the
    time left would add: the dives that would have closed the gap are not
    stopped. Without an incumbent, or with no time limit on the dives, they
    go on. Measured on Figure 5 n = 8 under ``max``: the bound rose 30–60
    units a second against a gap of about 100 (the dives never closed it in
    their second, and z3 then needed 1–4 % fewer conflicts); under ``sum``
    the first trials close it.
    """
    if incumbent is None or left is None or elapsed <= 0 or _meets(incumbent, lower):
        return False
    rate = max(0.0, lower - start) / elapsed
    return not _meets(incumbent, lower + rate * left)


def _meets(cost: float, lower: float) -> bool:
    """``cost`` is at most ``lower`` up to :data:`CLOSE_TOLERANCE` (so the plan is optimal)."""
    return cost <= lower + CLOSE_TOLERANCE * max(1.0, abs(cost))


#: Seconds (at most a quarter of the time left) the single check at the horizon bound
#: may take to find a first plan before the horizons are solved in turn instead.
FIRST_PLAN_SECONDS = 5.0

#: At most this many seconds (and a tenth of the time limit) for the warm start's ons run.
WARM_SECONDS = 5.0


def _warm_start(
    inst: Instance, enc: Encoding, deadline: Deadline
) -> tuple[tuple[int, tuple[Step, ...]] | None, dict[str, Any]]:
    """A first incumbent from ``ons`` (the paper's heuristic, through the registry), in the encoding's scaled cost.

    Its plan is a plan of the step model; if it has at most ``horizon``
    steps, the encoding holds it or a symmetric twin of the same cost (the
    symmetry breaking keeps one of each pair of interchangeable robots), so
    its scaled cost is an upper bound on the encoding's optimum, as any plan
    z3 finds would be.
    """
    t = time.perf_counter()
    info: dict[str, Any] = {"engine": "ons"}
    try:
        res = get_engine("ons")(inst, EngineOptions(deadline.share(0.1, cap=WARM_SECONDS)))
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


def _check(solver: Any, ctx: Any, lit: Any, finished: list[threading.Event], guard: Deadline | None = None) -> Any:
    """``solver.check(lit)`` (``lit`` None: no assumption), interruptible by Ctrl-C and, through ``guard``, by the memory
    limit and a stop request (``--gap``).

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
            out.append(solver.check() if lit is None else solver.check(lit))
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
            why = None if guard is None else guard.reason()
            if why in ("memory limit", "stop requested"):
                # the time limit has its watchdog; z3's memory and a stop request (--gap) no other check
                stop()
                raise DeadlineReached(why)
    except KeyboardInterrupt:
        stop()
        raise
    if err:
        raise err[0]
    return out[0]


@dataclass(frozen=True)
class SmtOptions(Options):
    """The options of ``smt``.

    Attributes
    ----------
    scale
        Scaled integer units per distance unit.
    z3_params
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
        ``on``, ``off``, or ``auto`` (the default): on under ``combine: max``, the paper's
        objective, where ons takes a fraction of the proof's time (it runs
        only when the dives did not prove the optimum; the cheaper plan is
        kept); under ``sum`` off with the propagator, where ons alone took
        longer than smt's whole proof on the Figure 5 instances
        (``bench/results/notes/2026-12-15-proofs.md``), and on without it
        (``bounds`` static or none: no dives, so nothing else gives z3 a
        first plan; ``bench/results/notes/2026-12-24-time-split.md``).
    upper_bound
        The cost of a known plan (from another engine): only plans at most
        this expensive are searched for. With it, ``infeasible`` means no plan
        within the horizon costs at most ``upper_bound``, so the caller that
        holds that plan has proven it optimal.
    bounds
        ``propagator`` (the default): give z3 the ``astar``
        engine's admissible bounds on the cost to go of every encoded state,
        through a user propagator (:mod:`mocct_smt.engines.smt_bounds`;
        engine-only, not exported). ``"static"``: no propagator (nor dives,
        which need its prices); the bounds are the encoding's own implied
        constraints (:meth:`~mocct_smt.encode.Encoding.remaining_bounds`,
        argued in ``encodings/README.md``, the ones the SMT-LIB export
        states), and no search heuristic is imported: an ``smt``
        independent of ``astar``'s. ``"both"``: the propagator and the
        static constraints together (measured: z3 needs a few fewer
        conflicts and takes a little longer than with the propagator alone,
        ``bench/proofs.py --static``). ``"none"``: no bounds.
    earliest
        With ``bounds="static"`` or ``"both"``: keep only the plans whose actions come as
        early as they can (:meth:`~mocct_smt.encode.Encoding._earliest_order`;
        reorderings go, the scaled optimum stays). The export states it too.
    groups
        With ``bounds="static"`` or ``"both"``: state the delivery groups' bound
        (:mod:`mocct_smt.encode.groups`) among the static bounds.
    goal_asserted
        At the last horizon (the only one unless ``incremental``), assert its
        goal literal and check without assumptions (:meth:`SmtRun._attach_goal`).
        Off: every check assumes the goal literal (the engine before 2026-12-24).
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
        budget excludes (:class:`~mocct_smt.bounds.prices.StepPrices`).
    incremental
        Solve the horizons 1, 2, … in turn instead of one check at the
        horizon bound. The options are measured side by side in
        ``bench/proofs.py --variants``.
    merge
        With ``cut``: cut two acting steps that one step of no greater cost
        can replace (:mod:`~mocct_smt.engines.smt_bounds`, "Two steps where
        one would do").
    dive_seconds
        With ``cut``: before encoding, for at most this many seconds (and a
        tenth of the limit), dive from the initial state along the cheapest
        prices (:meth:`~mocct_smt.bounds.prices.StepPrices.dive`, trials
        of Learning Real-Time A*) for a first incumbent and a higher bound
        (``stats.dive``); stops at the first dive that meets the bound
        (``close_gap``), and, when ons's warm start or ``upper_bound`` gives
        the incumbent, once the bound stops paying: rising at its mean rate
        so far it would not meet the incumbent in the time left
        (``stats.dive["stalled"]``; :func:`_stalled`). The best plan is kept if cheaper than the warm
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
    pricing
        With ``cut``: how the propagator asks which actions of a fixed state
        are over the budget. ``threshold`` (the default): robot by robot
        (:mod:`mocct_smt.bounds.threshold`: each unit alone bounds every step
        containing it, and only the steps of units within the budget are
        priced). ``enumerate``: every step out of the state is priced (the
        reference; the same cuts, ranks and refutations, and the same bound
        on every state it does not refute).
    core
        ``compiled`` (the default): the heuristic's compiled terms, the
        compiled unit table and the propagator's compiled trail, with z3's
        ``fixed`` and ``decide`` callbacks in C (:mod:`mocct_smt.core`), where
        they are built and apply; ``python``: the pure-Python reference (the
        same values, the same decisions).
    """

    engine: ClassVar[str] = "smt"
    scale: int = DEFAULT_SCALE
    z3_params: Any = None
    symmetry: bool = True
    cost_to_go: bool = False
    bounds: Bounds = Bounds.PROPAGATOR
    lookahead: bool = True
    steer: bool = True
    cut: bool = True
    incremental: bool = False
    warm_start: WarmStart = WarmStart.AUTO
    merge: bool = True
    earliest: bool = True
    groups: bool = True
    goal_asserted: bool = True
    dive_seconds: float = DIVE_SECONDS
    close_gap: bool = True
    upper_bound: float | None = None
    pricing: Pricing = Pricing.THRESHOLD
    core: Core = Core.COMPILED

    def check(self) -> None:
        """``scale`` and ``dive_seconds`` are positive (``bounds`` and ``warm_start`` are read as their enums)."""
        if self.scale < 1:
            self.fail("scale", "a whole number >= 1", self.scale)
        if self.dive_seconds < 0:
            self.fail("dive_seconds", "a number >= 0", self.dive_seconds)
        if self.z3_params is not None and not isinstance(self.z3_params, dict):
            self.fail("z3_params", "a mapping of z3 parameters", self.z3_params)


def run(inst: Instance, opts: EngineOptions) -> SolveResult:
    """Solve ``inst`` optimally within its horizon with z3: one :class:`SmtRun` with :class:`SmtOptions`.

    Parameters
    ----------
    inst
        The instance; ``inst.horizon`` bounds the steps.
    opts
        The deadline (at its time or memory limit, a stop request or Ctrl-C
        the best plan so far comes back as ``feasible`` with a proven lower
        bound, or ``unknown``), the progress callback (each horizon, each
        better plan) and the :class:`SmtOptions`.

    Returns
    -------
    SolveResult
        ``optimal``, ``infeasible``, ``feasible`` or ``unknown``, with
        :class:`~mocct_smt.stats.SmtStats`. Every phase (the root heuristic,
        the dives, the encoding, z3) runs under the one deadline; at a limit
        ``stats["stopped"]`` says which.
    """
    return SmtRun(inst, opts.of(SmtOptions), opts.deadline, progress=opts.progress).solve()
