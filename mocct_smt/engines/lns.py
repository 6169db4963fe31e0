"""The ``lns`` engine: anytime large-neighbourhood search from ``ons``'s plan.

In the manner of MAPF-LNS (Li et al., 2021) and ALNS (Ropke and Pisinger,
2006): start from a plan, repeatedly *destroy* part of it, *repair* that part
while the rest stays fixed, and keep the repaired plan when it is cheaper.
The cost of the best plan therefore never rises; its history is returned in
``stats["history"]`` as ``[[seconds, cost], ...]``.

Start
    ``ons``'s plan (:func:`.paper.solve_paper` with ``largest_only=True``),
    given at most half the time limit.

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
    bound or astar proved it), and as lower bound the root value of ``astar``'s admissible
    heuristic (:func:`.astar.astar_heuristic`), so that the gap is visible
    (with at most three robots and more than :data:`ASTAR_OBJECTS` objects,
    where that heuristic's walk bound is exponential, its per-object part).

Time limit
    ``--time-limit`` seconds; without one, :data:`DEFAULT_TIME_LIMIT` (30 s):
    an anytime search has no natural end.
"""

from __future__ import annotations

import contextlib
import dataclasses
import math
import random
import time
from collections.abc import Iterator, Sequence
from dataclasses import dataclass
from typing import Any, ClassVar

from .. import interrupt
from ..bounds.count import last_step_bound
from ..bounds.heuristic import astar_heuristic
from ..bounds.requirements import site_requirements
from ..bounds.routing import routing_lower_bound
from ..bounds.steps_needed import steps_lower_bound
from ..errors import DeadlineReached
from ..model import Combine, Instance
from ..plan import SolveResult, Status
from ..routing import route_plan, routing_view, trivial_plan
from ..routing.view import RoutingView
from ..steps import Operation, State, Step, apply_step, initial_state, pair_units, unit_lengths
from ..validate import validate_steps
from .base import EngineOptions
from .options import Options
from .paper import goal_named_sites, solve_paper
from .search import SearchLimits, best_first, canonical_key, decomposed

__all__ = ["DEFAULT_TIME_LIMIT", "MAX_FREE", "WINDOW_NODES", "run", "solve_lns"]

#: Seconds of search when no time limit is given.
DEFAULT_TIME_LIMIT = 30.0
#: Most robots a ``window`` neighbourhood frees.
MAX_FREE = 4
#: Most unit choices one window repair may try before it stops (keeping the best found).
WINDOW_NODES = 100_000
#: Most seconds one window repair may take.
WINDOW_SECONDS = 2.0
#: Most robots for which the ``tail`` repair always runs astar, and the first
#: neighbourhood is the whole plan.
ASTAR_ROBOTS = 3
#: With more robots, the ``tail`` repair runs astar when at most this many
#: non-goal sites still hold objects.
ASTAR_SITES = 3
#: With at most three robots, astar's heuristic adds a walk bound exponential
#: in the objects: astar runs (and gives the root bound) only up to this many.
ASTAR_OBJECTS = 12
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
        s = apply_step(inst, s, step)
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


