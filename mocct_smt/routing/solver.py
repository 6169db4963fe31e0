"""Routes from PyVRP, realised as a MOCCT plan.

Why PyVRP (pinned in ``pyproject.toml``): it is a well-kept, state-of-the-art
routing solver (hybrid genetic search, Wouda et al. 2024) that reaches the
best known costs of the CVRPLIB and TSPLIB instances this project meets in
a fraction of a second to a few seconds; a hand-written route search would be
far behind it. PyVRP only proposes routes: they are realised as MOCCT steps
(:mod:`.realise`) and every plan is replayed by the validator, so a route
that the MOCCT model does not allow can never reach a user.

The routing problem handed to PyVRP
    One depot, the view's depot. One client per customer, its demand the
    customer's mass in exact integer units. Robots at the depot form one
    vehicle type per capacity with as many vehicles as customers (a robot may
    serve several trips one after the other, so the number of trips is not
    bounded; :func:`~.realise.assign_trips` hands them out). A robot that
    starts elsewhere is one vehicle that starts at its own site, ends at the
    depot and may reload there (its trips in order). Distances are the
    instance's closed distances, scaled to integers when they are not.
"""

from __future__ import annotations

import warnings
from collections.abc import Sequence
from typing import Any

import numpy as np

from ..deadline import Deadline, current
from ..errors import PlanError
from ..model import Instance
from ..steps import Step
from ..validate import validate_steps
from .realise import assign_trips, routes_to_steps
from .view import RoutingView, routing_view

__all__ = [
    "DeadlineStop", "affordable", "direct_trips", "distance_scale", "patience", "pyvrp_stop", "pyvrp_trips", "route_plan",
    "setup_seconds", "solve_model",
]

#: Iterations without improvement after which PyVRP stops before its time (at least, and per customer).
PATIENCE_MIN = 2_000
PATIENCE_PER_CUSTOMER = 200
#: Largest integer PyVRP's sums may reach safely (its costs are 64-bit integers).
_INT_ROOM = 2**52
#: PyVRP's set-up before it first asks its stopping criterion, in seconds per (1 000 clients)²: its
#: neighbour lists and an exhaustive local search of a random solution, in C++, which no deadline
#: interrupts (0.5-1.3 s at 1 000 clients on an idle machine of 2 cores, 3 s on a loaded one; 0.04 s at 200).
SETUP_SECONDS_PER_MEGA = 2.0


def route_plan(
    inst: Instance, view: RoutingView | None = None, *, deadline: Deadline | None = None, seed: int = 0
) -> tuple[tuple[Step, ...], float] | None:
    """A valid plan of solo chains, and its validated cost, or ``None``.

    PyVRP's routes when it finds them before ``deadline``, else one trip per
    customer; either is replayed by the validator.

    Parameters
    ----------
    inst
        The instance.
    view
        Its route view (default: :func:`routing_view`).
    deadline
        When PyVRP must stop (:func:`pyvrp_stop`); default: one second,
        within the active deadline.
    seed
        PyVRP's seed.

    Returns
    -------
    tuple or None
        ``(steps, cost)``; ``None`` when the instance has no route view or
        no route plan fits its horizon.
    """
    view = view if view is not None else routing_view(inst)
    if view is None:
        return None
    candidates: list[list[list[list[int]]] | None] = []
    got = pyvrp_trips(inst, view, deadline if deadline is not None else current().within(1.0), seed)
    if got is not None:
        candidates.append(got)
    candidates.append(direct_trips(inst, view))
    best: tuple[tuple[Step, ...], float] | None = None
    for per_robot in candidates:
        if per_robot is None:
            continue
        steps = routes_to_steps(view, per_robot)
        try:
            cost = validate_steps(inst, steps).cost
        except PlanError:
            continue
        if best is None or cost < best[1]:
            best = (steps, cost)
    return best


def direct_trips(inst: Instance, view: RoutingView) -> list[list[list[int]]] | None:
    """One trip per customer, handed out to the robots (a plan that exists whenever the view does)."""
    return assign_trips(inst, view, [[c] for c in view.customers])


