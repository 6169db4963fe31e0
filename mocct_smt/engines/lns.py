"""The ``lns`` engine: anytime large-neighbourhood search from ``ons``'s plan.

In the manner of MAPF-LNS (Li et al., 2021) and ALNS (Ropke and Pisinger,
2006): start from a plan, repeatedly *destroy* part of it, *repair* that part
while the rest stays fixed, and keep the repaired plan when it is cheaper.
The cost of the best plan therefore never rises; its history is returned in
``stats["history"]`` as ``[[seconds, cost], ...]``.

Start
    The cheapest of the given plan, the direct plan, PyVRP's routes (where
    the instance has a route view) and ``ons``'s plan (the registry's
    ``ons``, given at most half the time limit; :func:`_start_plan`).

Neighbourhoods (destroy) and repairs
    * ``window`` — a window of ``w`` (1–3) consecutive steps and a few robots
      (the units that set the cost of those steps, closed under docking and
      under the objects they share with other units, at most
      :data:`MAX_FREE` robots). Every other unit's operations in the window
      stay fixed. Repair: an exhaustive depth-first branch and bound
      (:func:`_solve_window`) over every step of the freed robots (solo
      units, pairs that are docked or dock, skim sets within reach and
      capacity) that moves the freed robots' objects from the window's first
      state to the same sites as the plan's window end — or, for the last
      window, to any configuration where the goal holds — with the freed
      robots ending where they ended (so the rest of the plan stays valid
      and keeps its cost), in at most ``w`` steps, or one more if the
      horizon allows. Each step's cost counts the fixed units' paths too
      (``combine: max``: the freed robots are free below the fixed units'
      longest path). The bound: the cost so far plus the fixed units' cost
      of the window's remaining steps (their paths do not depend on the
      freed robots) — admissible, as freed units only add to a step's cost.
      Destinations are the goal sites, the sites the goal names, the
      objects' window-end sites and the freed objects' current sites
      (merges); a source holds freed objects only and no fixed unit's
      destination, a destination is no fixed unit's source. Within those
      rules the repair is optimal; a search that exceeds
      :data:`WINDOW_NODES` unit choices or :data:`WINDOW_SECONDS` keeps the
      best re-plan it found (an improvement, no longer proven the best).
    * ``tail`` — the plan from step ``i`` on. Repair: ``ons`` again from the
      plan's ``i``-th state, on ``g + w·h`` with a random weight
      ``w`` in [0.3, 1] and a random step budget (a heuristic repair: below
      1 the search weighs the cost so far more and finds plans that
      balance the steps better); with at most three robots, or when at most
      :data:`ASTAR_SITES` non-goal sites still hold objects, first
      ``astar`` from that state (5 s, or 1 s with more robots; the full step model, built robot by robot
      by operator decomposition, with the admissible heuristic of
      :mod:`.astar`, pruned at the current tail's cost): an optimal repair
      of the tail. With at most three robots the first
      neighbourhood is the whole plan (step 0); an astar run from there
      that ends within its limit proves the plan it leaves optimal, and
      ``lns`` stops with ``optimal``.

    Each neighbourhood kind is drawn with a probability proportional to its
    score, which grows with its improvements (ALNS's adaptive weights).

Result
    ``feasible`` with the best plan (``optimal`` if its cost meets the lower
    bound or astar proved it), and as lower bound the root bound
    (:func:`mocct_smt.bounds.heuristic.root_bound`, obtained through
    :func:`mocct_smt.bounds.obtain`): the root value of ``astar``'s
    admissible heuristic, or, with at most three robots and more than
    :data:`~.lower.ASTAR_OBJECTS` objects, where that heuristic's walk bound is
    exponential, its per-object part ``h_req`` where that part's premise
    holds (else none); ``stats.lower_bound_kind`` names the bound used.
    On a routing problem the routing bound, where its premises hold.

Time limit
    ``--time-limit`` seconds; without one, :data:`DEFAULT_TIME_LIMIT` (30 s):
    an anytime search has no natural end.
"""

from __future__ import annotations

import contextlib
import dataclasses
import math
import random
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass
from typing import Any, ClassVar

from .. import interrupt
from ..bounds import applies, goal_named_sites, obtain, premises_of
from ..deadline import Deadline, active, now, preempting
from ..errors import DeadlineReached
from ..model import Combine, Instance
from ..plan import SolveResult, Status
from ..routing import route_plan, routing_view, trivial_plan
from ..routing.view import RoutingView
from ..stats import LnsStats, with_stats
from ..steps import Operation, State, Step, apply_step, initial_state, pair_units, unit_lengths
from ..validate import validate_steps
from . import engine_options, get_engine
from .base import EngineOptions, ProgressEvent, ProgressFn
from .decompose import decomposed
from .lower import ASTAR_ROBOTS, astar_affordable, root_lower_bound
from .options import Options
from .search import best_first, canonical_key

