"""The premises of the bounds: what each argument assumes of an instance, as predicates.

Every bound's docstring argues that it is admissible *given* some facts
about the instance (the triangle inequality between hull perimeters and
``dist``, one ending site per object, solo units only, ...). Each such fact
is a :class:`Premise` here, tested once per instance and remembered on it.
A bound names its premises beside its argument (its module's ``PREMISES``)
and :mod:`.catalog` checks them all, in one place, before any engine gets
the bound: a new bound cannot be used where its premise fails.

The premises
------------
``dist`` itself is always a metric (the loader closes a matrix under
shortest paths; Euclidean distances are one), so no premise states it.

* :data:`HULLS_METRIC`: hull perimeters and ``dist`` obey one triangle
  inequality wherever a pair may skim two sites: no two robots may form a
  pair, the instance has no coordinates (no skim set has two sites), or
  ``dist`` is the Euclidean distance of the coordinates the hulls are
  measured in. Without it a pair may skim a site that ``dist`` puts far
  away for the price of a short hull, and every argument that charges
  ``g(S) ≥ 2·dist(a, x)`` fails.
* :data:`SKIMS_ON_HULL`: every skim set lies on its hull (at most three
  sites): no pair may skim, or every object weighs more than ``C2/4``.
* :data:`BUNDLES_OF_THREE`: every bundle any unit moves has at most three
  objects: every object weighs more than a quarter of the largest capacity.
* :data:`SYMMETRIC_ROADS`: ``dist`` is symmetric and every entry finite.
* :data:`SOLO_ONLY`: no pair can form (``single-only`` mode, or one robot).
* :data:`SUM_OF_WALKS`: a plan costs its robots' total walk
  (``combine: sum``, or one robot).
* :data:`AT_ONE_DEPOT`: every object the goal requires to move may end at
  one site only, the same goal site for all (the *depot*), read by
  :func:`.requirements.site_requirements`, the reading every bound uses.
* :data:`ROBOTS_AT_DEPOT`: every robot starts on the first goal site
  that every object the goal requires to move may end at (with
  :data:`AT_ONE_DEPOT`, the depot).
* :data:`ONE_TOUR`: one robot, whose solo capacity holds every object
  the goal requires to move at once. The only premise under which the
  routing bound fixes every customer's degree at 2 (its TSP branch): with
  several robots, or a capacity that forces several trips, a plan can
  beat every plan that visits each customer once (the counterexample in
  docs/ROUTING_BOUNDS.md, ``tests/data/routing/transfer-beats-cvrp.yaml``).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

from ..model import Combine, Instance, SiteKind
from .requirements import euclidean, site_requirements

__all__ = [
    "AT_ONE_DEPOT",
    "BUNDLES_OF_THREE",
    "HULLS_METRIC",
    "ONE_TOUR",
    "PREMISES",
    "ROBOTS_AT_DEPOT",
    "SKIMS_ON_HULL",
    "SOLO_ONLY",
    "SUM_OF_WALKS",
    "SYMMETRIC_ROADS",
    "Premise",
    "common_goal_site",
    "depot",
    "failing",
    "pairs_may_skim",
]

#: Where an instance keeps the premises already tested (the Instance is frozen; its ``__dict__`` is not).
_MEMO = "_premises_memo"


@dataclass(frozen=True)
class Premise:
    """A fact about an instance that a bound's argument assumes.

    Attributes
    ----------
    name
        A short name (``"hulls-metric"``), used in reports and tests.
    statement
        The fact, in words.
    test
        Whether ``inst`` has the fact.
    """

    name: str
    statement: str
    test: Callable[[Instance], bool]

    def holds(self, inst: Instance) -> bool:
        """Whether ``inst`` has the fact (tested once per instance)."""
        memo: dict[str, bool] = vars(inst).setdefault(_MEMO, {})
        got = memo.get(self.name)
        if got is None:
            got = memo[self.name] = bool(self.test(inst))
        return got

    def __repr__(self) -> str:
        return f"Premise({self.name!r})"


def pairs_may_skim(inst: Instance) -> bool:
    """Whether some pair may gather two sites in one step (two robots, pairs allowed, coordinates)."""
    return inst.mode.allows_pairs and inst.n_robots >= 2 and inst.can_skim


def _hulls_metric(inst: Instance) -> bool:
    return not pairs_may_skim(inst) or euclidean(inst)


def _skims_on_hull(inst: Instance) -> bool:
    return not pairs_may_skim(inst) or 4 * min(inst.mass_units, default=1) > inst.pair_capacity_units


def _capacities(inst: Instance) -> list[int]:
    caps = list(inst.solo_capacity_units) if inst.mode.allows_solo else []
    if inst.mode.allows_pairs and inst.n_robots >= 2:
        caps.append(inst.pair_capacity_units)
    return caps


def _bundles_of_three(inst: Instance) -> bool:
    caps = _capacities(inst)
    return not caps or 4 * min(inst.mass_units, default=1) > max(caps)


#: Sites from which the symmetric-roads premise is tested in numpy (below, numpy's import would cost more than the test).
NUMPY_SITES = 200


def _symmetric_roads(inst: Instance) -> bool:
    d = inst.dist
    n = len(d)
    if n < NUMPY_SITES:
        finite = all(math.isfinite(v) for row in d for v in row)
        return finite and all(math.isclose(d[i][j], d[j][i], rel_tol=1e-9, abs_tol=1e-9) for i in range(n) for j in range(i))
    # in numpy: a million entries at 1 000 sites took seconds in Python, past the bound's share of the time
    import numpy as np

    a = np.asarray(d, dtype=float)
    if not np.isfinite(a).all():
        return False
    # math.isclose(x, y, rel_tol=1e-9, abs_tol=1e-9) entry by entry (numpy's own isclose is not symmetric)
    tol = np.maximum(1e-9 * np.maximum(np.abs(a), np.abs(a.T)), 1e-9)
    return bool((np.abs(a - a.T) <= tol).all())


def _solo_only(inst: Instance) -> bool:
    return not inst.mode.allows_pairs or inst.n_robots <= 1


def _sum_of_walks(inst: Instance) -> bool:
    return inst.combine is Combine.SUM or inst.n_robots <= 1


def depot(inst: Instance) -> int | None:
    """The one goal site every object the goal requires to move must end at, if there is one.

    ``None`` when the goal is unsatisfiable by its requirements, when some
    such object may end at two sites or more, when they must end at
    different sites, or when that site is not a goal site. Objects that
    already stand at an allowed site are not required to move. With no
    object required to move, the first goal site in file order (or
    ``None`` without goals).
    """
    req = site_requirements(inst)
    if req.impossible:
        return None
    start = [o.site for o in inst.objects]
    ends = {sites for o, sites in req.allowed.items() if start[o] not in sites}
    if not ends:
        goals = [g for g in inst.goal_sites if inst.site_kinds[g] is SiteKind.GOAL]
        return goals[0] if goals else None
    if len(ends) != 1:
        return None
    (sites,) = ends
    if len(sites) != 1:
        return None
    (site,) = sites
    return site if inst.site_kinds[site] is SiteKind.GOAL else None


def _at_one_depot(inst: Instance) -> bool:
    return depot(inst) is not None


def common_goal_site(inst: Instance) -> int | None:
    """The first goal site (file order) that every object the goal requires to move may end at, if any.

    The routing view's depot (:func:`mocct_smt.routing.view.routing_view`);
    unlike :func:`depot`, other sites may be allowed too.
    """
    req = site_requirements(inst)
    if req.impossible:
        return None
    start = [o.site for o in inst.objects]
    ends = [sites for o, sites in req.allowed.items() if start[o] not in sites]
    goals = [g for g in inst.goal_sites if inst.site_kinds[g] is SiteKind.GOAL]
    return next((g for g in goals if all(g in sites for sites in ends)), None)


def _robots_at_depot(inst: Instance) -> bool:
    # stated apart from at-one-depot (the common site, not the only one), so each premise is checked on its own
    site = common_goal_site(inst)
    return site is not None and all(r.start == site for r in inst.robots)


def _one_tour(inst: Instance) -> bool:
    if inst.n_robots != 1 or not inst.mode.allows_solo:
        return False
    req = site_requirements(inst)
    if req.impossible:
        return False
    start = [o.site for o in inst.objects]
    units = inst.mass_units
    moving = sum(units[o] for o, sites in req.allowed.items() if start[o] not in sites)
    return moving <= inst.solo_capacity_units[0]


HULLS_METRIC = Premise(
    "hulls-metric",
    "hull perimeters and dist obey one triangle inequality wherever a pair may skim two sites",
    _hulls_metric,
)
SKIMS_ON_HULL = Premise(
    "skims-on-hull", "every skim set has at most three sites (no pair skims, or every mass > C2/4)", _skims_on_hull
)
BUNDLES_OF_THREE = Premise(
    "bundles-of-three", "every bundle holds at most three objects (every mass > a quarter of every capacity)",
    _bundles_of_three,
)
SYMMETRIC_ROADS = Premise("symmetric-roads", "dist is symmetric and every entry is finite", _symmetric_roads)
SOLO_ONLY = Premise("solo-only", "no pair can form (single-only mode, or one robot)", _solo_only)
SUM_OF_WALKS = Premise("sum-of-walks", "a plan costs its robots' total walk (combine sum, or one robot)", _sum_of_walks)
AT_ONE_DEPOT = Premise(
    "at-one-depot", "every object the goal requires to move may end at one site only, the same goal site", _at_one_depot
)
ROBOTS_AT_DEPOT = Premise(
    "robots-at-depot", "every robot starts on the first goal site every object to move may end at", _robots_at_depot
)
ONE_TOUR = Premise(
    "one-tour", "one robot, whose solo capacity holds every object the goal requires to move at once", _one_tour
)

#: Every premise, by name.
PREMISES: dict[str, Premise] = {
    p.name: p
    for p in (
        HULLS_METRIC,
        SKIMS_ON_HULL,
        BUNDLES_OF_THREE,
        SYMMETRIC_ROADS,
        SOLO_ONLY,
        SUM_OF_WALKS,
        AT_ONE_DEPOT,
        ROBOTS_AT_DEPOT,
        ONE_TOUR,
    )
}


def failing(inst: Instance, premises: tuple[Premise, ...]) -> list[Premise]:
    """The premises of ``premises`` that ``inst`` does not have."""
    return [p for p in premises if not p.holds(inst)]