def setup_seconds(n: int) -> float:
    """The seconds PyVRP takes at ``n`` clients before it first asks its stopping criterion (an estimate, :data:`SETUP_SECONDS_PER_MEGA`)."""
    return SETUP_SECONDS_PER_MEGA * (n / 1000) ** 2


def affordable(deadline: Deadline, n: int) -> bool:
    """Whether PyVRP's set-up at ``n`` clients (:func:`setup_seconds`) fits the time ``deadline`` leaves.

    Where it does not, PyVRP would run past the deadline before it could be
    stopped (a tenth of a 10 s limit given to 1 000 clients ran 7 s): its
    callers then do without its routes.
    """
    left = deadline.remaining()
    return left is None or left >= setup_seconds(n)


def patience(n: int) -> int:
    """PyVRP's iterations without improvement before it stops early: small instances converge in a
    fraction of their share (a 14-city TSP in hundredths of a second), large ones run to their time."""
    return max(PATIENCE_MIN, PATIENCE_PER_CUSTOMER * n)


def _submatrix(inst: Instance, sites: Sequence[int]) -> np.ndarray:
    """The distances between ``sites`` as a float array (``inf`` where no path)."""
    idx = np.asarray(sites, dtype=np.intp)
    return np.asarray(inst.dist, dtype=float)[np.ix_(idx, idx)]


def distance_scale(inst: Instance, sites: Sequence[int]) -> float | None:
    """The factor that makes the distances between ``sites`` integers PyVRP can sum, or ``None``."""
    sub = _submatrix(inst, sites)  # in numpy: a million entries at 1 000 sites
    finite = sub[np.isfinite(sub)]
    top = float(finite.max()) if finite.size else 0.0
    if top <= 0:
        return 1.0
    room = _INT_ROOM / (top * (len(sites) + 2))
    integral = bool(np.all(finite == np.round(finite)))
    factor = 1.0 if integral else 1000.0
    return min(factor, room) if room >= 1e-6 else None


class DeadlineStop:
    """PyVRP's stopping criterion (any ``stop(best_cost) -> bool``) of a :class:`~mocct_smt.deadline.Deadline`.

    PyVRP asks it once per iteration; it stops at whatever the deadline stops
    at: its time, the memory limit, a stop request (``--gap``), Ctrl-C outside
    the main thread.
    """

    def __init__(self, deadline: Deadline) -> None:
        self.deadline = deadline

    def __call__(self, best_cost: float) -> bool:
        return self.deadline.reason() is not None


def pyvrp_stop(deadline: Deadline, patience_iterations: int) -> Any:
    """PyVRP's stopping criterion: at ``deadline`` (:class:`DeadlineStop`), or after ``patience_iterations`` without improvement."""
    from pyvrp.stop import MultipleCriteria, NoImprovement

    return MultipleCriteria([DeadlineStop(deadline), NoImprovement(patience_iterations)])


def _matrices(model: Any, inst: Instance, locs: dict[int, Any], scale: float) -> tuple[np.ndarray, np.ndarray]:
    """The distance and duration matrices of ``model``'s locations, as ``add_edge`` for every pair with a path
    would give them: distances scaled and rounded, PyVRP's missing value where there is no path, durations 0."""
    from pyvrp.constants import MAX_VALUE

    order = {id(loc): i for i, loc in enumerate(model.locations)}
    idx = np.array([order[id(loc)] for loc in locs.values()], dtype=np.intp)
    sub = _submatrix(inst, list(locs))
    known = np.isfinite(sub)
    k = len(model.locations)
    distance = np.full((k, k), MAX_VALUE, dtype=np.int64)
    distance[np.ix_(idx, idx)] = np.where(known, np.round(np.where(known, sub, 0.0) * scale), MAX_VALUE)
    np.fill_diagonal(distance, 0)
    duration = np.where(distance == MAX_VALUE, MAX_VALUE, 0).astype(np.int64)
    return distance, duration


