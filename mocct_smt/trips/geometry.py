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

Feeders
    A trip may also have *feeders*: light objects that solo robots tow onto
    the first stop's anchor (the hub), several in one step if robots are
    free, before the first leg takes them on with the hub's own. Under
    ``max`` two robots feeding a hub at once and then docking to tow it is
    the shape of many optimal plans (a chain would take a step per feeder).
"""

from __future__ import annotations

import math
from typing import Any, NamedTuple

from ..deadline import current
from ..model import Combine
from .context import TripContext

__all__ = ["Stop", "Trip", "TripGeometry", "trip_sites"]

INF = math.inf
#: A stop: its sites, the anchor first.
Stop = tuple[int, ...]


class Trip(NamedTuple):
    """A trip: its stops in order, whether one pair tows every leg, and its feeders (module docstring).

    Attributes
    ----------
    stops
        The stops, each its sites with the anchor first.
    paired
        Whether a pair tows every leg of the stops, even those a solo robot could.
    feeders
        Light objects' sites, ascending, each towed solo onto the first stop's
        anchor (the *hub*) before the first leg (several at once, in one step).
    """

    stops: tuple[Stop, ...]
    paired: bool = False
    feeders: tuple[int, ...] = ()


#: A light object may feed a hub this many times the pairs' reach away (at most).
FEED_RADIUS = 2.0
#: Entries a cache of the geometry holds before it starts over.
CACHE_SIZE = 200_000


def _remember(cache: dict[Any, Any], key: Any, value: Any) -> None:
    """``cache[key] = value``, the cache emptied first when full."""
    if len(cache) >= CACHE_SIZE:
        cache.clear()
    cache[key] = value


def trip_sites(trip: Trip) -> list[int]:
    """Every site of a trip, stop by stop, then its feeders."""
    return [*(x for stop in trip.stops for x in stop), *trip.feeders]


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
        self._dest: dict[tuple[tuple[Stop, ...], tuple[int, ...]], int | None] = {}
        self._solo: dict[Trip, tuple[bool, ...]] = {}
        self._price: dict[Trip, float] = {}

    def new(self, stops: tuple[Stop, ...], like: Trip | None = None, feeders: tuple[int, ...] | None = None) -> Trip:
        """A trip of ``stops`` (and ``like``'s feeders, or ``feeders``), paired as ``like`` where that matters.

        The flag is kept only where it matters (:meth:`mixed`); by default a
        trip is paired under ``combine: max``.
        """
        feed = (like.feeders if like is not None else ()) if feeders is None else feeders
        if not self.mixed(Trip(stops, False, feed)):
            return Trip(stops, False, feed)
        keep = like is not None and self.mixed(like)
        return Trip(stops, like.paired if keep and like is not None else self.paired_default, feed)

    def mass(self, trip: Trip) -> int:
        """The trip's whole mass."""
        m = self.ctx.mass
        return sum(m[x] for stop in trip.stops for x in stop) + sum(m[x] for x in trip.feeders)

    def solo_tows(self, trip: Trip) -> tuple[bool, ...]:
        """Per leg of the stops, whether a solo robot tows it (module docstring)."""
        got = self._solo.get(trip)
        if got is None:
            got = self._solo_tows(trip)
            _remember(self._solo, trip, got)
        return got

    def _solo_tows(self, trip: Trip) -> tuple[bool, ...]:
        ctx, out = self.ctx, []
        so_far = sum(ctx.mass[x] for x in trip.feeders)
        for stop in trip.stops:
            so_far += sum(ctx.mass[x] for x in stop)
            out.append(ctx.solo and len(stop) == 1 and so_far <= ctx.cap1)
        if trip.paired and ctx.pairs:
            return (False,) * len(out)
        return tuple(out)

    def mixed(self, trip: Trip) -> bool:
        """Whether the trip has legs a solo robot could tow and legs only a pair can (its flag then matters)."""
        kinds = set(self.solo_tows(Trip(trip.stops, False, trip.feeders)))
        return len(kinds) == 2

    def dest(self, trip: Trip) -> int | None:
        """The goal site allowed to every site of the trip, nearest to its last anchor (``None``: none)."""
        key = (trip.stops, trip.feeders)
        got = self._dest.get(key, -1)
        if got != -1:
            return got
        goals = self.ctx.goals
        sites = trip_sites(trip)
        common = frozenset.intersection(*(goals[x] for x in sites)) if trip.stops else frozenset()
        last = trip.stops[-1][0] if trip.stops else -1
        out = min(common, key=lambda g: (self.d[last][g], g)) if common else None
        _remember(self._dest, key, out)
        return out

    def feasible(self, trip: Trip) -> bool:
        """Some unit tows every leg: solo within C1, or a pair within C2 and reach (and skimming allowed)."""
        ctx = self.ctx
        if not trip.stops or self.dest(trip) is None:
            return False
        if trip.feeders and not (ctx.solo and all(ctx.mass[f] <= ctx.cap1 for f in trip.feeders)):
            return False
        so_far = sum(ctx.mass[x] for x in trip.feeders)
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
        hub = stops[0][0]
        total = sum(d[g][f] + d[f][hub] for f in trip.feeders)
        before = min(2, len(trip.feeders))  # robots already at the hub
        for i, stop in enumerate(stops):
            w = 1 if solo[i] else 2
            a = stop[0]
            nxt = stops[i + 1][0] if i + 1 < len(stops) else g
            total += d[g][a] * max(0, w - before) + w * (self.inst.perimeter(stop) + d[a][nxt])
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
            value = self.price(Trip((*stops[:i], cand, *stops[i + 1 :]), trip.paired, trip.feeders))
            if value < best_price:
                best, best_price = cand, value
        return best

    def insertions(self, trip: Trip, x: int) -> list[Trip]:
        """Every trip made by adding site ``x`` to ``trip``: into a stop (re-anchored), as a new stop, or as a feeder.

        Each of a trip's ``n + 1`` places is a trip of ``n`` stops to build
        and price: it asks the active deadline at each one.
        """
        out: list[Trip] = []
        ctx, d, reach, stops = self.ctx, self.d, self.ctx.reach, trip.stops
        guard = current()
        if ctx.skim:
            for i, stop in enumerate(stops):
                if d[stop[0]][x] > 2 * reach:
                    continue
                guard.check()
                new = self.best_anchor(trip, i, (*stop, x))
                if new is not None:
                    out.append(self.new((*stops[:i], new, *stops[i + 1 :]), trip))
        for i in range(len(stops) + 1):
            guard.check()
            out.append(self.new((*stops[:i], (x,), *stops[i:]), trip))
        if stops and ctx.solo and ctx.mass[x] <= ctx.cap1 and d[stops[0][0]][x] <= FEED_RADIUS * max(reach, 1.0):
            out.append(self.new(stops, trip, tuple(sorted((*trip.feeders, x)))))
        return out

    def remove(self, trip: Trip, x: int) -> tuple[Trip, list[int]]:
        """``trip`` without site ``x``, and the sites that had to leave with it.

        Those are a stop's other sites when none of them is within reach of
        all the rest (no anchor), and the feeders when no stop is left.
        """
        if x in trip.feeders:
            return self.new(trip.stops, trip, tuple(f for f in trip.feeders if f != x)), []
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
            new = self.best_anchor(Trip((*out, rest, *stops[i + 1 :]), trip.paired, trip.feeders), len(out), rest)
            if new is None:
                spilled.extend(rest)
            else:
                out.append(new)
        if not out:
            return Trip(()), [*spilled, *trip.feeders]
        return self.new(tuple(out), trip), spilled
