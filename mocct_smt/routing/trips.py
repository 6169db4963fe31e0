"""Cluster trips: plans of pair skims and solo chains, and a destroy-and-repair search over them.

A *trip* is what one unit does from a goal site back to a goal site: a
sequence of *stops*, each an anchor and the sites gathered there (the anchor
first), and a destination goal site. As MOCCT steps a trip of ``k`` stops is
``k`` tows by one unit: stop ``i``'s sites (holding, from the second stop on,
the bundle brought by the tow before) go to stop ``i + 1``'s anchor, where
they merge, and the last stop's bundle goes to the destination. A trip whose
stops are single sites and whose mass fits one robot is a *solo* trip (a
chain, as in :mod:`.realise`); any other is a *pair* trip, towed by a docked
pair: every site of a stop within the pair's reach of its anchor, the trip's
whole mass within C2. Each loose object (one the goal sends to a goal site)
is in exactly one trip; the destination is the goal site, allowed to every
object of the trip, nearest to the last anchor.

The direct plan is one trip per object. Clustered objects are cheaper in
fewer trips: a pair that skims three objects within its tails' reach saves
two round trips, and a heavy object that needs a pair anyway takes light
neighbours along for the hull's perimeter.

Schedule
    Robots are grouped into fixed pairs (the pairs docked at the start, then
    the solo robots in order), so that a pair unit is always docked already
    or made of two solo robots. Step by step, among the trips' next tows
    (a trip's tows in successive steps), the one whose cheapest free unit
    pays most goes first (``combine: max``: the long tows share a step; under
    ``sum`` the cheapest first), each to its cheapest free unit, until no
    free unit can take a tow. Every step is valid by construction: sources
    are distinct loose sites, each in one trip; destinations are goal sites
    (never sources) or the trip's own next anchor, towed only in a later step.

Search (:func:`cluster_plan`)
    Start: the direct trips and a greedy insertion of every object (heaviest
    first) into the trip where it adds least to the sum of trips' lengths
    times their robots. Then, until the time budget, destroy and repair:
    remove a few objects (at random, an object and its nearest neighbours,
    or whole trips near each other), re-insert them greedily (heaviest first
    or in random order, with a little noise), schedule, and keep the result
    if its cost is below the current one (a threshold that shrinks to zero,
    so the search can leave a local minimum early on). The best schedule is
    returned, replayed by the validator.
"""

from __future__ import annotations

import contextlib
import math
import random
import time
from collections.abc import Sequence
from dataclasses import dataclass

from ..bounds.requirements import site_requirements
from ..deadline import check
from ..errors import DeadlineReached, PlanError
from ..model import Combine, Instance, SiteKind
from ..steps import Operation, Step, initial_state
from ..validate import validate_steps

__all__ = ["cluster_plan", "cluster_trips_apply"]

INF = math.inf
#: An object is offered to this many trips, those with a stop nearest to it.
NEAREST_TRIPS = 8
#: A stop: its sites, the anchor first.
Stop = list[int]
#: A trip: its stops in order.
Trip = list[Stop]


def cluster_trips_apply(inst: Instance) -> bool:
    """Whether :func:`cluster_plan` can plan ``inst``: its direct plan exists as trips and pairs may skim.

    Parameters
    ----------
    inst
        The instance.

    Returns
    -------
    bool
    """
    return _Context.build(inst) is not None


def cluster_plan(
    inst: Instance, *, time_limit: float = 1.0, seed: int = 0, max_iterations: int | None = None
) -> tuple[tuple[Step, ...], float] | None:
    """The cheapest plan of cluster trips found in ``time_limit`` seconds, and its validated cost.

    Parameters
    ----------
    inst
        The instance.
    time_limit
        Seconds of search (the active deadline, if earlier, ends it too).
    seed
        Seed of the destroy and repair choices.
    max_iterations
        Stop after this many destroy-and-repair rounds (default: only the time).

    Returns
    -------
    tuple or None
        ``(steps, cost)``; ``None`` when the instance has no plan of trips
        (a goal that is not "loose objects to goal sites", or an object that
        no unit can tow).
    """
    ctx = _Context.build(inst)
    if ctx is None:
        return None
    search = _Search(ctx, random.Random(seed), time.perf_counter() + time_limit)
    with contextlib.suppress(DeadlineReached):
        search.run(max_iterations)
    if search.best_steps is None:
        return None
    try:
        return search.best_steps, validate_steps(inst, search.best_steps).cost
    except PlanError:  # a bug in the schedule: never a plan for the user
        return None