__all__ = ["DEFAULT_TIME_LIMIT", "MAX_FREE", "WINDOW_NODES", "LnsOptions", "run"]

#: Seconds of search when no time limit is given.
DEFAULT_TIME_LIMIT = 30.0
#: Most robots a ``window`` neighbourhood frees.
MAX_FREE = 4
#: Most unit choices one window repair may try before it stops (keeping the best found).
WINDOW_NODES = 100_000
#: Most seconds one window repair may take.
WINDOW_SECONDS = 2.0
#: With more robots, the ``tail`` repair runs astar when at most this many
#: non-goal sites still hold objects.
ASTAR_SITES = 3
#: Share of the time limit PyVRP gets for the starting routes on a pure routing instance.
ROUTE_SHARE_PURE = 0.6
#: Elsewhere (a route view that is not pure): this share, at most ROUTE_SECONDS_MIXED seconds.
ROUTE_SHARE_MIXED = 0.15
ROUTE_SECONDS_MIXED = 3.0
#: Share of the time limit the routing lower bound gets on a pure routing instance.
BOUND_SHARE = 0.2
#: Share of the time limit ons gets beside PyVRP's routes, and beside only the direct (or a given) plan.
ONS_SHARE = 0.3
ONS_SHARE_NO_ROUTES = 0.5
EPS = 1e-9
INF = math.inf


class _TooBig(Exception):
    """A window repair exceeded its node budget."""


def _replay(inst: Instance, steps: list[Step]) -> tuple[list[State], list[float]]:
    """The states before and after every step, and each step's cost."""
    s = initial_state(inst)
    states = [s]
    costs = []
    for step in steps:
        costs.append(_step_cost(inst, s, step))
        s = apply_step(s, step)
        states.append(s)
    return states, costs


def _step_cost(inst: Instance, s: State, step: Step) -> float:
    lengths = [x for op in step for x in unit_lengths(inst, s, op)]
    if not lengths:
        return 0.0
    return max(lengths) if inst.combine is Combine.MAX else sum(lengths)


def _objects_moved(s: State, op: Operation) -> set[int]:
    src = set(op.sources)
    return {o for o, x in enumerate(s.obj_site) if x in src}


def _free_set(
    states: list[State], steps: list[Step], i: int, j: int, seed: set[int]
) -> tuple[set[int], set[int]] | None:
    """Close ``seed`` robots over the window ``[i, j)``: the freed robots and objects, or None if too many."""
    free = set(seed)
    while True:
        objs: set[int] = set()
        for t in range(i, j):
            for op in steps[t]:
                if free & set(op.robots):
                    objs |= _objects_moved(states[t], op)
        grown = set(free)
        for t in range(i, j + 1):
            for r in list(grown):
                grown.add(states[t].partner[r])  # docked partners move with the decision
        for t in range(i, j):
            for op in steps[t]:
                rs = set(op.robots)
                if rs & grown or _objects_moved(states[t], op) & objs:
                    grown |= rs
        if len(grown) > MAX_FREE:
            return None
        if grown == free:
            return free, objs
        free = grown


#: A freed unit's operation: the operation, its robots' path lengths, its source sites and destination as bit masks.
_UnitOp = tuple[Operation, tuple[float, ...], int, int]


def _solve_window(
    inst: Instance,
    states: list[State],
    steps: list[Step],
    i: int,
    j: int,
    free: set[int],
    objs: set[int],
    extra_steps: int,
    deadline: Deadline,
) -> tuple[list[Step], float] | None:
    """The cheapest re-plan of the freed robots in the window, if cheaper than the plan's; see the module docstring."""
    return _WindowRepair(inst, states, steps, i, j, free, objs, extra_steps, deadline).solve()


