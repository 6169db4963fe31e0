"""The geometry of trips: which unit tows each leg, destinations, feasibility, a price, insertions and removals.

A *trip* is a sequence of *stops*; a stop is a tuple of loose sites, its
anchor first. As MOCCT steps a trip of ``k`` stops is ``k`` tows in
successive steps: tow ``i`` takes stop ``i``'s sites (holding, from the
second stop on, the bundle the tow before brought) to stop ``i + 1``'s
anchor, where they merge, and the last tow takes the bundle to the trip's
destination.

Which unit tows each leg
    A tow *can be solo* when its stop is one site and the bundle it moves
    (the mass of stops ``0..i``) fits a robot alone; every other tow is a
    *pair* tow: every site of the stop within the pairs' reach of its
    anchor, the bundle within C2. A trip that is not *paired* has its solo
    tows towed solo: it may start with solo robots gathering light objects
    onto a heavy one and end with a pair that skims them together (bundles
    merged on the way; under ``combine: sum`` the cheaper way, as only one
    robot drives the first legs). A *paired* trip has one pair tow every leg
    (under ``max`` often the cheaper way: the pair is where the next leg
    starts). The search flips the flag; new trips start paired under ``max``.
"""

from __future__ import annotations

import math
from typing import Any, NamedTuple

from ..model import Combine
from .context import TripContext

__all__ = ["Stop", "Trip", "TripGeometry", "trip_sites"]

INF = math.inf
#: A stop: its sites, the anchor first.
Stop = tuple[int, ...]


class Trip(NamedTuple):
    """A trip: its stops in order, and whether one pair tows every leg (module docstring).

    Attributes
    ----------
    stops
        The stops, each its sites with the anchor first.
    paired
        Whether a pair tows every leg, even those a solo robot could.
    """

    stops: tuple[Stop, ...]
    paired: bool = False


#: Entries a cache of the geometry holds before it starts over.
CACHE_SIZE = 200_000


def _remember(cache: dict[Any, Any], key: Any, value: Any) -> None:
    """``cache[key] = value``, the cache emptied first when full."""
    if len(cache) >= CACHE_SIZE:
        cache.clear()
    cache[key] = value


def trip_sites(trip: Trip) -> list[int]:
    """Every site of a trip, stop by stop."""
    return [x for stop in trip.stops for x in stop]