@dataclass
class _Context:
    """What the trips need of the instance: loose sites, their masses and goals, the units."""

    inst: Instance
    loose: list[int]
    mass: dict[int, int]
    goals: dict[int, frozenset[int]]
    pairs: list[tuple[int, int]]
    reach: float
    cap1: int
    cap2: int
    solo: bool
    skim: bool

    @staticmethod
    def build(inst: Instance) -> _Context | None:
        """The context, or ``None`` where trips cannot reach the goal."""
        req = site_requirements(inst)
        if req.impossible or inst.n_robots == 0:
            return None
        start = [o.site for o in inst.objects]
        goal_sites = frozenset(g for g in inst.goal_sites if inst.site_kinds[g] is SiteKind.GOAL)
        loose: list[int] = []
        mass: dict[int, int] = {}
        goals: dict[int, frozenset[int]] = {}
        final = list(start)
        for o, allowed in sorted(req.allowed.items()):
            if start[o] in allowed:
                continue
            ok = allowed & goal_sites
            if not ok:
                return None
            x = start[o]
            loose.append(x)
            mass[x] = mass.get(x, 0) + inst.mass_units[o]
            goals[x] = ok
            final[o] = min(ok, key=lambda g: (inst.dist[x][g], g))
        if not loose or not inst.goal_test(tuple(final)) or len(set(loose)) != len(loose):
            return None
        pairs = _fixed_pairs(inst) if inst.mode.allows_pairs else []
        reach = min((inst.reach(r, q) for r, q in pairs), default=0.0)
        solo = inst.mode.allows_solo
        cap1 = max(inst.solo_capacity_units) if solo else -1
        cap2 = inst.pair_capacity_units if pairs else -1
        if any(m > max(cap1, cap2) for m in mass.values()):
            return None
        return _Context(inst, loose, mass, goals, pairs, reach, cap1, cap2, solo, inst.can_skim)


def _fixed_pairs(inst: Instance) -> list[tuple[int, int]]:
    """The robots' fixed pairs: those docked at the start, then the solo robots two by two in order."""
    partner = inst.initial_partner
    pairs = [(r, p) for r, p in enumerate(partner) if r < p]
    single = [r for r, p in enumerate(partner) if r == p]
    pairs += [(single[i], single[i + 1]) for i in range(0, len(single) - 1, 2)]
    return pairs