def _solve_window(
    inst: Instance,
    states: list[State],
    steps: list[Step],
    i: int,
    j: int,
    free: set[int],
    objs: set[int],
    extra_steps: int,
    deadline: float,
) -> tuple[list[Step], float] | None:
    """The cheapest re-plan of the freed robots in the window, if cheaper than the plan's; see the module docstring."""
    last = j == len(steps)
    fixed = [tuple(op for op in steps[t] if not set(op.robots) & free) for t in range(i, j)]
    fixed += [()] * extra_steps
    n_win = len(fixed)
    s_i, s_j = states[i], states[j]
    # the fixed units' cost per window step, and their site sets
    fixed_len: list[list[float]] = []
    fixed_src: set[int] = set()
    fixed_dst_at: list[set[int]] = []
    for t, ops in enumerate(fixed):
        st = states[i + t] if t < j - i else s_j
        fixed_len.append([x for op in ops for x in unit_lengths(inst, st, op)])
        for op in ops:
            fixed_src.update(op.sources)
        fixed_dst_at.append({op.dest for op in ops})
    combine_max = inst.combine is Combine.MAX

    def combine(base: list[float], extra: list[float]) -> float:
        allv = base + extra
        if not allv:
            return 0.0
        return max(allv) if combine_max else sum(allv)

    fixed_cost = [combine(ls, []) for ls in fixed_len]
    rest_fixed = [sum(fixed_cost[t:]) for t in range(n_win + 1)]
    original = sum(_step_cost(inst, states[t], steps[t]) for t in range(i, j))
    targets = {s_j.obj_site[o] for o in objs}
    named = goal_named_sites(inst) | frozenset(inst.goal_sites)
    bundle = set(inst.bundle_sites)
    free_list = sorted(free)
    d = inst.dist
    cap2 = inst.pair_capacity_units  # exact integer mass units
    masses_of = inst.mass_units
    goal_test = inst.goal_test
    best: list[Any] = [original - EPS, None]
    nodes = [0]
    memo: dict[tuple[int, State], float] = {}
    end_pos = {r: s_j.robot_pos[r] for r in free}

    def options(s: State, t: int, cutoff: float) -> Iterator[tuple[list[Operation], float]]:
        """Every step of the freed robots at window step ``t`` whose step cost (with the fixed units) is below ``cutoff``: (ops, cost)."""
        by_site: dict[int, list[int]] = {}
        for o, x in enumerate(s.obj_site):
            by_site.setdefault(x, []).append(o)
        pure = [x for x, os in sorted(by_site.items()) if all(o in objs for o in os)]
        mass = {x: sum(masses_of[o] for o in by_site[x]) for x in pure}
        sources = [x for x in pure if x not in fixed_dst_at[t]]
        dests = sorted(((named | targets | set(pure)) & bundle) - fixed_src)
        # at the window's last step (not the plan's) every move must bring
        # its objects to their window-end site and its robots to theirs
        final = t == n_win - 1 and not last
        site_target: dict[int, int | None] = {}
        for x in pure:
            ys = {s_j.obj_site[o] for o in by_site[x]}
            site_target[x] = ys.pop() if len(ys) == 1 else None

        def fits(op: Operation) -> bool:
            if not final:
                return True
            if any(end_pos[r] != op.dest for r in op.robots):
                return False
            return all(site_target[x] == op.dest for x in op.sources)
        unit_ops: dict[tuple[int, ...], list[tuple[Operation, tuple[float, ...], int, int]]] = {}
        if inst.mode.allows_solo:
            for r in free_list:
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
                    if time.perf_counter() > deadline:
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
        chosen: list[Operation] = []
        base = combine(fixed_len[t], [])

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
                    if nodes[0] > WINDOW_NODES or (nodes[0] & 1023 == 0 and time.perf_counter() > deadline):
                        raise _TooBig
                    c = max(cost, *ls) if combine_max else cost + sum(ls)
                    if c >= cutoff:
                        continue
                    chosen.append(op)
                    yield from rec(k + 1, mask, srcs | src, dsts | dst, c)
                    chosen.pop()

        yield from rec(0, 0, 0, 0, base)

    def done(s: State) -> bool:
        if last:
            return bool(goal_test(s.obj_site))
        if any(s.obj_site[o] != s_j.obj_site[o] for o in objs):
            return False
        return all(s.robot_pos[r] == s_j.robot_pos[r] and s.partner[r] == s_j.partner[r] for r in free)

    plan: list[Step] = []

    def freed_bound(s: State) -> float:
        """A lower bound on the freed robots' remaining path (module docstring: admissible)."""
        if last:
            return 0.0
        pos = s.robot_pos
        out = 0.0
        for o in objs:
            x, y = s.obj_site[o], s_j.obj_site[o]
            if x != y:
                out = max(out, min(d[pos[r]][x] for r in free) + d[x][y])
        for r in free:
            out = max(out, d[pos[r]][end_pos[r]])
        return out

    def bound(t: int, s: State, g: float) -> float:
        fb = freed_bound(s)
        return g + (max(rest_fixed[t], fb) if combine_max else rest_fixed[t] + fb)

    def dfs(t: int, s: State, g: float) -> None:
        if t == n_win or not last:
            # before the window's end the freed robots may idle from here on:
            # the fixed units' steps leave the freed objects and robots alone
            total = g + rest_fixed[t]
            if total < best[0] and done(s):
                best[0], best[1] = total, list(plan) + [tuple(fixed[u]) for u in range(t, n_win)]
        if t == n_win:
            return
        if bound(t, s, g) >= best[0]:
            return
        key = (t, s)
        if memo.get(key, INF) <= g:
            return
        memo[key] = g
        for ch, cost in options(s, t, best[0] - g - rest_fixed[t + 1]):
            step = tuple(sorted([*fixed[t], *ch]))
            nxt = apply_step(inst, s, step) if step else s
            if bound(t + 1, nxt, g + cost) >= best[0]:
                continue
            plan.append(step)
            dfs(t + 1, nxt, g + cost)
            plan.pop()

    # at the budget, the best re-plan found so far is still a valid improvement
    with contextlib.suppress(_TooBig):
        dfs(0, s_i, 0.0)
    if best[1] is None:
        return None
    new_steps = [st for st in best[1] if st]
    return new_steps, float(best[0])


