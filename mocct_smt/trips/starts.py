"""Where a search over trips starts: the direct trips, PyVRP's routes of a mixed fleet, and plans read back as trips.

PyVRP's routes (:func:`fleet_trips`)
    A routing problem whose depots are the goal sites every loose object may
    end at and whose clients are the loose objects (demand: their mass in
    exact units), with two vehicle types per depot and as many vehicles of
    each as clients: a *solo* vehicle of capacity C1 and unit distance cost
    1, and a *pair* vehicle of capacity C2 and cost 2 (a pair's two robots
    both drive). Objects heavier than C1 thus ride only with pairs, and the
    light ones with whichever makes the routes shorter. A solo route becomes
    a chain of solo tows; a pair route becomes a trip whose stops are then
    merged into skims wherever the pair's reach allows and the price falls
    (:func:`compact`). PyVRP knows neither skims nor the step structure; the
    search that starts here does.

Read-back (:func:`trips_of_steps`)
    Any plan (``ons``'s, a caller's, the search's own best) read as trips:
    each operation extends the trip whose bundle it moves, or opens one, and
    its loose sources become a stop (its anchor first). Plans whose
    operations merge the bundles of two trips have no reading as chains and
    give ``None``; a reading is only a start, and the search schedules it anew.
"""

from __future__ import annotations

import warnings
from collections.abc import Sequence

from ..deadline import Deadline, current
from ..routing.solver import affordable, distance_scale, solve_model
from ..steps import Operation, Step
from .context import TripContext
from .geometry import Stop, Trip, TripGeometry, trip_sites

__all__ = ["FLEET_SCALE", "compact", "direct_trips", "fleet_trips", "trips_of_steps"]

#: A mass no unit tows (for sites that hold no loose object).
INF_MASS = 1 << 62
#: Distances are handed to PyVRP times this factor (at most), rounded.
FLEET_SCALE = 10.0


def direct_trips(ctx: TripContext) -> list[Trip]:
    """One trip per loose site (the direct plan, as trips)."""
    geo = TripGeometry(ctx)
    return [geo.new(((x,),)) for x in ctx.loose]


def compact(geo: TripGeometry, trip: Trip) -> Trip:
    """``trip`` with each stop merged into the one before wherever that stays feasible and lowers the price."""
    if not geo.ctx.skim:
        return trip
    guard = current()
    i = 0
    while i + 1 < len(trip.stops):
        guard.check()  # each merge prices the trip anew: a route of n stops is n² (seconds at 1 000)
        stops = trip.stops
        merged = geo.best_anchor(trip, i, (*stops[i], *stops[i + 1]))
        if merged is not None:
            cand = geo.new((*stops[:i], merged, *stops[i + 2 :]), trip)
            if geo.price(cand) < geo.price(trip):
                trip = cand
                continue
        i += 1
    return trip


def fleet_trips(ctx: TripContext, deadline: Deadline, seed: int = 0) -> list[Trip] | None:
    """PyVRP's routes of the mixed fleet (module docstring) as trips, or ``None`` (no common goal, no solution).

    Parameters
    ----------
    ctx
        The context.
    deadline
        When PyVRP must stop (:func:`~mocct_smt.routing.solver.pyvrp_stop`; it stops earlier once it stops improving).
    seed
        PyVRP's seed.

    Returns
    -------
    list of Trip or None
        ``None`` also where PyVRP's set-up would outlast ``deadline``
        (:func:`~mocct_smt.routing.solver.affordable`).

    Raises
    ------
    DeadlineReached
        The active deadline stops the routes' reading into trips.
    """
    depots = sorted(frozenset.intersection(*(ctx.goals[x] for x in ctx.loose)))
    left = deadline.remaining()
    if not depots or (left is not None and left <= 0) or not affordable(deadline, len(ctx.loose)):
        return None
    inst = ctx.inst
    sites = [*depots, *ctx.loose]
    scale = distance_scale(inst, sites)
    if scale is None:
        return None
    # a tenth of a unit is precision enough for a start; PyVRP's capacity penalties
    # lag behind distances scaled by a thousand (its routes then stay overloaded)
    scale = min(scale, FLEET_SCALE)
    from pyvrp import Model

    model = Model()
    xy = inst.coords
    locs = {s: model.add_location(x=xy[s][0] if xy else 0.0, y=xy[s][1] if xy else 0.0) for s in sites}
    n = len(ctx.loose)
    kinds: list[bool] = []  # per vehicle type: a pair?
    for g in depots:
        depot = model.add_depot(locs[g])
        for pair, cap, cost in ((False, ctx.cap1, 1), (True, ctx.cap2, 2)):
            if cap >= min(ctx.mass.values()):
                model.add_vehicle_type(n, capacity=cap, start_depot=depot, end_depot=depot, unit_distance_cost=cost)
                kinds.append(pair)
    if not kinds:
        return None
    for x in ctx.loose:
        model.add_client(locs[x], delivery=ctx.mass[x])
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        try:
            result = solve_model(model, inst, locs, scale, deadline, n, seed)
        except KeyboardInterrupt:
            return None
    if not result.is_feasible():
        return None
    return _routes_as_trips(ctx, result.best.routes(), kinds)