class _Trips:
    """The geometry of trips: lengths, kinds, masses, destinations and insertions."""

    def __init__(self, ctx: _Context) -> None:
        self.ctx, self.d, self.inst = ctx, ctx.inst.dist, ctx.inst

    def mass(self, trip: Trip) -> int:
        return sum(self.ctx.mass[x] for stop in trip for x in stop)

    def is_solo(self, trip: Trip, mass: int | None = None) -> bool:
        """Whether a solo robot tows the trip (single-site stops within C1)."""
        m = self.mass(trip) if mass is None else mass
        return self.ctx.solo and m <= self.ctx.cap1 and all(len(stop) == 1 for stop in trip)

    def feasible(self, trip: Trip) -> bool:
        """A unit can tow the trip: a solo robot, or a pair within reach, capacity and a shared goal."""
        if self.dest(trip) is None:
            return False
        m = self.mass(trip)
        if self.is_solo(trip, m):
            return True
        if m > self.ctx.cap2:
            return False
        if any(len(stop) > 1 for stop in trip) and not self.ctx.skim:
            return False
        d, reach = self.d, self.ctx.reach
        return all(d[stop[0]][x] <= reach for stop in trip for x in stop)

    def dest(self, trip: Trip) -> int | None:
        """The goal site allowed to every site of the trip, nearest to its last anchor."""
        goals = self.ctx.goals
        common: frozenset[int] | None = None
        for stop in trip:
            for x in stop:
                common = goals[x] if common is None else common & goals[x]
        if not common:
            return None
        last = trip[-1][0]
        return min(common, key=lambda g: (self.d[last][g], g))

    def length(self, trip: Trip) -> float:
        """A robot's path over the trip from its destination and back, as if it started there."""
        dest = self.dest(trip)
        if dest is None:
            return INF
        d, g = self.d, self.inst.perimeter
        total, here = 0.0, dest
        for stop in trip:
            total += d[here][stop[0]] + (g(stop) if len(stop) > 1 else 0.0)
            here = stop[0]
        return total + d[here][dest]

    def price(self, trip: Trip) -> float:
        """The trip's length times its robots (the proxy the insertions minimise); ``inf`` if infeasible."""
        if not trip:
            return 0.0
        if not self.feasible(trip):
            return INF
        return self.length(trip) * (1 if self.is_solo(trip) else 2)

    def best_anchor(self, trip: Trip, i: int, stop: Stop) -> Stop | None:
        """``stop`` with the anchor (a site within reach of all others) that makes trip stop ``i`` cheapest."""
        d, reach = self.d, self.ctx.reach
        if len(stop) == 1:
            return stop
        best: Stop | None = None
        best_len = INF
        for a in stop:
            if any(d[a][x] > reach for x in stop):
                continue
            cand = [a, *(x for x in stop if x != a)]
            trial = [*trip[:i], cand, *trip[i + 1 :]]
            value = self.length(trial)
            if value < best_len:
                best, best_len = cand, value
        return best

    def insertions(self, trip: Trip, x: int) -> list[Trip]:
        """Every trip made by adding site ``x`` to ``trip``: into a stop (re-anchored), or as a new stop."""
        out: list[Trip] = []
        d, reach = self.d, self.ctx.reach
        if self.ctx.skim and self.ctx.pairs:
            for i, stop in enumerate(trip):
                if d[stop[0]][x] > 2 * reach:
                    continue
                new = self.best_anchor(trip, i, [*stop, x])
                if new is not None:
                    out.append([*trip[:i], new, *trip[i + 1 :]])
        for i in range(len(trip) + 1):
            out.append([*trip[:i], [x], *trip[i:]])
        return out

    def remove(self, trip: Trip, x: int) -> tuple[Trip, list[int]]:
        """``trip`` without site ``x``, and the sites that had to leave with it (a stop left without an anchor)."""
        out: Trip = []
        spilled: list[int] = []
        for i, stop in enumerate(trip):
            if x not in stop:
                out.append(stop)
                continue
            rest = [y for y in stop if y != x]
            if not rest:
                continue
            if stop[0] != x:
                out.append(rest)
                continue
            new = self.best_anchor([*out, rest, *trip[i + 1 :]], len(out), rest)
            if new is None:
                spilled.extend(rest)
            else:
                out.append(new)
        return out, spilled