class _WindowRepair:
    """One ``window`` repair: a depth-first branch and bound over the freed robots' steps (module docstring)."""

    def __init__(
        self,
        inst: Instance,
        states: list[State],
        steps: list[Step],
        i: int,
        j: int,
        free: set[int],
        objs: set[int],
        extra_steps: int,
        deadline: Deadline,
    ) -> None:
        """The fixed units' operations, costs and sites per window step, and what the freed robots may use."""
        self.inst, self.free, self.objs, self.deadline = inst, free, objs, deadline
        self.last = j == len(steps)
        fixed = [tuple(op for op in steps[t] if not set(op.robots) & free) for t in range(i, j)]
        fixed += [()] * extra_steps
        self.fixed, self.n_win = fixed, len(fixed)
        self.s_i, self.s_j = states[i], states[j]
        s_j = self.s_j
        # the fixed units' cost per window step, and their site sets
        self.fixed_len: list[list[float]] = []
        self.fixed_src: set[int] = set()
        self.fixed_dst_at: list[set[int]] = []
        for t, ops in enumerate(fixed):
            st = states[i + t] if t < j - i else s_j
            self.fixed_len.append([x for op in ops for x in unit_lengths(inst, st, op)])
            for op in ops:
                self.fixed_src.update(op.sources)
            self.fixed_dst_at.append({op.dest for op in ops})
        self.combine_max = inst.combine is Combine.MAX
        fixed_cost = [self.combine(ls, []) for ls in self.fixed_len]
        self.rest_fixed = [sum(fixed_cost[t:]) for t in range(self.n_win + 1)]
        original = sum(_step_cost(inst, states[t], steps[t]) for t in range(i, j))
        self.targets = {s_j.obj_site[o] for o in objs}
        self.named = goal_named_sites(inst) | frozenset(inst.goal_sites)
        self.bundle = set(inst.bundle_sites)
        self.free_list = sorted(free)
        self.d = inst.dist
        self.best: list[Any] = [original - EPS, None]
        self.nodes = [0]
        self.memo: dict[tuple[int, State], float] = {}
        self.end_pos = {r: s_j.robot_pos[r] for r in free}
        self.plan: list[Step] = []

    def combine(self, base: list[float], extra: list[float]) -> float:
        """A step's cost from its units' path lengths (``max`` or ``sum``; 0 for no unit)."""
        allv = base + extra
        if not allv:
            return 0.0
        return max(allv) if self.combine_max else sum(allv)

    def solve(self) -> tuple[list[Step], float] | None:
        """The best re-plan found (within the node and time budget), or None if none is cheaper than the plan's."""
        # at the budget, the best re-plan found so far is still a valid improvement
        with contextlib.suppress(_TooBig):
            self.dfs(0, self.s_i, 0.0)
        if self.best[1] is None:
            return None
        new_steps = [st for st in self.best[1] if st]
        return new_steps, float(self.best[0])

    def _unit_operations(self, s: State, t: int) -> dict[tuple[int, ...], list[_UnitOp]]:
        """Each freed unit's operations at window step ``t`` from ``s`` (solo robots, then pairs of freed robots)."""
        objs, s_j = self.objs, self.s_j
        by_site: dict[int, list[int]] = {}
        for o, x in enumerate(s.obj_site):
            by_site.setdefault(x, []).append(o)
        pure = [x for x, os in sorted(by_site.items()) if all(o in objs for o in os)]
        masses_of = self.inst.mass_units  # exact integer mass units
        mass = {x: sum(masses_of[o] for o in by_site[x]) for x in pure}
        sources = [x for x in pure if x not in self.fixed_dst_at[t]]
        dests = sorted(((self.named | self.targets | set(pure)) & self.bundle) - self.fixed_src)
        # at the window's last step (not the plan's) every move must bring
        # its objects to their window-end site and its robots to theirs
        final = t == self.n_win - 1 and not self.last
        site_target: dict[int, int | None] = {}
        for x in pure:
            ys = {s_j.obj_site[o] for o in by_site[x]}
            site_target[x] = ys.pop() if len(ys) == 1 else None
        end_pos = self.end_pos

        def fits(op: Operation) -> bool:
            if not final:
                return True
            if any(end_pos[r] != op.dest for r in op.robots):
                return False
            return all(site_target[x] == op.dest for x in op.sources)

        unit_ops = self._solo_operations(s, sources, dests, mass, fits)
        unit_ops.update(self._pair_operations(s, sources, dests, mass, fits))
        return unit_ops

    def _solo_operations(
        self, s: State, sources: list[int], dests: list[int], mass: dict[int, int], fits: Callable[[Operation], bool]
    ) -> dict[tuple[int, ...], list[_UnitOp]]:
        """Each freed robot's solo operations: one source's bundle (within its capacity) to a destination."""
        inst, d = self.inst, self.d
        unit_ops: dict[tuple[int, ...], list[_UnitOp]] = {}
        if not inst.mode.allows_solo:
            return unit_ops
        for r in self.free_list:
            cap = inst.solo_capacity_units[r]
            ops = []
            for x in sources:
                if mass[x] > cap:
                    continue
                for y in dests:
                    if y != x and d[x][y] < INF:
                        op = Operation((r,), (x,), x, y)
                        if fits(op):
                            ops.append((op, unit_lengths(inst, s, op), 1 << x, 1 << y))
            unit_ops[(r,)] = ops
        return unit_ops

    def _pair_operations(
        self, s: State, sources: list[int], dests: list[int], mass: dict[int, int], fits: Callable[[Operation], bool]
    ) -> dict[tuple[int, ...], list[_UnitOp]]:
        """Each pair of freed robots' operations: every skim set within reach and capacity to a destination."""
        inst, d, free = self.inst, self.d, self.free
        cap2 = inst.pair_capacity_units  # exact integer mass units
        unit_ops: dict[tuple[int, ...], list[_UnitOp]] = {}
        for r, q in pair_units(inst, s):
            if r not in free or q not in free:
                continue
            reach = inst.reach(r, q)
            ops = []
            for a in sources:
                if mass[a] > cap2:
                    continue
                near = [x for x in sources if x != a and d[a][x] <= reach] if inst.can_skim else []
                # skim sets grown site by site while the mass fits C2 (never
                # every subset of the neighbours)
                stack: list[tuple[tuple[int, ...], int, int]] = [((a,), mass[a], 0)]
                while stack:
                    S0, m0, nxt = stack.pop()
                    for k in range(nxt, len(near)):
                        if m0 + mass[near[k]] <= cap2:
                            stack.append(((*S0, near[k]), m0 + mass[near[k]], k + 1))
                    if self.deadline.reason() is not None:
                        raise _TooBig
                    S = tuple(sorted(S0))
                    src = 0
                    for x in S:
                        src |= 1 << x
                    for y in dests:
                        if y in S or d[a][y] == INF:
                            continue
                        op = Operation((r, q), S, a, y)
                        if fits(op):
                            ops.append((op, unit_lengths(inst, s, op), src, 1 << y))
            unit_ops[(r, q)] = ops
        return unit_ops

    def options(self, s: State, t: int, cutoff: float) -> Iterator[tuple[list[Operation], float]]:
        """Every step of the freed robots at window step ``t`` whose step cost (with the fixed units) is below ``cutoff``: (ops, cost)."""
        unit_ops = self._unit_operations(s, t)
        final = t == self.n_win - 1 and not self.last
        free_list, end_pos, nodes, deadline = self.free_list, self.end_pos, self.nodes, self.deadline
        combine_max = self.combine_max
        chosen: list[Operation] = []
        base = self.combine(self.fixed_len[t], [])

        def rec(k: int, used: int, srcs: int, dsts: int, cost: float) -> Iterator[tuple[list[Operation], float]]:
            # the cost of a partial step only grows as units join: prune it
            # as soon as it reaches the cutoff
            while k < len(free_list) and used >> free_list[k] & 1:
                k += 1
            if k == len(free_list):
                yield list(chosen), cost
                return
            r = free_list[k]
            if not final or s.robot_pos[r] == end_pos[r]:
                yield from rec(k + 1, used | 1 << r, srcs, dsts, cost)  # r idles
            for unit, ops in unit_ops.items():
                if unit[0] != r or (len(unit) == 2 and used >> unit[1] & 1):
                    continue
                mask = used | 1 << r | (1 << unit[1] if len(unit) == 2 else 0)
                for op, ls, src, dst in ops:
                    if src & (srcs | dsts) or dst & srcs:
                        continue
                    nodes[0] += 1
                    if nodes[0] > WINDOW_NODES or (nodes[0] & 1023 == 0 and deadline.reason() is not None):
                        raise _TooBig
                    c = max(cost, *ls) if combine_max else cost + sum(ls)
                    if c >= cutoff:
                        continue
                    chosen.append(op)
                    yield from rec(k + 1, mask, srcs | src, dsts | dst, c)
                    chosen.pop()

        yield from rec(0, 0, 0, 0, base)

    def done(self, s: State) -> bool:
        """Whether ``s`` ends the window: the goal (last window), or the freed objects and robots where the plan had them."""
        if self.last:
            return bool(self.inst.goal_test(s.obj_site))
        s_j = self.s_j
        if any(s.obj_site[o] != s_j.obj_site[o] for o in self.objs):
            return False
        return all(s.robot_pos[r] == s_j.robot_pos[r] and s.partner[r] == s_j.partner[r] for r in self.free)

    def freed_bound(self, s: State) -> float:
        """A lower bound on the freed robots' remaining path (module docstring: admissible)."""
        if self.last:
            return 0.0
        d, s_j, free = self.d, self.s_j, self.free
        pos = s.robot_pos
        out = 0.0
        for o in self.objs:
            x, y = s.obj_site[o], s_j.obj_site[o]
            if x != y:
                out = max(out, min(d[pos[r]][x] for r in free) + d[x][y])
        for r in free:
            out = max(out, d[pos[r]][self.end_pos[r]])
        return out

    def bound(self, t: int, s: State, g: float) -> float:
        """The cost so far plus a lower bound on the window's rest (the fixed units' and the freed robots')."""
        fb = self.freed_bound(s)
        rest = self.rest_fixed[t]
        return g + (max(rest, fb) if self.combine_max else rest + fb)

    def dfs(self, t: int, s: State, g: float) -> None:
        """Branch and bound from window step ``t`` in state ``s`` at cost ``g``, keeping the best re-plan in ``best``."""
        best, fixed, n_win, rest_fixed = self.best, self.fixed, self.n_win, self.rest_fixed
        if t == n_win or not self.last:
            # before the window's end the freed robots may idle from here on:
            # the fixed units' steps leave the freed objects and robots alone
            total = g + rest_fixed[t]
            if total < best[0] and self.done(s):
                best[0], best[1] = total, list(self.plan) + [tuple(fixed[u]) for u in range(t, n_win)]
        if t == n_win:
            return
        if self.bound(t, s, g) >= best[0]:
            return
        key = (t, s)
        if self.memo.get(key, INF) <= g:
            return
        self.memo[key] = g
        for ch, cost in self.options(s, t, best[0] - g - rest_fixed[t + 1]):
            step = tuple(sorted([*fixed[t], *ch]))
            nxt = apply_step(s, step) if step else s
            if self.bound(t + 1, nxt, g + cost) >= best[0]:
                continue
            self.plan.append(step)
            self.dfs(t + 1, nxt, g + cost)
            self.plan.pop()


