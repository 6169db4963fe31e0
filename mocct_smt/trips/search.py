"""The pair-aware improvement search: destroy and repair over trips, each candidate scheduled and priced exactly.

Start
    The cheapest schedule of the starts it is given (:mod:`.starts`: the
    direct trips, PyVRP's routes of a mixed fleet, plans read back) and of a
    greedy insertion of every object (heaviest first) into the trip where it
    adds least to the price (:meth:`.TripGeometry.price`).

Destroy (one of, drawn by adaptive weights as in ALNS)
    ``random``: a few objects at random; ``related``: an object and its
    nearest neighbours; ``trips``: one to three whole trips near an object;
    ``worst``: the objects whose removal saves most of their trip's price;
    ``stop``: the sites of a few skim stops; ``flip``: no object, but one to
    three trips with solo and pair legs change whether one pair tows them
    all (:class:`~.geometry.Trip`). An object removed from a pair
    trip may come back in a solo trip and the reverse; a trip whose sites
    change changes the units of its tows (:mod:`.geometry`), and the schedule
    re-forms the pairs (:mod:`.schedule`).

Repair
    Each removed object, heaviest first or in random order, goes where it
    adds least to the price, with a little noise: into a stop (a skim,
    re-anchored), as a new stop of a trip (a merge on the way), or alone;
    among the trips with a stop nearest to it (:data:`NEAREST_TRIPS`).

Accept
    The repaired trips are scheduled; the schedule is kept as the current one
    when it costs less than the current one times ``1 + threshold``, a
    threshold that falls from :data:`THRESHOLD` to 0 over the run (so the
    search leaves local minima early on); every so often the search goes back
    to the best schedule. The best schedule never gets worse than the best
    start.

Stopping
    The :class:`~mocct_smt.deadline.Deadline` given (time, memory, Ctrl-C, a
    stop request), asked once per round; or ``max_iterations`` rounds. It is
    also asked inside every part whose work grows with the objects (each
    start's schedule, step by step; each insertion of the repair; the worst
    removal's pricing), so that a round of 1 000 objects, which takes
    seconds, stops at the limit too: the best schedule so far stands.
"""

from __future__ import annotations

import random
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

from ..deadline import Deadline, active, now
from ..deadline import current as current_deadline
from ..errors import DeadlineReached
from .context import TripContext
from .geometry import INF, Trip, TripGeometry, trip_sites
from .schedule import Schedule, Scheduler

__all__ = ["DESTROY", "NEAREST_TRIPS", "THRESHOLD", "SearchOutcome", "TripSearch"]

#: An object is offered to this many trips, those with a stop nearest to it.
NEAREST_TRIPS = 8
#: The acceptance threshold at the start of the run (a share of the current cost).
THRESHOLD = 0.03
#: Chance per round of going back to the best schedule.
RESTART = 0.02
#: The destroy operators, in the order of their weights.
DESTROY = ("random", "related", "trips", "worst", "stop", "flip")


@dataclass
class SearchOutcome:
    """What a search found.

    Attributes
    ----------
    best
        The cheapest schedule (``None``: no start had one).
    start_kind, start_cost
        Which start it came from, and that start's cost.
    starts
        The cost of every start that had a schedule, by kind.
    iterations
        Destroy-and-repair rounds.
    improvements
        Per destroy operator, the rounds that improved the best schedule.
    history
        ``[seconds, cost]`` at each improvement of the best (seconds by the deadlines' clock, from the run's start).
    stopped
        The deadline's reason, when it ended the search.
    """

    best: Schedule | None = None
    start_kind: str = "none"
    start_cost: float | None = None
    starts: dict[str, float] = field(default_factory=dict)
    iterations: int = 0
    improvements: dict[str, int] = field(default_factory=lambda: dict.fromkeys(DESTROY, 0))
    history: list[list[float]] = field(default_factory=list)
    stopped: str | None = None