class TripGeometry:
    """Lengths, kinds and insertions of trips over one :class:`~.context.TripContext`.

    Parameters
    ----------
    ctx
        The context.
    """

    def __init__(self, ctx: TripContext) -> None:
        self.ctx, self.inst, self.d = ctx, ctx.inst, ctx.inst.dist
        self.paired_default = ctx.inst.combine is Combine.MAX and ctx.pairs
        self._dest: dict[tuple[Stop, ...], int | None] = {}
        self._solo: dict[Trip, tuple[bool, ...]] = {}
        self._price: dict[Trip, float] = {}

    def new(self, stops: tuple[Stop, ...], like: Trip | None = None) -> Trip:
        """A trip of ``stops``, paired as ``like`` was where both have solo and pair legs, else by default.

        The flag is kept only where it matters (:meth:`mixed`); by default a
        trip is paired under ``combine: max``.
        """
        if not self.mixed(Trip(stops)):
            return Trip(stops)
        keep = like is not None and self.mixed(like)
        return Trip(stops, like.paired if keep and like is not None else self.paired_default)

    def mass(self, trip: Trip) -> int:
        """The trip's whole mass."""
        m = self.ctx.mass
        return sum(m[x] for stop in trip.stops for x in stop)

    def solo_tows(self, trip: Trip) -> tuple[bool, ...]:
        """Per tow, whether a solo robot tows it (module docstring)."""
        got = self._solo.get(trip)
        if got is None:
            got = self._solo_tows(trip)
            _remember(self._solo, trip, got)
        return got

    def _solo_tows(self, trip: Trip) -> tuple[bool, ...]:
        ctx, out, so_far = self.ctx, [], 0
        for stop in trip.stops:
            so_far += sum(ctx.mass[x] for x in stop)
            out.append(ctx.solo and len(stop) == 1 and so_far <= ctx.cap1)
        if trip.paired and ctx.pairs:
            return (False,) * len(out)
        return tuple(out)

    def mixed(self, trip: Trip) -> bool:
        """Whether the trip has legs a solo robot could tow and legs only a pair can (its flag then matters)."""
        kinds = set(self.solo_tows(Trip(trip.stops)))
        return len(kinds) == 2

    def dest(self, trip: Trip) -> int | None:
        """The goal site allowed to every site of the trip, nearest to its last anchor (``None``: none)."""
        stops = trip.stops
        got = self._dest.get(stops, -1)
        if got != -1:
            return got
        goals = self.ctx.goals
        common = frozenset.intersection(*(goals[x] for stop in stops for x in stop)) if stops else frozenset()
        last = stops[-1][0] if stops else -1
        out = min(common, key=lambda g: (self.d[last][g], g)) if common else None
        _remember(self._dest, stops, out)
        return out

    def feasible(self, trip: Trip) -> bool:
        """Some unit tows every leg: solo within C1, or a pair within C2 and reach (and skimming allowed)."""
        ctx = self.ctx
        if not trip.stops or self.dest(trip) is None:
            return False
        so_far = 0
        for stop, solo in zip(trip.stops, self.solo_tows(trip), strict=True):
            so_far += sum(ctx.mass[x] for x in stop)
            if solo:
                continue
            if not ctx.pairs or so_far > ctx.cap2 or (len(stop) > 1 and not ctx.skim):
                return False
            a = stop[0]
            if any(self.d[a][x] > ctx.reach for x in stop):
                return False
        return True

    def price(self, trip: Trip) -> float:
        """The robots' distance the trip takes, from its destination and back (``inf`` if infeasible).

        Each leg counts once per robot of its tow; a pair tow after a solo one
        adds the second robot's way from the destination. The insertions
        minimise it; the schedule's cost is what the search keeps.
        """
        got = self._price.get(trip)
        if got is None:
            got = self._priced(trip)
            _remember(self._price, trip, got)
        return got

    def _priced(self, trip: Trip) -> float:
        if not trip.stops:
            return 0.0
        if not self.feasible(trip):
            return INF
        d, g, stops = self.d, self.dest(trip), trip.stops
        assert g is not None  # feasible
        solo = self.solo_tows(trip)
        total, before = 0.0, 0
        for i, stop in enumerate(stops):
            w = 1 if solo[i] else 2
            a = stop[0]
            nxt = stops[i + 1][0] if i + 1 < len(stops) else g
            approach = d[g][a] * (w if i == 0 else max(0, w - before))
            total += approach + w * (self.inst.perimeter(stop) + d[a][nxt])
            before = w
        return total

    def best_anchor(self, trip: Trip, i: int, stop: Stop) -> Stop | None:
        """``stop`` re-anchored (at a site within reach of all its others) to make stop ``i`` of ``trip`` cheapest."""
        if len(stop) == 1:
            return stop
        d, reach, stops = self.d, self.ctx.reach, trip.stops
        best: Stop | None = None
        best_price = INF
        for a in stop:
            if any(d[a][x] > reach for x in stop):
                continue
            cand = (a, *sorted(x for x in stop if x != a))
            value = self.price(Trip((*stops[:i], cand, *stops[i + 1 :]), trip.paired))
            if value < best_price:
                best, best_price = cand, value
        return best

    def insertions(self, trip: Trip, x: int) -> list[Trip]:
        """Every trip made by adding site ``x`` to ``trip``: into a stop (re-anchored), or as a new stop."""
        out: list[Trip] = []
        d, reach, stops = self.d, self.ctx.reach, trip.stops
        if self.ctx.skim:
            for i, stop in enumerate(stops):
                if d[stop[0]][x] > 2 * reach:
                    continue
                new = self.best_anchor(trip, i, (*stop, x))
                if new is not None:
                    out.append(self.new((*stops[:i], new, *stops[i + 1 :]), trip))
        for i in range(len(stops) + 1):
            out.append(self.new((*stops[:i], (x,), *stops[i:]), trip))
        return out

    def remove(self, trip: Trip, x: int) -> tuple[Trip, list[int]]:
        """``trip`` without site ``x``, and the sites that had to leave with it (a stop left with no anchor in reach)."""
        out: list[Stop] = []
        spilled: list[int] = []
        stops = trip.stops
        for i, stop in enumerate(stops):
            if x not in stop:
                out.append(stop)
                continue
            rest = tuple(y for y in stop if y != x)
            if not rest:
                continue
            if stop[0] != x:
                out.append(rest)
                continue
            new = self.best_anchor(Trip((*out, rest, *stops[i + 1 :]), trip.paired), len(out), rest)
            if new is None:
                spilled.extend(rest)
            else:
                out.append(new)
        return self.new(tuple(out), trip), spilled