@dataclass(frozen=True)
class _Start:
    """The plan ``lns`` starts from, and where it came from."""

    steps: tuple[Step, ...] | None
    cost: float | None
    kind: str
    status: Status = Status.FEASIBLE
    ons_stats: dict[str, Any] | None = None


def _interrupted() -> bool:
    return interrupt.requested()


def _route_seconds(view: RoutingView | None, limit: float) -> float:
    """PyVRP's share of the time: most of it where the instance is a routing problem, a little elsewhere."""
    if view is None or view.n == 0:
        return 0.0
    return limit * ROUTE_SHARE_PURE if view.pure else min(ROUTE_SECONDS_MIXED, limit * ROUTE_SHARE_MIXED)


def _start_plan(
    inst: Instance,
    limit: float,
    deadline: Deadline,
    initial: Sequence[Step] | None,
    seed: int,
) -> _Start:
    """The cheapest of the given plan, the route plan, the direct plan and ons's plan.

    The route plan (PyVRP's routes as solo chains) comes first where the
    instance has a route view; ons then gets at most :data:`ONS_SHARE` of the
    time, or all of what is left when nothing else found a plan (so ``lns``
    never has less of a start than ``ons``'s at a fraction of its limit).
    """
    found: list[_Start] = []
    if initial is not None:
        found.append(_Start(tuple(initial), validate_steps(inst, initial).cost, "initial"))
    direct = trivial_plan(inst)  # first: it needs no search and is there even past the deadline
    if direct is not None:
        found.append(_Start(direct[0], direct[1], "direct"))
    with contextlib.suppress(DeadlineReached):
        view = routing_view(inst)
        # PyVRP's share of what is left: the direct plan takes seconds at 1 000 customers
        left = min(limit, _left(deadline))
        routes = route_plan(inst, view, deadline=deadline.within(_route_seconds(view, left)), seed=seed) if view else None
        if routes is not None:
            found.append(_Start(routes[0], routes[1], "routes"))
    get_engine("ons")  # its first import (scipy: a second on a loaded machine) before ons's share is measured
    left = _left(deadline)
    # with PyVRP's routes in hand ons is one more candidate; beside the direct plan alone, the main one
    share = ONS_SHARE if any(st.kind == "routes" for st in found) else ONS_SHARE_NO_ROUTES
    ons_seconds = left if not found else min(left, limit * share)
    status = Status.UNKNOWN
    ons_stats: dict[str, Any] | None = None
    if ons_seconds > 0 and not _interrupted():
        try:
            first = _ons(inst, deadline.within(max(ons_seconds, 0.01)))
        except DeadlineReached:
            first = None
        if first is not None:
            status, ons_stats = first.status, dict(first.stats)
            if first.steps is not None and first.cost is not None:
                found.append(_Start(first.steps, first.cost, "ons"))
    if not found:
        # ons's infeasible is a proof only when no plan exists at all (none was found above)
        return _Start(None, None, "none", status if status is Status.INFEASIBLE else Status.UNKNOWN, ons_stats)
    best = min(found, key=lambda st: st.cost if st.cost is not None else INF)
    return dataclasses.replace(best, ons_stats=ons_stats)