def _astar_affordable(inst: Instance, loose: int) -> bool:
    """Whether astar's heuristic is cheap enough here: with at most three robots it adds a walk bound exponential in the objects."""
    return inst.n_robots > ASTAR_ROBOTS or loose <= ASTAR_OBJECTS


def _root_bound(inst: Instance, h_astar: Any) -> float:
    """A lower bound on the optimum: astar's heuristic at the initial state, or, where that is too expensive, its per-object part.

    The per-object part (admissible under both combines): an object that the
    goal requires elsewhere must be reached by some robot and carried to an
    allowed site, over one or more steps, so the plan costs at least the
    nearest robot's distance to it plus its distance to the nearest allowed
    site.
    """
    s0 = initial_state(inst)
    if inst.goal_test(s0.obj_site):
        return 0.0
    if _astar_affordable(inst, inst.n_objects):
        return float(h_astar(s0))
    req = site_requirements(inst)
    if req.impossible:
        return INF
    d = inst.dist
    out = 0.0
    for o, sites in req.allowed.items():
        x = s0.obj_site[o]
        if x in sites:
            continue
        out = max(out, min(d[p][x] for p in s0.robot_pos) + min(d[x][a] for a in sites))
    return out


@dataclass(frozen=True)
class _Start:
    """The plan ``lns`` starts from, and where it came from."""

    steps: tuple[Step, ...] | None
    cost: float | None
    kind: str
    status: Status = Status.FEASIBLE
    ons_stats: Any = None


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
    deadline: float,
    memory_limit: float | None,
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
        routes = route_plan(inst, view, time_limit=_route_seconds(view, limit), seed=seed) if view else None
        if routes is not None:
            found.append(_Start(routes[0], routes[1], "routes"))
    left = deadline - time.perf_counter()
    # with PyVRP's routes in hand ons is one more candidate; beside the direct plan alone, the main one
    share = ONS_SHARE if any(st.kind == "routes" for st in found) else ONS_SHARE_NO_ROUTES
    ons_seconds = left if not found else min(left, limit * share)
    status = Status.UNKNOWN
    ons_stats: Any = None
    if ons_seconds > 0 and not _interrupted():
        try:
            first = solve_paper(inst, largest_only=True, limits=SearchLimits(max(ons_seconds, 0.01), memory_limit=memory_limit))
        except DeadlineReached:
            first = None
        if first is not None:
            status, ons_stats = first.status, first.stats
            if first.steps is not None and first.cost is not None:
                found.append(_Start(first.steps, first.cost, "ons"))
    if not found:
        # ons's infeasible is a proof only when no plan exists at all (none was found above)
        return _Start(None, None, "none", status if status is Status.INFEASIBLE else Status.UNKNOWN, ons_stats)
    best = min(found, key=lambda st: st.cost if st.cost is not None else INF)
    return dataclasses.replace(best, ons_stats=ons_stats)


def _routing_bound(inst: Instance, limit: float) -> Any:
    """The routing lower bound of a pure routing instance, with :data:`BOUND_SHARE` of the time (else ``None``)."""
    try:
        view = routing_view(inst)
    except DeadlineReached:
        return None
    if view is None or not view.pure:
        return None
    return routing_lower_bound(inst, view, deadline=time.perf_counter() + BOUND_SHARE * limit)