class TripSearch:
    """The search of the module docstring over one :class:`~.context.TripContext`.

    Parameters
    ----------
    ctx
        The context.
    seed
        Seed of every random choice: the same seed and the same rounds give the same plan.
    """

    def __init__(self, ctx: TripContext, seed: int = 0) -> None:
        self.ctx, self.rng = ctx, random.Random(seed)
        self.geo = TripGeometry(ctx)
        self.scheduler = Scheduler(ctx, self.geo)
        self.out = SearchOutcome()
        self.best_trips: list[Trip] = []
        self.t0 = now()
        self.weights = dict.fromkeys(DESTROY, 1.0)
        self.near = _Nearest(ctx)

    # ------------------------------------------------------------ evaluation

    def evaluate(self, trips: Sequence[Trip]) -> float:
        """The schedule's cost (``inf`` when it has none); the best kept."""
        got = self.scheduler.schedule(trips)
        if got is None:
            return INF
        best = self.out.best
        if best is None or got.cost < best.cost - 1e-9:
            self.out.best = got
            self.best_trips = list(trips)
            self.out.history.append([round(now() - self.t0, 4), round(got.cost, 6)])
        return got.cost

    # ------------------------------------------------------------ the loop

    def run(
        self,
        starts: Sequence[tuple[str, Sequence[Trip]]],
        deadline: Deadline,
        max_iterations: int | None = None,
        lower_bound: float = 0.0,
    ) -> SearchOutcome:
        """Start from the cheapest of ``starts`` and the greedy insertion, then destroy and repair until stopped.

        Parameters
        ----------
        starts
            ``(kind, trips)`` pairs; each holds every loose site once.
        deadline
            Asked once per round and inside the starts' schedules and the rounds (made active here); its
            reason is ``SearchOutcome.stopped``.
        max_iterations
            Stop after this many rounds (default: only the deadline).
        lower_bound
            A proven lower bound: the search stops once its best plan meets it.

        Returns
        -------
        SearchOutcome
        """
        out = self.out
        with active(deadline) as dl:
            try:
                current, cost = self._start(starts)
                if out.best is None:
                    return out
                initial = dl.remaining()
                while max_iterations is None or out.iterations < max_iterations:
                    if out.best.cost <= lower_bound + 1e-9 * max(1.0, lower_bound):
                        break
                    why = dl.reason()
                    if why is not None:
                        out.stopped = why
                        break
                    current, cost = self.round(current, cost, self._progress(dl, initial, max_iterations))
            except DeadlineReached as exc:  # inside a start or a round: the best schedule so far stands
                out.stopped = str(exc) or "time limit"
            except KeyboardInterrupt:  # Ctrl-C in the main thread: the best schedule so far stands
                out.stopped = "interrupted"
        return out

    def _start(self, starts: Sequence[tuple[str, Sequence[Trip]]]) -> tuple[list[Trip], float]:
        """The cheapest of ``starts`` and the greedy insertion, as the current trips and cost.

        The starts with fewest trips are scheduled first (a schedule's work
        grows with its trips times its steps: 999 one-site trips take seconds,
        one route of 999 stops a tenth), and the insertion, the costliest to
        build, last: at a limit that comes among them the best so far stands.
        """
        out = self.out
        current: list[Trip] = []
        cost = INF
        ordered: list[tuple[str, Sequence[Trip] | None]] = [*sorted(starts, key=lambda s: len(s[1])), ("insertion", None)]
        for kind, given in ordered:
            trips = given if given is not None else self.repair([], list(self.ctx.loose), 0.0, "heaviest")
            value = self.evaluate(trips)
            if value < INF:
                out.starts[kind] = min(value, out.starts.get(kind, INF))
            if value < cost:
                current, cost, out.start_kind, out.start_cost = list(trips), value, kind, value
        return current, cost

    def _progress(self, deadline: Deadline, initial: float | None, max_iterations: int | None) -> float:
        """How far the run is, from 0 to 1 (by the time left, else by the rounds)."""
        left = deadline.remaining()
        if initial is not None and left is not None and initial > 0:
            return 1.0 - left / initial
        if max_iterations:
            return self.out.iterations / max_iterations
        return 0.5

    def round(self, current: list[Trip], cost: float, progress: float) -> tuple[list[Trip], float]:
        """One destroy-and-repair round from ``current``: the current trips and cost after it."""
        rng, out = self.rng, self.out
        out.iterations += 1
        kind = rng.choices(DESTROY, weights=[self.weights[k] for k in DESTROY])[0]
        before = out.best.cost if out.best is not None else INF
        kept, removed = self.destroy(kind, current)
        order = rng.choice(("heaviest", "random", "far"))
        trial = self.repair(kept, removed, rng.choice((0.0, 0.05, 0.15)), order)
        value = self.evaluate(trial)
        threshold = THRESHOLD * max(0.0, 1.0 - progress)
        if out.best is not None and out.best.cost < before - 1e-9:
            out.improvements[kind] += 1
            self.weights[kind] += 1.0
        else:
            self.weights[kind] = max(0.2, self.weights[kind] * 0.995)
        if value < cost * (1.0 + threshold) - 1e-9:
            current, cost = trial, value
        if rng.random() < RESTART and out.best is not None and out.best.cost < cost:
            current, cost = list(self.best_trips), out.best.cost
        return current, cost

    # ------------------------------------------------------------ destroy

    def destroy(self, kind: str, trips: list[Trip]) -> tuple[list[Trip], list[int]]:
        """The trips without the sites operator ``kind`` picks, and those sites (with any that had to leave too)."""
        if kind == "flip":
            return self._flip(trips), []
        pick: Callable[[list[Trip], int], set[int]] = getattr(self, f"_pick_{kind}")
        n = len(self.ctx.loose)
        k = self.rng.randint(min(2, n), max(min(2, n), min(n, 3 + n // 4)))
        chosen = pick(trips, k)
        kept: list[Trip] = []
        removed = set(chosen)
        guard = current_deadline()
        for trip in trips:
            guard.check()  # a removal re-anchors and prices its trip: a trip of 999 stops, a millisecond each
            t = trip
            for x in trip_sites(trip):
                if x in chosen and x in trip_sites(t):
                    t, spilled = self.geo.remove(t, x)
                    removed.update(spilled)
            if t.stops:
                kept.append(t)
        return kept, sorted(removed)

    def _flip(self, trips: list[Trip]) -> list[Trip]:
        """``trips`` with one to three of those whose flag matters flipped."""
        mixed = [t for t, trip in enumerate(trips) if self.geo.mixed(trip)]
        out = list(trips)
        for t in self.rng.sample(mixed, min(len(mixed), self.rng.randint(1, 3))):
            out[t] = out[t]._replace(paired=not out[t].paired)
        return out

    def _pick_random(self, trips: list[Trip], k: int) -> set[int]:
        return set(self.rng.sample(self.ctx.loose, k))

    def _pick_related(self, trips: list[Trip], k: int) -> set[int]:
        x = self.rng.choice(self.ctx.loose)
        return set(self.near[x][:k])

    def _pick_trips(self, trips: list[Trip], k: int) -> set[int]:
        d, x = self.ctx.inst.dist, self.rng.choice(self.ctx.loose)
        near = sorted(range(len(trips)), key=lambda t: min(d[x][s[0]] for s in trips[t].stops))
        return {y for t in near[: self.rng.randint(1, 3)] for y in trip_sites(trips[t])}

    def _pick_worst(self, trips: list[Trip], k: int) -> set[int]:
        geo, rng, guard = self.geo, self.rng, current_deadline()
        saving: list[tuple[float, int]] = []
        for trip in trips:
            price = geo.price(trip)
            for x in trip_sites(trip):
                guard.check()  # every site of a trip of n stops priced anew: n² per trip
                rest, spilled = geo.remove(trip, x)
                gain = price - geo.price(rest) - sum(geo.price(geo.new(((y,),))) for y in spilled)
                saving.append((gain * (1.0 + 0.3 * rng.random()), x))
        saving.sort(reverse=True)
        return {x for _, x in saving[:k]}

    def _pick_stop(self, trips: list[Trip], k: int) -> set[int]:
        stops = [stop for trip in trips for stop in trip.stops if len(stop) > 1]
        if not stops:
            return self._pick_related(trips, k)
        self.rng.shuffle(stops)
        chosen: set[int] = set()
        for stop in stops:
            if len(chosen) >= k:
                break
            chosen.update(stop)
        return chosen

    # ------------------------------------------------------------ repair

    def repair(self, trips: list[Trip], removed: list[int], noise: float, order: str) -> list[Trip]:
        """Insert every removed site where it adds least to the price (module docstring)."""
        ctx, d = self.ctx, self.ctx.inst.dist
        todo = list(removed)
        self.rng.shuffle(todo)
        if order == "heaviest":
            todo.sort(key=lambda x: -ctx.mass[x])
        elif order == "far":
            todo.sort(key=lambda x: -min(d[x][g] for g in ctx.goals[x]))
        return _Repair(self, trips, noise).run(todo)


class _Repair:
    """One repair: the trips so far with their prices, and where each removed site goes."""

    def __init__(self, search: TripSearch, trips: list[Trip], noise: float) -> None:
        self.geo, self.rng, self.ctx, self.near = search.geo, search.rng, search.ctx, search.near
        self.d = self.ctx.inst.dist
        self.out = list(trips)
        self.prices = [self.geo.price(t) for t in self.out]
        self.noise = noise

    def run(self, todo: list[int]) -> list[Trip]:
        """Place every site of ``todo`` in turn, alone, in a trip, or with its nearest unplaced neighbours."""
        left = set(todo)
        for x in todo:
            if x not in left:
                continue
            delta, t, trip = self.best_insertion(x)
            group = self.group(x, left, delta) if self.ctx.pairs else None
            if group is not None:
                trip, members = group
                left.difference_update(members)
                t = -1
            left.discard(x)
            if t < 0:
                self.out.append(trip)
                self.prices.append(self.geo.price(trip))
            else:
                self.out[t], self.prices[t] = trip, self.geo.price(trip)
        return self.out

    def _noisy(self, value: float) -> float:
        return value * (1.0 + self.noise * self.rng.random())

    def best_insertion(self, x: int) -> tuple[float, int, Trip]:
        """The cheapest place for ``x`` (noisy price increase): a trip index (``-1``: a new trip) and the trip."""
        geo, d, out = self.geo, self.d, self.out
        best_t, best_trip = -1, geo.new(((x,),))
        best_delta = self._noisy(geo.price(best_trip))
        near = sorted(range(len(out)), key=lambda t: min(d[x][stop[0]] for stop in out[t].stops))
        guard = current_deadline()
        for t in near[:NEAREST_TRIPS]:
            if geo.mass(out[t]) + self.ctx.mass[x] > self.ctx.max_unit:
                continue
            for cand in geo.insertions(out[t], x):
                guard.check()  # a trip of n stops has n + 1 insertions, each priced in n
                delta = self._noisy(geo.price(cand) - self.prices[t])
                if delta < best_delta:
                    best_t, best_trip, best_delta = t, cand, delta
        return best_delta, best_t, best_trip

    def group(self, x: int, left: set[int], delta: float) -> tuple[Trip, list[int]] | None:
        """A new trip of ``x`` and one or two of its nearest unplaced sites, if cheaper than placing each alone.

        Greedy insertion never opens a pair trip of light objects: the first
        one it joins doubles the trip's robots. A group is priced whole
        against the sum of its members' own cheapest insertions.
        """
        geo, ctx = self.geo, self.ctx
        others = [y for y in self.near[x][1:8] if y in left and self.d[x][y] <= 2 * ctx.reach][:3]
        if not others:
            return None
        best: tuple[float, Trip, list[int]] | None = None
        own = {y: self.best_insertion(y)[0] for y in others}
        for members in [[y] for y in others] + [[y, z] for i, y in enumerate(others) for z in others[i + 1 :]]:
            trip = geo.new(((x,),))
            for y in members:
                trip = min(geo.insertions(trip, y), key=geo.price)
            price = self._noisy(geo.price(trip))
            gain = delta + sum(own[y] for y in members) - price
            if gain > 1e-9 and (best is None or gain > best[0]):
                best = (gain, trip, members)
        return None if best is None else (best[1], best[2])


class _Nearest(dict[int, list[int]]):
    """Each loose site's loose sites, nearest first, sorted when first asked for.

    Sorted for every site up front, 1 000 objects took seconds before the
    search began (and before it asked the deadline); a round asks a few.
    """

    def __init__(self, ctx: TripContext) -> None:
        super().__init__()
        self.ctx = ctx

    def __missing__(self, x: int) -> list[int]:
        d = self.ctx.inst.dist[x]
        got = self[x] = sorted(self.ctx.loose, key=lambda y: (d[y], y))
        return got