def _left(deadline: Deadline) -> float:
    """Seconds left of ``deadline`` (lns always has a time limit: :data:`DEFAULT_TIME_LIMIT` without one)."""
    left = deadline.remaining()
    return math.inf if left is None else left


def _ons(inst: Instance, deadline: Deadline, **options: Any) -> SolveResult:
    """``ons`` through the registry, without its entry's direct-plan fallback (``lns`` has the direct plan as a start of its own)."""
    res = get_engine("ons")(inst, EngineOptions(deadline, engine_options("ons", options)))
    if res.stats.fallback is None:
        return res
    # the search's own result: the entry replaced "unknown, no plan" by the direct plan
    return SolveResult(Status.UNKNOWN, None, None, None, res.engine, res.horizon, with_stats(res.stats, fallback=None))


def _instance_at(inst: Instance, state: State) -> Instance:
    """``inst`` with ``state`` as its initial state (the objects' sites, the robots' positions and docking)."""
    objects = tuple(dataclasses.replace(o, site=x) for o, x in zip(inst.objects, state.obj_site, strict=True))
    robots = tuple(dataclasses.replace(r, start=p) for r, p in zip(inst.robots, state.robot_pos, strict=True))
    return inst.replace(objects=objects, robots=robots, initial_partner=state.partner)