def solve_lns(
    inst: Instance,
    *,
    time_limit: float | None = None,
    seed: int = 0,
    max_iterations: int | None = None,
    memory_limit: float | None = None,
    initial: Sequence[Step] | None = None,
) -> SolveResult:
    """Improve ``ons``'s plan by large-neighbourhood search until the time limit.

    Parameters
    ----------
    inst
        The instance.
    time_limit
        Seconds (default :data:`DEFAULT_TIME_LIMIT`).
    seed
        Seed of the neighbourhood choices (the same seed and the same
        number of iterations give the same plan).
    max_iterations
        Stop after this many neighbourhoods (for tests); default: only the time.
    memory_limit
        MB, for ons's start (see :class:`.search.SearchLimits`).
    initial
        A valid plan to start from (one of the candidates for the start).

    Returns
    -------
    SolveResult
        ``feasible`` (``optimal`` when the cost meets the lower bound) with
        stats ``history``, ``iterations``, ``improvements`` per neighbourhood
        kind, ``start_cost`` and ``start_kind`` (``initial``, ``routes``,
        ``direct`` or ``ons``), ``lower_bound_kind``, and ``stopped``
        (``time limit`` or ``interrupted``) when the search was cut short.
    """
    limit = DEFAULT_TIME_LIMIT if time_limit is None else time_limit
    t0 = time.perf_counter()
    deadline = t0 + limit
    rng = random.Random(seed)
    # the start first: a plan must not wait for a bound that may not finish in time
    start = _start_plan(inst, limit, deadline, memory_limit, initial, seed)
    try:
        h_astar: Any = astar_heuristic(inst)
        lower = _root_bound(inst, h_astar)
    except DeadlineReached:
        h_astar, lower, bound_kind = None, 0.0, "none (the deadline came first)"
    else:
        bound_kind = "astar root heuristic"
    stats: dict[str, Any] = {
        "start_cost": start.cost,
        "start_kind": start.kind,
        "start_stats": start.ons_stats,
        "lower_bound_kind": bound_kind,
    }
    if start.steps is None:
        stats["time_s"] = round(time.perf_counter() - t0, 6)
        stats["history"] = []
        if start.status is Status.INFEASIBLE:
            return SolveResult(Status.INFEASIBLE, None, None, None, "lns", inst.horizon, stats)
        lb = None if lower == INF else lower
        if _interrupted():
            stats["stopped"] = "interrupted"
        return SolveResult(Status.UNKNOWN, None, None, lb, "lns", inst.horizon, stats)
    plan = list(start.steps)
    routing = _routing_bound(inst, limit)
    if routing is not None and routing.value > lower:
        lower = routing.value
        stats["lower_bound_kind"] = f"routing bound ({routing.kind})"
    states, costs = _replay(inst, plan)
    cost = sum(costs)
    history: list[list[float]] = [[round(time.perf_counter() - t0, 4), cost]]
    kinds = ["window", "tail"]
    score = {k: 1.0 for k in kinds}
    improvements = {k: 0 for k in kinds}
    tries = {k: 0 for k in kinds}
    iterations = 0
    tried_whole = False
    key = canonical_key(inst)
    stopped: str | None = None
    while cost > lower + EPS and plan:
        if _interrupted():
            stopped = "interrupted"
            break
        if time.perf_counter() >= deadline:
            stopped = "time limit"
            break
        if max_iterations is not None and iterations >= max_iterations:
            break
        iterations += 1
        total = sum(score.values())
        kind = kinds[0] if rng.random() * total < score[kinds[0]] else kinds[1]
        if inst.n_robots <= ASTAR_ROBOTS and not tried_whole and _astar_affordable(inst, inst.n_objects):
            kind = "tail"  # with few robots, first try to solve (and prove) the whole instance
        tries[kind] += 1
        found: list[Step] | None = None
        proven = False
        if kind == "window":
            try:
                found = _window_move(inst, plan, states, costs, rng, deadline)
            except DeadlineReached:
                stopped = "time limit"
                break
        else:
            whole = inst.n_robots <= ASTAR_ROBOTS and not tried_whole and _astar_affordable(inst, inst.n_objects)
            tried_whole = tried_whole or whole
            try:
                found, proven = _tail_move(inst, plan, states, rng, deadline, h_astar, key, whole)
            except DeadlineReached:
                stopped = "time limit"
                break
        if found is not None:
            new_states, new_costs = _replay(inst, found)
            new_cost = sum(new_costs)
            if new_cost < cost - EPS and bool(inst.goal_test(new_states[-1].obj_site)) and len(found) <= inst.horizon:
                plan, states, costs, cost = found, new_states, new_costs, new_cost
                history.append([round(time.perf_counter() - t0, 4), cost])
                improvements[kind] += 1
                score[kind] += 1.0
        if proven:
            lower = cost
            stats["lower_bound_kind"] = "astar search from the initial state"
            break
        score[kind] = max(0.2, score[kind] * 0.98)
    stats.update(
        {
            "time_s": round(time.perf_counter() - t0, 6),
            "history": history,
            "iterations": iterations,
            "tries": tries,
            "improvements": improvements,
        }
    )
    if stopped is not None:
        stats["stopped"] = stopped
    status = Status.OPTIMAL if cost <= lower + EPS else Status.FEASIBLE
    return SolveResult(status, tuple(plan), cost, min(lower, cost), "lns", inst.horizon, stats)


