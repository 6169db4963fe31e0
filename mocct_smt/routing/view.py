"""Which instances have a route view, and what it is.

An instance has a route view when a plan of solo chains can reach its goal:
solo units are allowed, the goal is met once every object that the goal
requires to move (a *customer*) is at one goal site (the *depot*) and every
other object stays where it is, and every customer's mass fits some robot
alone. The view is read from the goal's necessary conditions
(:func:`~mocct_smt.bounds.requirements.site_requirements`) and then checked
on the final configuration itself with the goal test, so a goal with counts
or tags is accepted exactly when that configuration meets it.
"""

from __future__ import annotations

from dataclasses import dataclass

from ..bounds.premises import depot as one_depot
from ..bounds.requirements import site_requirements
from ..model import Combine, Instance, Mode, SiteKind

__all__ = ["RoutingView", "routing_view"]


@dataclass(frozen=True)
class RoutingView:
    """The routing problem inside an instance.

    Attributes
    ----------
    depot
        The goal site every customer goes to.
    customers
        The customers' sites, in object order (each object starts on its own site).
    demand
        Each customer's mass in the instance's exact integer mass units.
    capacity
        Each robot's solo capacity in the same units.
    pure
        The instance is a routing problem in MOCCT's clothes: ``combine:
        sum``, ``mode: single-only`` (or one robot), every robot solo at the
        depot, no ``split`` overhead, and every customer may end at the
        depot only (:func:`~mocct_smt.bounds.premises.depot`). A realised plan then costs its routes'
        length plus one ``hook`` per customer (one tow leaves every customer
        site), so a shorter set of routes is a cheaper plan.
    """

    depot: int
    customers: tuple[int, ...]
    demand: tuple[int, ...]
    capacity: tuple[int, ...]
    pure: bool

    @property
    def n(self) -> int:
        """The number of customers."""
        return len(self.customers)


def routing_view(inst: Instance) -> RoutingView | None:
    """The route view of ``inst``, or ``None`` when it has none.

    Parameters
    ----------
    inst
        The instance.

    Returns
    -------
    RoutingView or None
        ``None`` when solo units are not allowed, the goal does not send its
        loose objects to one goal site, the goal does not hold once they are
        there, or a customer is heavier than every robot can tow alone.
    """
    if not inst.mode.allows_solo or inst.n_robots == 0:
        return None
    req = site_requirements(inst)
    if req.impossible:
        return None
    start = tuple(o.site for o in inst.objects)
    loose = [o for o, sites in req.allowed.items() if start[o] not in sites]
    depot = _common_goal_site(inst, [req.allowed[o] for o in loose])
    if depot is None:
        return None
    final = list(start)
    for o in loose:
        final[o] = depot
    if not inst.goal_test(tuple(final)):
        return None
    loose.sort()
    units = inst.mass_units
    demand = tuple(units[o] for o in loose)
    capacity = inst.solo_capacity_units
    if demand and max(demand) > max(capacity):
        return None
    return RoutingView(depot, tuple(start[o] for o in loose), demand, capacity, _pure(inst, depot))


def _common_goal_site(inst: Instance, allowed: list[frozenset[int]]) -> int | None:
    """The goal site every customer may end at (the first in file order), if any."""
    goals = [g for g in inst.goal_sites if inst.site_kinds[g] is SiteKind.GOAL]
    for g in goals:
        if all(g in sites for sites in allowed):
            return g
    return None


def _pure(inst: Instance, depot: int) -> bool:
    solo_only = inst.mode is Mode.SINGLE_ONLY or inst.n_robots == 1
    at_depot = all(r.start == depot for r in inst.robots)
    undocked = all(p == r for r, p in enumerate(inst.initial_partner))
    only_there = one_depot(inst) == depot
    return inst.combine is Combine.SUM and solo_only and at_depot and undocked and inst.costs.split == 0 and only_there