def _routing_bound(inst: Instance, limit: float, deadline: Deadline) -> Any:
    """The routing lower bound, where its premises hold, with :data:`BOUND_SHARE` of the time, within ``deadline``,
    else ``None``."""
    if _left(deadline) <= 0:
        return None  # the start plan took the time (PyVRP, ons): the bound would run past the limit
    try:
        view = routing_view(inst)
        # its premises first: that imports its LP solver (scipy: seconds on a loaded machine) before its time is set
        if view is None or not view.pure or not applies(inst, "routing"):
            return None
        seconds = min(BOUND_SHARE * limit, _left(deadline))
        if seconds <= 0:
            return None
        # the routing bound reads time.perf_counter(), not the deadlines' clock; its cut loop's Python asks no
        # deadline (it ran 8-30 s past its share at 150 customers): stopped at the share's end, and thrown away
        until = deadline.within(seconds)
        with preempting(until):
            return obtain(inst, "routing", view=view, deadline=until)
    except DeadlineReached:
        return None  # the limit came inside the bound (or the import of its LP solver): the start plan stands


def run(inst: Instance, opts: EngineOptions) -> SolveResult:
    """Improve ``ons``'s plan by large-neighbourhood search until the deadline.

    Parameters
    ----------
    inst
        The instance.
    opts
        The deadline (without a time limit, :data:`DEFAULT_TIME_LIMIT`
        seconds; a stop request, ``--gap``, ends the search with the best
        plan), the progress callback (the direct plan at once, then the start
        plan's cost and the lower bound, then every improvement, each with its
        plan: a batch run keeps the last if it is killed) and the
        :class:`LnsOptions` (the same seed and number of iterations give the
        same plan).

    Returns
    -------
    SolveResult
        ``feasible`` (``optimal`` when the cost meets the lower bound) with
        stats ``history``, ``iterations``, ``improvements`` per neighbourhood
        kind, ``start_cost`` and ``start_kind`` (``initial``, ``routes``,
        ``direct`` or ``ons``), ``lower_bound_kind``, and ``stopped``
        (``time limit``, ``interrupted``, ``stop requested``, ...) when the
        search was cut short (:class:`~mocct_smt.stats.LnsStats`).
    """
    options = opts.of(LnsOptions)
    seed, initial, progress = options.seed, options.initial, opts.progress
    t0 = now()
    deadline = opts.deadline if opts.deadline.at is not None else opts.deadline.within(DEFAULT_TIME_LIMIT)
    limit = _left(deadline)
    rng = random.Random(seed)
    if inst.combine is Combine.SUM:  # where the routing bound may apply (its view is pure only under sum)
        # its LP solver's first import (scipy: two seconds on a loaded machine) now, within the time the start
        # plan's share is cut from; made at the end, before the bound's own share, it ran past the limit
        premises_of("routing")
    # the start first: a plan must not wait for a bound that may not finish in time
    direct = trivial_plan(inst) if progress is not None else None
    if progress is not None and direct is not None:
        progress(ProgressEvent("lns", direct[1], steps=direct[0]))  # a plan at once, before ons's start (batch keeps it)
    start = _start_plan(inst, limit, deadline, initial, seed)
    lower, bound_kind = root_lower_bound(inst)
    stats = LnsStats(
        start_cost=start.cost, start_kind=start.kind, start_stats=start.ons_stats, lower_bound_kind=bound_kind
    )
    if start.steps is None:
        return _without_start(inst, start, lower, stats, t0)
    routing = _routing_bound(inst, limit, deadline)
    if routing is not None and routing.value > lower:
        lower = routing.value
        stats.lower_bound_kind = f"routing bound ({routing.kind})"
    search = _Improvement(inst, list(start.steps), lower, stats, rng, deadline, t0, progress=progress)
    stopped = search.run(options.max_iterations)
    stats.time_s = round(now() - t0, 6)
    stats.history = search.history
    stats.iterations = search.iterations
    stats.tries = search.tries
    stats.improvements = search.improvements
    if stopped is not None:
        stats.stopped = stopped
    cost, lower = search.cost, search.lower
    status = Status.OPTIMAL if cost <= lower + EPS else Status.FEASIBLE
    return SolveResult(status, tuple(search.plan), cost, min(lower, cost), "lns", inst.horizon, stats)


