"""Trips as MOCCT steps over the robots, and the plan's exact cost.

Step by step, each trip whose next tow is due offers it (a trip's feeders
first, several in a step if robots are free; then its legs, in successive
steps, one per step). The trips under way go first (their units
stand where the next leg starts; a bundle left waiting while its unit serves
another trip costs the way back). Then, among the offers, the one whose
cheapest free unit makes the longest leg goes first under ``combine: max``
(long tows share a step, which costs its longest path), the shortest first
under ``sum``; each goes to its cheapest free unit, until no free unit can
take an offer. A solo tow goes to the free robot nearest its anchor whose capacity
holds the bundle (a docked robot splits from its partner); a pair tow to the
free pair that reaches the anchor first: two robots docked to each other or
two solo robots that dock, so pairs form and re-form as the trips need them.

Every step is valid by construction: sources are distinct loose sites, each
in one trip; destinations are goal sites (never sources) or the trip's own
next anchor, towed only in a later step. Path lengths and step costs are the
step model's (:func:`~mocct_smt.steps.unit_lengths`,
:func:`~mocct_smt.steps.combine_lengths`); the final configuration is checked
against the goal, and the horizon is kept.

A step weighs every trip still under way against the free units, so a
schedule of ``n`` trips is ``n`` times its steps (999 one-site trips of one
robot: seconds); it asks the active deadline once per step
(:class:`~mocct_smt.errors.DeadlineReached`).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from ..deadline import current
from ..model import Combine
from ..steps import Operation, State, Step, combine_lengths, initial_state, unit_lengths
from .context import TripContext
from .geometry import Trip, TripGeometry, trip_sites

__all__ = ["Schedule", "Scheduler"]


@dataclass(frozen=True)
class Schedule:
    """A plan of trips as steps.

    Attributes
    ----------
    steps
        The plan.
    cost
        Its cost (the step model's, as the validator computes it).
    """

    steps: tuple[Step, ...]
    cost: float


@dataclass(frozen=True)
class _Tow:
    """One tow of a trip: whether a pair tows it, its sources, anchor, destination and the bundle's mass."""

    pair: bool
    sources: tuple[int, ...]
    anchor: int
    dest: int
    mass: int


class Scheduler:
    """Schedules trips over the robots (module docstring).

    Parameters
    ----------
    ctx
        The context.
    geometry
        The trips' geometry (a new one by default).
    """

    def __init__(self, ctx: TripContext, geometry: TripGeometry | None = None) -> None:
        self.ctx, self.inst = ctx, ctx.inst
        self.geo = geometry or TripGeometry(ctx)
        self.max = ctx.inst.combine is Combine.MAX
        m = ctx.inst.n_robots
        self.robot_pairs = [(r, q) for r in range(m) for q in range(r + 1, m)] if ctx.pairs else []
        self.cap = ctx.inst.solo_capacity_units
        self.site_objects: dict[int, list[int]] = {}
        for o, spec in enumerate(ctx.inst.objects):
            self.site_objects.setdefault(spec.site, []).append(o)

    def tows(self, trips: Sequence[Trip]) -> list[list[_Tow]] | None:
        """Per trip, its tows: the feeders' (solo, onto the hub) first, then the legs; ``None`` when a trip is infeasible."""
        out = []
        mass_of = self.ctx.mass
        for trip in trips:
            dest = self.geo.dest(trip)
            if dest is None or not self.geo.feasible(trip):
                return None
            solo = self.geo.solo_tows(trip)
            stops = trip.stops
            hub = stops[0][0]
            tows = [_Tow(False, (f,), f, hub, mass_of[f]) for f in trip.feeders]
            mass = sum(mass_of[f] for f in trip.feeders)
            for i, stop in enumerate(stops):
                mass += sum(mass_of[x] for x in stop)
                to = stops[i + 1][0] if i + 1 < len(stops) else dest
                tows.append(_Tow(not solo[i], tuple(sorted(stop)), stop[0], to, mass))
            out.append(tows)
        return out

    def schedule(self, trips: Sequence[Trip]) -> Schedule | None:
        """The steps of ``trips`` and their cost; ``None`` if a trip is infeasible, past the horizon, or the goal fails.

        Parameters
        ----------
        trips
            Trips that hold every loose site exactly once.

        Returns
        -------
        Schedule or None

        Raises
        ------
        DeadlineReached
            The active deadline stops it (asked once per step).
        """
        tows = self.tows(trips)
        if tows is None or not self._meets_goal(trips):
            return None
        run = _Run(self, tows, [len(t.feeders) for t in trips])
        guard = current()
        while run.left:
            guard.check()
            if len(run.steps) >= self.inst.horizon or not run.step():
                return None
        return Schedule(tuple(run.steps), run.total)

    def _meets_goal(self, trips: Sequence[Trip]) -> bool:
        """Whether the goal holds once every trip's objects are at its destination."""
        final = [o.site for o in self.inst.objects]
        for trip in trips:
            g = self.geo.dest(trip)
            for x in trip_sites(trip):
                for o in self.site_objects.get(x, ()):
                    final[o] = g if g is not None else final[o]
        return bool(self.inst.goal_test(tuple(final)))

    def cheapest_unit(
        self, tow: _Tow, free: set[int], pos: list[int], partner: list[int]
    ) -> tuple[tuple[int, ...], float] | None:
        """The free unit that reaches the tow's anchor first, and its way there (``max`` or sum over a pair)."""
        d, a = self.inst.dist, tow.anchor
        best: tuple[tuple[int, ...], float] | None = None
        if tow.pair:
            for r, q in self.robot_pairs:
                if r in free and q in free and (partner[r] == q or (partner[r] == r and partner[q] == q)):
                    way = max(d[pos[r]][a], d[pos[q]][a]) if self.max else d[pos[r]][a] + d[pos[q]][a]
                    if best is None or way < best[1]:
                        best = ((r, q), way)
            return best
        cap = self.cap
        for r in sorted(free):
            if cap[r] >= tow.mass and (best is None or d[pos[r]][a] < best[1]):
                best = ((r,), d[pos[r]][a])
        return best


class _Run:
    """One scheduling run: the robots' positions and partners, each trip's next tow, the steps so far."""

    def __init__(self, scheduler: Scheduler, tows: list[list[_Tow]], feeders: list[int]) -> None:
        self.s, self.tows, self.feeders = scheduler, tows, feeders
        s0 = initial_state(scheduler.inst)
        self.pos, self.partner = list(s0.robot_pos), list(s0.partner)
        self.next = [0] * len(tows)
        self.left = sum(len(t) for t in tows)
        self.steps: list[Step] = []
        self.total = 0.0

    def step(self) -> bool:
        """Schedule one step; ``False`` when no tow could go (never with a feasible trip and a free unit)."""
        inst = self.s.inst
        free = set(range(inst.n_robots))
        ready = [t for t in range(len(self.tows)) if self.next[t] < len(self.tows[t])]
        ops: list[Operation] = []
        while ready and free:  # no free unit: no offer (one robot and 999 trips: half the offers asked in vain)
            choice = self._choose(ready, free)
            if choice is None:
                break
            t, units = choice
            for robots in units:
                tow = self.tows[t][self.next[t]]
                ops.append(Operation(robots, tow.sources, tow.anchor, tow.dest))
                free.difference_update(robots)
                self.next[t] += 1
                self.left -= 1
            if self.next[t] >= self.feeders[t]:
                ready.remove(t)  # a leg, or the last feeder: the trip's next tow waits for the next step
        if not ops:
            return False
        state = State((), tuple(self.pos), tuple(self.partner))
        lengths = [x for op in ops for x in unit_lengths(inst, state, op)]
        self.total += combine_lengths(inst, lengths)
        self._move(ops)
        self.steps.append(tuple(sorted(ops)))
        return True

    def _offer(self, t: int, free: set[int]) -> tuple[float, list[tuple[int, ...]]] | None:
        """Trip ``t``'s offer: its next leg, or its feeders left (all together, or one at a time where they outnumber
        the robots), each with its unit, and the longest leg among them."""
        s, d = self.s, self.s.inst.dist
        first, last = self.next[t], (self.feeders[t] if self.next[t] < self.feeders[t] else self.next[t] + 1)
        units: list[tuple[int, ...]] = []
        longest = 0.0
        left = set(free)
        for tow in self.tows[t][first:last]:
            unit = s.cheapest_unit(tow, left, self.pos, self.partner)
            if unit is None:
                break
            units.append(unit[0])
            left.difference_update(unit[0])
            longest = max(longest, unit[1] + s.inst.perimeter(tow.sources) + d[tow.anchor][tow.dest])
        if not units:
            return None
        if len(units) < last - first:
            if last - first <= self.s.inst.n_robots:
                return None  # the feeders go together, in a step with robots enough for them all
            units = units[:1]  # more feeders than robots: one at a time
        return longest, units

    def _choose(self, ready: list[int], free: set[int]) -> tuple[int, list[tuple[int, ...]]] | None:
        """The offer that goes next (module docstring) and its units."""
        s = self.s
        choice: tuple[tuple[bool, float], int, list[tuple[int, ...]]] | None = None
        for t in ready:
            offer = self._offer(t, free)
            if offer is None:
                continue
            leg, units = offer
            key = (self.next[t] > 0, leg if s.max else -leg)
            if choice is None or key > choice[0]:
                choice = (key, t, units)
        return None if choice is None else (choice[1], choice[2])

    def _move(self, ops: list[Operation]) -> None:
        """The robots' positions and partners after the step (as :func:`~mocct_smt.steps.apply_step`)."""
        pos, partner = self.pos, self.partner
        for op in ops:
            if len(op.robots) == 1:
                (r,) = op.robots
                p = partner[r]
                partner[p], partner[r] = p, r
            else:
                r, q = op.robots
                partner[r], partner[q] = q, r
            for r in op.robots:
                pos[r] = op.dest
