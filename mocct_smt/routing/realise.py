"""Routes as MOCCT steps.

A *trip* is a sequence of customer sites ``c1, …, cL`` that one robot serves
before it reaches the depot. As MOCCT steps it is ``L`` solo tows: the robot
goes to ``c1`` and tows its bundle to ``c2`` (where the two merge), tows the
merged bundle on to ``c3``, …, and tows the last one to the depot. Its mass
grows along the chain and is at most the trip's load, which the routes keep
within the robot's capacity. Under ``combine: sum`` the tows cost the trip's
length from where the robot stood, plus one ``hook`` each.

A robot's trips follow each other; the robots run side by side, so step
``t`` holds every robot's ``t``-th tow. Those tows are a valid step: their
sources are different customers, and a destination is either the depot
(never a source) or the robot's own next customer, which no other trip visits.
"""

from __future__ import annotations

from collections.abc import Sequence

from ..model import Instance
from ..steps import Operation, Step
from .view import RoutingView

__all__ = ["assign_trips", "routes_to_steps"]


def routes_to_steps(view: RoutingView, trips_by_robot: Sequence[Sequence[Sequence[int]]]) -> tuple[Step, ...]:
    """The plan in which robot ``r`` serves the trips ``trips_by_robot[r]`` in order.

    Parameters
    ----------
    view
        Its route view (the depot).
    trips_by_robot
        For every robot (in instance order), its trips, each a sequence of
        customer sites.

    Returns
    -------
    tuple of Step
        One step per tow index; empty when no robot has a trip.
    """
    tows: list[list[Operation]] = []
    for r, trips in enumerate(trips_by_robot):
        own: list[Operation] = []
        for trip in trips:
            stops = [*trip, view.depot]
            own.extend(Operation((r,), (stops[i],), stops[i], stops[i + 1]) for i in range(len(trip)))
        tows.append(own)
    length = max((len(t) for t in tows), default=0)
    return tuple(tuple(t[i] for t in tows if i < len(t)) for i in range(length))


def assign_trips(
    inst: Instance,
    view: RoutingView,
    trips: Sequence[Sequence[int]],
    robots: Sequence[int] | None = None,
    given: Sequence[Sequence[Sequence[int]]] | None = None,
) -> list[list[list[int]]] | None:
    """Hand trips out to the robots so that the plan has as few steps as a greedy rule finds.

    The longest trip first, to the robot with the fewest tows so far among
    those whose capacity holds its load (longest processing time first).
    Under ``combine: sum`` with the robots at the depot the choice does not
    change the cost; under ``max`` fewer, fuller steps are cheaper.

    Parameters
    ----------
    robots
        The robots the trips may go to (default: all); they are appended
        after the trips already ``given`` to each robot.

    Returns
    -------
    list or None
        Per robot, its trips; ``None`` when a trip fits no robot or the
        plan would need more steps than the horizon.
    """
    load = dict(zip(view.customers, view.demand, strict=True))
    per_robot = [[list(t) for t in own] for own in given] if given else [[] for _ in inst.robots]
    count = [sum(len(t) for t in own) for own in per_robot]
    pool = range(inst.n_robots) if robots is None else robots
    for trip in sorted(trips, key=len, reverse=True):
        need = sum(load[c] for c in trip)
        fits = [r for r in pool if view.capacity[r] >= need]
        if not fits:
            return None
        r = min(fits, key=lambda q: (count[q], q))
        per_robot[r].append(list(trip))
        count[r] += len(trip)
    if max(count, default=0) > inst.horizon:
        return None
    return per_robot