def _without_start(inst: Instance, start: _Start, lower: float, stats: LnsStats, t0: float) -> SolveResult:
    """The result when no start plan was found: ``infeasible`` on ons's proof, else ``unknown`` with the lower bound."""
    stats.time_s = round(now() - t0, 6)
    stats.history = []
    if start.status is Status.INFEASIBLE:
        return SolveResult(Status.INFEASIBLE, None, None, None, "lns", inst.horizon, stats)
    lb = None if lower == INF else lower
    if _interrupted():
        stats.stopped = "interrupted"
    return SolveResult(Status.UNKNOWN, None, None, lb, "lns", inst.horizon, stats)


#: The neighbourhood kinds, in the order their weights are drawn.
KINDS = ("window", "tail")


class _Improvement:
    """The anytime loop of :func:`run`: destroy and repair the best plan until the bound, the limit or ``max_iterations``."""

    def __init__(
        self,
        inst: Instance,
        plan: list[Step],
        lower: float,
        stats: LnsStats,
        rng: random.Random,
        deadline: Deadline,
        t0: float,
        *,
        progress: ProgressFn | None = None,
    ) -> None:
        """The start plan, its states and cost, and ALNS's scores of the neighbourhood kinds."""
        self.inst, self.plan, self.lower, self.stats = inst, plan, lower, stats
        self.progress = progress
        self.rng, self.deadline, self.t0 = rng, deadline, t0
        self.states, self.costs = _replay(inst, plan)
        self.cost = sum(self.costs)
        self.history: list[list[float]] = [[round(now() - t0, 4), self.cost]]
        self.score = {k: 1.0 for k in KINDS}
        self.improvements = {k: 0 for k in KINDS}
        self.tries = {k: 0 for k in KINDS}
        self.iterations = 0
        self.tried_whole = False
        self.key = canonical_key(inst)

    def run(self, max_iterations: int | None) -> str | None:
        """Iterate; the reason the search was cut short (``"time limit"``, ``"interrupted"``, ``"stop requested"``), or None."""
        self._report()
        while self.cost > self.lower + EPS and self.plan:
            if _interrupted():
                return "interrupted"
            why = self.deadline.reason()  # its time, a stop request (--gap), the memory limit
            if why is not None:
                return why
            if max_iterations is not None and self.iterations >= max_iterations:
                return None
            self.iterations += 1
            kind = self._pick_kind()
            self.tries[kind] += 1
            try:
                found, proven = self._repair(kind)
            except DeadlineReached as exc:
                return exc.reason
            if found is not None:
                self._accept(kind, found)
            if proven:
                self.lower = self.cost
                self.stats.lower_bound_kind = "astar search from the initial state"
                return None
            self.score[kind] = max(0.2, self.score[kind] * 0.98)
        return None

    def _whole_first(self) -> bool:
        """Whether the next tail repair is the whole plan: few robots, not tried yet, and astar affordable."""
        inst = self.inst
        return inst.n_robots <= ASTAR_ROBOTS and not self.tried_whole and astar_affordable(inst, inst.n_objects)

    def _pick_kind(self) -> str:
        """A neighbourhood kind drawn by score (ALNS), or ``tail`` while the whole plan is to be tried first."""
        total = sum(self.score.values())
        kind = KINDS[0] if self.rng.random() * total < self.score[KINDS[0]] else KINDS[1]
        if self._whole_first():
            kind = "tail"  # with few robots, first try to solve (and prove) the whole instance
        return kind

    def _repair(self, kind: str) -> tuple[list[Step] | None, bool]:
        """Destroy and repair one neighbourhood of ``kind``: the new plan (or None) and whether astar proved optimality."""
        if kind == "window":
            return _window_move(self.inst, self.plan, self.states, self.costs, self.rng, self.deadline), False
        whole = self._whole_first()
        self.tried_whole = self.tried_whole or whole
        return _tail_move(self.inst, self.plan, self.states, self.rng, self.deadline, self.key, whole)

    def _accept(self, kind: str, found: list[Step]) -> None:
        """Keep ``found`` if it is a cheaper plan that reaches the goal within the horizon."""
        inst = self.inst
        new_states, new_costs = _replay(inst, found)
        new_cost = sum(new_costs)
        if new_cost < self.cost - EPS and bool(inst.goal_test(new_states[-1].obj_site)) and len(found) <= inst.horizon:
            self.plan, self.states, self.costs, self.cost = found, new_states, new_costs, new_cost
            self.history.append([round(now() - self.t0, 4), self.cost])
            self.improvements[kind] += 1
            self.score[kind] += 1.0
            self._report()

    def _report(self) -> None:
        """The incumbent and the lower bound, to ``progress``."""
        if self.progress is not None:
            self.progress(ProgressEvent("lns", self.cost, min(self.lower, self.cost), steps=tuple(self.plan)))