class _Search:
    """The destroy-and-repair loop of :func:`cluster_plan`."""

    def __init__(self, ctx: _Context, rng: random.Random, deadline: float) -> None:
        self.ctx, self.rng, self.deadline = ctx, rng, deadline
        self.geo = _Trips(ctx)
        self.scheduler = _Scheduler(ctx)
        self.best_steps: tuple[Step, ...] | None = None
        self.best_cost = INF
        self.iterations = 0
        self.best_at = 0  # the iteration that found the best schedule

    def evaluate(self, trips: list[Trip]) -> float:
        """The schedule's cost (``inf`` when it has none within the horizon); the best kept."""
        got = self.scheduler.schedule(trips)
        if got is None:
            return INF
        steps, cost = got
        if cost < self.best_cost - 1e-9:
            self.best_steps, self.best_cost = steps, cost
            self.best_at = self.iterations
        return cost

    def run(self, max_iterations: int | None) -> None:
        """Both starts, then destroy and repair until the time, the iterations or the deadline."""
        geo, rng = self.geo, self.rng
        direct: list[Trip] = [[[x]] for x in self.ctx.loose]
        starts = [direct, self.repair([], list(self.ctx.loose), noise=0.0, heaviest=True)]
        current, cost = min(((t, self.evaluate(t)) for t in starts), key=lambda tc: tc[1])
        t0 = time.perf_counter()
        span = max(1e-3, self.deadline - t0)
        while max_iterations is None or self.iterations < max_iterations:
            now = time.perf_counter()
            if now >= self.deadline:
                return
            check()
            self.iterations += 1
            kept, removed = self.destroy(current)
            trial = self.repair(kept, removed, noise=rng.choice((0.0, 0.05, 0.15)), heaviest=rng.random() < 0.5)
            value = self.evaluate(trial)
            threshold = 0.02 * max(0.0, 1.0 - (now - t0) / span)
            if value < cost * (1.0 + threshold) - 1e-9:
                current, cost = trial, value
            if rng.random() < 0.02 and self.best_cost < cost:
                current, cost = self._best_trips(geo), self.best_cost

    def _best_trips(self, geo: _Trips) -> list[Trip]:
        """The best schedule's trips, read back from its steps (a restart from the best)."""
        trips: dict[int, Trip] = {}
        first_of: dict[int, int] = {}
        for step in self.best_steps or ():
            for op in step:
                anchor_sites = [op.anchor, *(x for x in op.sources if x != op.anchor)]
                t = first_of.pop(op.anchor, None)
                if t is None:
                    t = len(trips)
                    trips[t] = []
                trips[t].append([x for x in anchor_sites if x in self.ctx.mass])
                if op.dest in self.ctx.mass:
                    first_of[op.dest] = t
        return [[stop for stop in trip if stop] for trip in trips.values() if any(trip)]

    def destroy(self, trips: list[Trip]) -> tuple[list[Trip], list[int]]:
        """A few objects out of their trips: at random, a site and its neighbours, or whole nearby trips."""
        rng, d, geo = self.rng, self.ctx.inst.dist, self.geo
        loose = self.ctx.loose
        k = rng.randint(2, max(2, min(len(loose), 3 + len(loose) // 4)))
        kind = rng.random()
        if kind < 0.3:
            chosen = set(rng.sample(loose, min(k, len(loose))))
        elif kind < 0.7:
            x = rng.choice(loose)
            chosen = set(sorted(loose, key=lambda y: d[x][y])[:k])
        else:
            x = rng.choice(loose)
            near = sorted(range(len(trips)), key=lambda t: min(d[x][s[0]] for s in trips[t]))
            chosen = {y for t in near[: rng.randint(1, 3)] for stop in trips[t] for y in stop}
        kept: list[Trip] = []
        removed = set(chosen)
        for trip in trips:
            t = trip
            for x in trip_sites(trip):
                if x in chosen and x in trip_sites(t):
                    t, spilled = geo.remove(t, x)
                    removed.update(spilled)
            if t:
                kept.append(t)
        return kept, sorted(removed)

    def repair(self, trips: list[Trip], removed: list[int], *, noise: float, heaviest: bool) -> list[Trip]:
        """Insert every removed site where it adds least to the trips' price (each may open a trip)."""
        geo, rng, mass, d = self.geo, self.rng, self.ctx.mass, self.ctx.inst.dist
        out = [list(t) for t in trips]
        prices = [geo.price(t) for t in out]
        order = list(removed)
        rng.shuffle(order)
        if heaviest:
            order.sort(key=lambda x: -mass[x])
        for x in order:
            best_t, best_trip, best_delta = -1, [[x]], geo.price([[x]])
            best_delta *= 1.0 + noise * rng.random()
            near = sorted(range(len(out)), key=lambda t: min(d[x][stop[0]] for stop in out[t]))[:NEAREST_TRIPS]
            for t in near:
                trip = out[t]
                if geo.mass(trip) + mass[x] > max(self.ctx.cap1, self.ctx.cap2):
                    continue
                for cand in geo.insertions(trip, x):
                    delta = (geo.price(cand) - prices[t]) * (1.0 + noise * rng.random())
                    if delta < best_delta:
                        best_t, best_trip, best_delta = t, cand, delta
            if best_t < 0:
                out.append(best_trip)
                prices.append(geo.price(best_trip))
            else:
                out[best_t] = best_trip
                prices[best_t] = geo.price(best_trip)
        return out


def trip_sites(trip: Trip) -> list[int]:
    """Every site of a trip, stop by stop."""
    return [x for stop in trip for x in stop]


class _Scheduler:
    """Trips as steps over the robots (the module docstring's Schedule), and their exact cost."""

    def __init__(self, ctx: _Context) -> None:
        self.ctx, self.inst, self.geo = ctx, ctx.inst, _Trips(ctx)
        self.max = ctx.inst.combine is Combine.MAX
        self.pair_of = {r: p for p in ctx.pairs for r in p}

    def _tows(self, trips: Sequence[Trip]) -> list[list[tuple[bool, tuple[int, ...], int, int, int]]] | None:
        """Per trip, its tows: (pair?, sources, anchor, destination, mass so far)."""
        out = []
        for trip in trips:
            dest = self.geo.dest(trip)
            if dest is None or not self.geo.feasible(trip):
                return None
            pair = not self.geo.is_solo(trip)
            tows, mass = [], 0
            for i, stop in enumerate(trip):
                mass += sum(self.ctx.mass[x] for x in stop)
                to = trip[i + 1][0] if i + 1 < len(trip) else dest
                tows.append((pair, tuple(sorted(stop)), stop[0], to, mass))
            out.append(tows)
        return out

    def schedule(self, trips: Sequence[Trip]) -> tuple[tuple[Step, ...], float] | None:
        """The steps of the trips and their cost, or ``None`` beyond the horizon or with a tow no unit takes."""
        tows = self._tows(trips)
        if tows is None:
            return None
        inst, costs = self.inst, self.inst.costs
        d = inst.dist
        s0 = initial_state(inst)
        pos, partner = list(s0.robot_pos), list(s0.partner)
        cap = inst.solo_capacity_units
        nxt = [0] * len(tows)
        steps: list[Step] = []
        total = 0.0
        left = sum(len(t) for t in tows)
        while left:
            if len(steps) >= inst.horizon:
                return None
            free = set(range(inst.n_robots))
            ready = [t for t in range(len(tows)) if nxt[t] < len(tows[t])]
            ops: list[Operation] = []
            taken: list[int] = []
            while ready:
                choice = None
                for t in ready:
                    pair, src, a, to, m = tows[t][nxt[t]]
                    unit = self._cheapest_unit(pair, a, m, free, pos, cap)
                    if unit is None:
                        continue
                    leg = unit[1] + (inst.perimeter(src) if pair else 0.0) + d[a][to]
                    key = leg if self.max else -leg
                    if choice is None or key > choice[0]:
                        choice = (key, t, unit[0])
                if choice is None:
                    break
                _, t, robots = choice
                pair, src, a, to, m = tows[t][nxt[t]]
                ops.append(Operation(robots, src, a, to))
                taken.append(t)
                free.difference_update(robots)
                ready.remove(t)
            if not ops:
                return None
            for t in taken:
                nxt[t] += 1
            left -= len(taken)
            # the exact path lengths (SPEC Section 3), from the state before the step
            step_lengths = []
            for op in ops:
                solo = len(op.robots) == 1
                g = 0.0 if solo else inst.perimeter(op.sources)
                for r in op.robots:
                    if solo:
                        over = costs.hook + (costs.split if partner[r] != r else 0.0)
                    else:
                        over = costs.dock if partner[r] == r else 0.0  # fixed pairs: docked together, or both solo
                    step_lengths.append(d[pos[r]][op.anchor] + g + d[op.anchor][op.dest] + over)
            total += max(step_lengths) if self.max else sum(step_lengths)
            for op in ops:
                if len(op.robots) == 1:
                    r = op.robots[0]
                    p = partner[r]
                    partner[p], partner[r] = p, r
                else:
                    r, q = op.robots
                    partner[r], partner[q] = q, r
                for r in op.robots:
                    pos[r] = op.dest
            steps.append(tuple(sorted(ops)))
        return tuple(steps), total

    def _cheapest_unit(
        self,
        pair: bool,
        a: int,
        mass: int,
        free: set[int],
        pos: list[int],
        cap: tuple[int, ...],
    ) -> tuple[tuple[int, ...], float] | None:
        """The free unit that reaches anchor ``a`` first (a fixed pair, or a solo robot within capacity), and its path to it."""
        d = self.inst.dist
        best: tuple[tuple[int, ...], float] | None = None
        if pair:
            for r, q in self.ctx.pairs:
                if r in free and q in free:
                    path = max(d[pos[r]][a], d[pos[q]][a]) if self.max else d[pos[r]][a] + d[pos[q]][a]
                    if best is None or path < best[1]:
                        best = ((r, q), path)
            return best
        for r in free:
            if cap[r] >= mass:
                path = d[pos[r]][a]
                if best is None or path < best[1]:
                    best = ((r,), path)
        return best