def _window_move(
    inst: Instance, plan: list[Step], states: list[State], costs: list[float], rng: random.Random, deadline: float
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
    got = _solve_window(inst, states, plan, i, j, free, objs, extra, min(deadline, time.perf_counter() + WINDOW_SECONDS))
    if got is None:
        return None
    return plan[:i] + got[0] + plan[j:]


def _tail_move(
    inst: Instance,
    plan: list[Step],
    states: list[State],
    rng: random.Random,
    deadline: float,
    h_astar: Any,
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
    remaining = deadline - time.perf_counter()
    if remaining <= 0:
        return None, False
    proven = False
    sub = inst.replace(horizon=inst.horizon - i)
    tail_cost = sum(_step_cost(inst, states[t], plan[t]) for t in range(i, n))
    best_tail: tuple[Step, ...] | None = None
    loose = len({x for x in states[i].obj_site if x not in goal_sites})
    if (inst.n_robots <= ASTAR_ROBOTS or loose <= ASTAR_SITES) and _astar_affordable(inst, loose):
        limit = min(remaining, 5.0 if inst.n_robots <= ASTAR_ROBOTS else 1.0)
        res = best_first(
            sub,
            decomposed(sub, last_step=last_step_bound(sub)),
            astar_heuristic(sub),
            engine="astar",
            proves_optimality=True,
            limits=SearchLimits(limit),
            key=key,
            steps_needed=steps_lower_bound(sub),
            start=states[i],
            upper_bound=tail_cost - EPS,
        )
        if res.steps is not None and res.cost is not None and res.cost < tail_cost - EPS:
            best_tail, tail_cost = res.steps, res.cost
        # from the initial state, an A* search that was not stopped is a
        # proof: its first goal is optimal, and with none no plan is cheaper
        # than the current one
        proven = i == 0 and "stopped" not in res.stats
    remaining = deadline - time.perf_counter()
    if remaining > 0 and not proven:
        weight = rng.uniform(0.3, 1.0)
        budget = rng.choice([500, 1000, 2000, 4000])
        res = solve_paper(
            sub,
            largest_only=True,
            limits=SearchLimits(min(remaining, 10.0)),
            start=states[i],
            weight=weight,
            step_budget=budget,
        )
        if res.steps is not None and res.cost is not None and res.cost < tail_cost - EPS:
            best_tail = res.steps
    if best_tail is None:
        return None, proven
    return plan[:i] + list(best_tail), proven


@dataclass(frozen=True)
class LnsOptions(Options):
    """The options of ``lns`` (see :func:`solve_lns`).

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


def run(inst: Instance, opts: EngineOptions) -> SolveResult:
    """Registry entry of ``lns``: :func:`solve_lns` with :class:`LnsOptions`."""
    options = LnsOptions.parse(opts.extra)
    return solve_lns(
        inst,
        time_limit=opts.time_limit,
        seed=options.seed,
        max_iterations=options.max_iterations,
        memory_limit=opts.memory_limit,
        initial=options.initial,
    )