def solve_model(model: Any, inst: Instance, locs: dict[int, Any], scale: float, deadline: Deadline, n: int, seed: int) -> Any:
    """PyVRP's search on ``model`` (its locations ``locs`` by site, no edges added) with the instance's
    distances scaled by ``scale``, until ``deadline`` (:class:`DeadlineStop`) or :func:`patience`
    iterations without improvement.

    The distances go to PyVRP as one matrix: a million ``add_edge`` calls take seconds at 1 000 customers
    (more than the route plan's share of a short limit). The model's building counts against the deadline.
    """
    import pyvrp

    distance, duration = _matrices(model, inst, locs, scale)
    data = model.data().replace(distance_matrices=[distance], duration_matrices=[duration])
    return pyvrp.solve(data, stop=pyvrp_stop(deadline, patience(n)), seed=seed, display=False)


def pyvrp_trips(inst: Instance, view: RoutingView, deadline: Deadline, seed: int = 0) -> list[list[list[int]]] | None:
    """PyVRP's routes as trips per robot, before ``deadline``, or ``None`` (no solution, numbers PyVRP cannot hold,
    or a set-up longer than the time left: :func:`affordable`)."""
    if view.n == 0:
        return [[] for _ in inst.robots]
    if not affordable(deadline, view.n):
        return None
    if max(view.demand) * view.n >= _INT_ROOM or max(view.capacity) >= _INT_ROOM:
        return None
    from pyvrp import Model

    at_depot = [r for r, spec in enumerate(inst.robots) if spec.start == view.depot]
    away = [r for r, spec in enumerate(inst.robots) if spec.start != view.depot]
    starts = sorted({inst.robots[r].start for r in away})
    sites = [view.depot, *view.customers, *starts]
    scale = distance_scale(inst, sites)
    if scale is None:
        return None
    model = Model()
    xy = inst.coords
    locs = {s: model.add_location(x=xy[s][0] if xy else 0.0, y=xy[s][1] if xy else 0.0) for s in sites}
    depot = model.add_depot(locs[view.depot])
    start_depots = {s: model.add_depot(locs[s]) for s in starts}
    for c, dem in zip(view.customers, view.demand, strict=True):
        model.add_client(locs[c], delivery=dem)
    kinds: list[tuple[str, int]] = []  # per vehicle type: ("pool", capacity) or ("robot", r)
    for cap in sorted({view.capacity[r] for r in at_depot}):
        if cap >= min(view.demand):
            model.add_vehicle_type(num_available=view.n, capacity=cap, start_depot=depot, end_depot=depot)
            kinds.append(("pool", cap))
    for r in away:
        if view.capacity[r] >= min(view.demand):
            model.add_vehicle_type(
                capacity=view.capacity[r],
                start_depot=start_depots[inst.robots[r].start],
                end_depot=depot,
                reload_depots=[depot],
            )
            kinds.append(("robot", r))
    if not kinds:
        return None
    with warnings.catch_warnings():
        # PyVRP warns when its penalties saturate on a hard instance; the result says so too
        warnings.simplefilter("ignore")
        try:
            result = solve_model(model, inst, locs, scale, deadline, view.n, seed)
        except KeyboardInterrupt:
            # Ctrl-C ends the routes' search like its time limit, without routes;
            # the caller sees it through mocct_smt.interrupt.requested()
            return None
    if not result.is_feasible():
        return None
    return _trips_of(inst, view, result.best.routes(), kinds, at_depot)


def _trips_of(
    inst: Instance, view: RoutingView, routes: Sequence[object], kinds: list[tuple[str, int]], at_depot: list[int]
) -> list[list[list[int]]] | None:
    """PyVRP's routes as trips: the pool's trips handed out, each away robot's own in order."""
    from pyvrp import ActivityType

    given: list[list[list[int]]] = [[] for _ in inst.robots]
    pool: list[list[int]] = []
    for route in routes:
        kind, who = kinds[route.vehicle_type()]  # type: ignore[attr-defined]
        trips: list[list[int]] = [[]]
        for act in route.schedule():  # type: ignore[attr-defined]
            if act.type == ActivityType.CLIENT:
                trips[-1].append(view.customers[act.idx])
            elif trips[-1]:
                trips.append([])
        trips = [t for t in trips if t]
        if kind == "pool":
            pool.extend(trips)
        else:
            given[who].extend(trips)
    return assign_trips(inst, view, pool, robots=at_depot, given=given)