def _routes_as_trips(ctx: TripContext, routes: Sequence[object], kinds: list[bool]) -> list[Trip]:
    """PyVRP's routes as trips: a solo route a chain, a pair route compacted into skims."""
    from pyvrp import ActivityType

    geo = TripGeometry(ctx)
    trips: list[Trip] = []
    guard = current()
    for route in routes:
        guard.check()
        stops: list[list[int]] = [[]]
        for act in route.schedule():  # type: ignore[attr-defined]
            if act.type == ActivityType.CLIENT:
                stops[-1].append(ctx.loose[act.idx])
            elif stops[-1]:
                stops.append([])
        pair = kinds[route.vehicle_type()]  # type: ignore[attr-defined]
        for visits in stops:
            if visits:
                trip = geo.new(tuple((x,) for x in visits))
                trips.append(compact(geo, trip) if pair else trip)
    return trips


def trips_of_steps(ctx: TripContext, steps: Sequence[Step]) -> list[Trip] | None:
    """A plan read as trips (module docstring), or ``None`` where it has no such reading.

    A solo tow of one light object onto a loose site whose own object has
    not moved yet, before anything else arrives there, is a feeder of the
    trip that later starts from that site.

    Parameters
    ----------
    ctx
        The context.
    steps
        A valid plan of the instance.

    Returns
    -------
    list of Trip or None
        Trips holding every loose site once, each feasible.
    """
    reading = _Reading(ctx)
    for step in steps:
        if not reading.step(step):
            return None
    return reading.trips()


class _Reading:
    """A plan read as trips, step by step (:func:`trips_of_steps`)."""

    def __init__(self, ctx: TripContext) -> None:
        self.ctx, self.geo = ctx, TripGeometry(ctx)
        self.fresh = set(ctx.loose)  # loose sites whose own object has not moved yet
        self.carried: dict[int, int] = {}  # site -> the trip whose bundle waits there
        self.feeding: dict[int, list[int]] = {}  # site -> the feeders towed onto it so far
        self.stops: list[list[Stop]] = []
        self.feeders: list[tuple[int, ...]] = []
        self.robots: list[list[int]] = []  # per trip, the robots of each of its legs

    def _feeds(self, op: Operation, owners: set[int]) -> bool:
        """Whether ``op`` is a feeder's tow (module docstring of :func:`trips_of_steps`)."""
        (x,) = op.sources if len(op.sources) == 1 else (None,)
        return (
            not owners and len(op.robots) == 1 and x in self.fresh and op.dest in self.fresh
            and op.dest not in self.carried and self.ctx.mass.get(x, INF_MASS) <= self.ctx.cap1
        )

    def step(self, step: Step) -> bool:
        """Read one step; ``False`` where it has no reading as trips."""
        arrivals: list[tuple[int, int]] = []
        for op in step:
            owners = {self.carried.pop(x) for x in op.sources if x in self.carried}
            if len(owners) > 1:
                return False
            if self._feeds(op, owners):
                self.fresh.discard(op.sources[0])
                self.feeding.setdefault(op.dest, []).append(op.sources[0])
                continue
            stop = list(dict.fromkeys(x for x in (op.anchor, *op.sources) if x in self.fresh and x in op.sources))
            self.fresh.difference_update(stop)
            t = owners.pop() if owners else self._open(stop)
            if stop:
                self.stops[t].append((stop[0], *sorted(stop[1:])))
                self.robots[t].append(len(op.robots))
            arrivals.append((op.dest, t))
        for dest, t in arrivals:
            if dest in self.ctx.mass:
                if self.carried.get(dest, t) != t or dest in self.feeding:
                    return False
                self.carried[dest] = t
        return True

    def _open(self, stop: list[int]) -> int:
        """A new trip whose first stop is ``stop``, with the feeders towed onto its sites (they feed its hub)."""
        fed = [f for x in stop for f in self.feeding.pop(x, [])]
        self.stops.append([])
        self.feeders.append(tuple(sorted(fed)))
        self.robots.append([])
        return len(self.stops) - 1

    def trips(self) -> list[Trip] | None:
        """The trips read, re-anchored where needed, if they hold every loose site once and are feasible.

        A trip is paired where a pair towed a leg a solo robot could have.
        """
        geo, out = self.geo, []
        if self.feeding:
            return None  # feeders left on a site no trip took on
        guard = current()
        for raw, feeders, robots in zip(self.stops, self.feeders, self.robots, strict=True):
            if not raw:
                continue
            trip = geo.new(tuple(raw), feeders=feeders)
            for i, stop in enumerate(trip.stops):
                guard.check()  # each stop re-anchored prices its trip: a trip of n stops is n²
                fixed = geo.best_anchor(trip, i, stop)
                if fixed is None:
                    return None
                trip = geo.new((*trip.stops[:i], fixed, *trip.stops[i + 1 :]), trip)
            if geo.mixed(trip):
                could = geo.solo_tows(trip._replace(paired=False))
                trip = trip._replace(paired=any(c and k == 2 for c, k in zip(could, robots, strict=True)))
            if not geo.feasible(trip):
                return None
            out.append(trip)
        seen = sorted(x for trip in out for x in trip_sites(trip))
        if self.fresh or seen != list(self.ctx.loose):
            return None
        return out
