"""Plans of trips, for instances where robots must cooperate: pair skims, solo chains and bundles merged on the way.

The cooperative instances of a lab (15–40 objects in clusters, 2–4 robots,
objects that only a docked pair can tow) are too large for the step-model
searches and outside the route view (a heavy object needs a pair). Their
good plans are made of *trips* (:mod:`.geometry`): a unit leaves a goal,
gathers a few nearby objects — a pair skimming a cluster within its tails'
reach, solo robots towing light objects onto a heavy one first — and brings
the bundle back. This package searches over trips and turns them into steps:

* :mod:`.context`: what trips need of the instance (:class:`TripContext`);
* :mod:`.geometry`: trips, which unit tows each leg, a price, insertions;
* :mod:`.schedule`: trips as steps over the robots, pairs formed as needed;
* :mod:`.starts`: the direct trips, PyVRP's routes of a mixed fleet of solo
  robots and pairs, and any plan read back as trips;
* :mod:`.search`: the destroy-and-repair search over trips.

:func:`plan_trips` runs them; an engine uses it (``trips``, and ``auto`` on
this shape). Every plan it returns has passed the validator.
"""

from __future__ import annotations

import contextlib
from collections.abc import Sequence
from dataclasses import dataclass

from ..deadline import Deadline, active
from ..errors import DeadlineReached, PlanError
from ..model import Instance
from ..steps import Step
from ..validate import validate_steps
from .context import TripContext
from .geometry import Trip, TripGeometry
from .schedule import Schedule, Scheduler
from .search import SearchOutcome, TripSearch
from .starts import direct_trips, fleet_trips, trips_of_steps

__all__ = [
    "FLEET_SECONDS",
    "FLEET_SHARE",
    "Schedule",
    "Scheduler",
    "SearchOutcome",
    "Trip",
    "TripContext",
    "TripGeometry",
    "TripPlan",
    "TripSearch",
    "plan_trips",
    "trips_apply",
]

#: PyVRP's share of the time for its start, and its seconds at most.
FLEET_SHARE = 0.1
FLEET_SECONDS = 2.0


@dataclass(frozen=True)
class TripPlan:
    """The outcome of :func:`plan_trips`.

    Attributes
    ----------
    steps
        The best plan, validated.
    cost
        Its validated cost.
    outcome
        The search's account (start, rounds, improvements, why it stopped).
    """

    steps: tuple[Step, ...]
    cost: float
    outcome: SearchOutcome


def trips_apply(inst: Instance) -> bool:
    """Whether :func:`plan_trips` can plan ``inst`` (its goal sends objects to goal sites that units reach).

    Parameters
    ----------
    inst
        The instance.

    Returns
    -------
    bool
    """
    return TripContext.build(inst) is not None


def plan_trips(
    inst: Instance,
    deadline: Deadline,
    *,
    seed: int = 0,
    initial: Sequence[tuple[str, Sequence[Step]]] = (),
    fleet: bool = True,
    max_iterations: int | None = None,
    lower_bound: float = 0.0,
) -> TripPlan | None:
    """The cheapest plan of trips the search finds before ``deadline`` (or ``max_iterations`` rounds).

    Parameters
    ----------
    inst
        The instance.
    deadline
        When to stop (active throughout: asked once per round and inside
        every part whose work grows with the objects; PyVRP's start gets
        :data:`FLEET_SHARE` of its time left, at most :data:`FLEET_SECONDS`).
    seed
        Seed of the search and of PyVRP.
    initial
        ``(kind, plan)``: valid plans to start from too (read back as trips where they can be).
    fleet
        Whether to start from PyVRP's routes of the mixed fleet as well.
    max_iterations
        Stop after this many rounds.
    lower_bound
        A proven lower bound: the search stops once its plan meets it.

    Returns
    -------
    TripPlan or None
        ``None`` when trips do not apply (:func:`trips_apply`) or no start has a schedule.
    """
    ctx = TripContext.build(inst)
    if ctx is None:
        return None
    starts: list[tuple[str, Sequence[Trip]]] = [("direct", direct_trips(ctx))]
    with active(deadline) as dl:
        for kind, plan in initial:
            with contextlib.suppress(DeadlineReached):  # a reading cut short is no start
                got = trips_of_steps(ctx, plan)
                if got is not None:
                    starts.append((kind, got))
        if fleet:
            with contextlib.suppress(DeadlineReached):
                routes = fleet_trips(ctx, dl.share(FLEET_SHARE, cap=FLEET_SECONDS), seed)
                if routes is not None:
                    starts.append(("fleet", routes))
        outcome = TripSearch(ctx, seed).run(starts, dl, max_iterations, lower_bound)
    if outcome.best is None:
        return None
    try:
        cost = validate_steps(inst, outcome.best.steps).cost
    except PlanError:  # a bug in the schedule: never a plan for the user
        return None
    return TripPlan(outcome.best.steps, cost, outcome)