def _window_move(
    inst: Instance, plan: list[Step], states: list[State], costs: list[float], rng: random.Random, deadline: Deadline
) -> list[Step] | None:
    """Destroy a window of steps and a few robots; repair optimally (see the module docstring)."""
    n = len(plan)
    # short windows mostly: their repairs are proven optimal far more often
    w = min(n, rng.choices((1, 2, 3), weights=(6, 3, 1))[0])
    # windows whose steps are expensive are drawn more often
    weights = [sum(costs[i : i + w]) + EPS for i in range(n - w + 1)]
    i = rng.choices(range(n - w + 1), weights=weights)[0]
    j = i + w
    # seed robots: the unit that sets the cost of a window step, and one more
    lengths: list[tuple[float, tuple[int, ...]]] = []
    for t in range(i, j):
        for op in plan[t]:
            lengths.append((max(unit_lengths(inst, states[t], op)), op.robots))
    if not lengths:
        return None
    lengths.sort(reverse=True)
    seed = set(lengths[0][1])
    others = [rs for _, rs in lengths[1:] if not set(rs) & seed]
    if others and rng.random() < 0.7:
        seed |= set(rng.choice(others[:4]))
    closed = _free_set(states, plan, i, j, seed)
    if closed is None:
        closed = _free_set(states, plan, i, j, set(lengths[0][1]))
        if closed is None:
            return None
    free, objs = closed
    extra = 1 if len(plan) < inst.horizon and rng.random() < 0.3 else 0
    got = _solve_window(inst, states, plan, i, j, free, objs, extra, deadline.within(WINDOW_SECONDS))
    if got is None:
        return None
    return plan[:i] + got[0] + plan[j:]


def _tail_move(
    inst: Instance,
    plan: list[Step],
    states: list[State],
    rng: random.Random,
    deadline: Deadline,
    key: Any,
    whole: bool,
) -> tuple[list[Step] | None, bool]:
    """Destroy the plan from a random step on (from step 0 if ``whole``); repair with weighted ons (and astar with few robots).

    Returns the new plan if cheaper, and whether astar proved the returned
    (or, without one, the current) plan optimal: a search from the initial
    state, pruned at the current cost, that ran to the end.
    """
    n = len(plan)
    i = 0 if whole else rng.randrange(n)
    goal_sites = set(inst.goal_sites)
    remaining = _left(deadline)
    if remaining <= 0:
        return None, False
    proven = False
    sub = inst.replace(horizon=inst.horizon - i)
    tail_cost = sum(_step_cost(inst, states[t], plan[t]) for t in range(i, n))
    best_tail: tuple[Step, ...] | None = None
    loose = len({x for x in states[i].obj_site if x not in goal_sites})
    if (inst.n_robots <= ASTAR_ROBOTS or loose <= ASTAR_SITES) and astar_affordable(inst, loose):
        repair = deadline.within(min(remaining, 5.0 if inst.n_robots <= ASTAR_ROBOTS else 1.0))
        try:
            with active(repair):  # building the heuristic of the tail (a metric closure, count tables) is timed too
                succ, h, need = decomposed(sub, last_step=obtain(sub, "last_step")), obtain(sub, "astar"), obtain(sub, "steps")
        except DeadlineReached:
            return None, False
        res = best_first(
            sub, succ, h, engine="astar", proves_optimality=True, limits=EngineOptions(repair), key=key,
            steps_needed=need, start=states[i], upper_bound=tail_cost - EPS,
        )
        if res.steps is not None and res.cost is not None and res.cost < tail_cost - EPS:
            best_tail, tail_cost = res.steps, res.cost
        # from the initial state, an A* search that was not stopped is a
        # proof: its first goal is optimal, and with none no plan is cheaper
        # than the current one
        proven = i == 0 and res.stats.stopped is None
    remaining = _left(deadline)
    if remaining > 0 and not proven:
        weight = rng.uniform(0.3, 1.0)
        budget = rng.choice([500, 1000, 2000, 4000])
        res = _ons(_instance_at(sub, states[i]), deadline.within(10.0), weight=weight, step_budget=budget)
        if res.steps is not None and res.cost is not None and res.cost < tail_cost - EPS:
            best_tail = res.steps
    if best_tail is None:
        return None, proven
    return plan[:i] + list(best_tail), proven


@dataclass(frozen=True)
class LnsOptions(Options):
    """The options of ``lns`` (see :func:`run`).

    Attributes
    ----------
    seed
        The seed of the window choice (``--seed``).
    max_iterations
        Stop after this many windows (``None``: at the time limit).
    initial
        A valid plan (index form) to start from (``--initial``).
    """

    engine: ClassVar[str] = "lns"
    seed: int = 0
    max_iterations: int | None = None
    initial: Any = None

    def check(self) -> None:
        """``max_iterations`` is at least 1."""
        if self.max_iterations is not None and self.max_iterations < 1:
            self.fail("max_iterations", "a whole number >= 1 or none", self.max_iterations)
