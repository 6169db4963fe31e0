"""The crossing bound: every bundle must be towed in across each level of distance to a goal site, and pairs carry C2.

*The levels.* Fix a goal site ``z`` and read ``f(x) = dist(x, z)``. Take
a bundle ``b`` at site ``x_b`` that must move (some object of it stands
outside the sites the goal allows it, :mod:`.requirements`); bundles never
split, so all of it ends at one site of ``E_b``, the sites every object of
``b`` may end at, and ``lo_b = max_{e ∈ E_b} f(e)``. For each level ``r``
with ``lo_b ≤ r < f(x_b)``, wherever in ``E_b`` the bundle ends, some step
tows it from beyond ``r`` to a destination at or inside ``r``.

*A step's trajectory.* Read a robot's path in a step, ``ℓ = dist(pos, a) +
g(S) + dist(a, d) (+ overheads)``, as the values ``f(pos) → F → f(d)``,
``F = max_{s ∈ S} f(s)``. Then ``ℓ ≥ |F − f(pos)| + |F − f(d)|``: ``f`` is
1-Lipschitz for ``dist`` (triangle inequality, ``dist`` symmetric), so
``dist(pos, a) ≥ |f(pos) − f(a)|`` and ``dist(a, d) ≥ |f(a) − f(d)|``; and
``g(S) ≥ 2·dist(a, s)`` for every ``s ∈ S`` (a hull's perimeter is at least
twice the distance of any two of its points), measured in the metric of
``dist`` (the premise *hulls-metric*), so ``g(S) ≥ 2·|F − f(a)|``. Chained
over the plan, a robot's walk is at least the total variation of its
values, which is the integral over ``r`` of the number of times they cross
level ``r``.

*Counting crossings.* In the step that brings ``b`` in across ``r``, each
robot of the unit crosses ``r`` inwards (from ``F ≥ f(x_b) > r`` to
``f(d) ≤ r``), and the unit carries at most ``C1(ρ)`` (solo) or ``C2`` (a
pair: two robots' crossings). So if ``P`` pair crossings and ``S`` solo
crossings bring in the bundles of level ``r`` (mass ``M(r)``), ``C2·P +
C1max·S ≥ M(r)``, every bundle heavier than ``C1max`` rides a pair, and
two bundles heavier than ``C2/2`` never share one. ``N(r)``, the least
``2P + S`` under these conditions (:func:`_least_crossings`), is at most
the robots' inward crossings of ``r``. A robot's crossings alternate, so
each inward one follows an outward one, except a first one of a robot that
starts beyond ``r`` (``k(r)`` robots): at least ``max(N(r), 2·N(r) −
k(r))`` crossings in all.

*The bound.* Under ``combine: sum`` a plan costs the robots' total walk,
so at least ``∫ max(N(r), 2N(r) − k(r)) dr`` (a finite sum: ``N`` and
``k`` change only at the values ``f`` takes on sites). Under ``combine:
max`` a step costs at least the mean path of the ``m`` robots, so the plan
costs at least that integral over ``m``. The bound is the largest over the
sites ``z`` tried (the goal sites, and every site some object must end
at); ``inf`` where a bundle that must move is heavier than
every unit can tow (no plan moves it). Overheads only add to every path.

Premises (:data:`PREMISES`, checked by :func:`~.catalog.obtain`):
*hulls-metric* (hull perimeters in the metric of ``dist``) and
*symmetric-roads* (``f`` decreases along a move by at most the move's
length in both directions). It is admissible at every state (the
argument starts anywhere) but not known to be consistent, so the search
does not use it: it is a bound on a state's optimum, reported at the root
(:func:`~.heuristic.root_bound`).
"""

from __future__ import annotations

import math
from collections import defaultdict
from collections.abc import Callable

from ..model import Combine, Instance
from ..steps import State
from .premises import HULLS_METRIC, SYMMETRIC_ROADS, Premise
from .requirements import site_requirements

__all__ = ["PREMISES", "crossing_bound"]

#: What the argument assumes (checked by :func:`~.catalog.applies`).
PREMISES: dict[str, tuple[Premise, ...]] = {"crossing": (HULLS_METRIC, SYMMETRIC_ROADS)}

INF = math.inf


def crossing_bound(inst: Instance) -> Callable[[State], float] | None:
    """The crossing bound of the module docstring, as a function of the state.

    Parameters
    ----------
    inst
        The instance.

    Returns
    -------
    Callable or None
        ``bound(state)``, a lower bound on every plan from ``state``;
        ``None`` when no goal site exists or the goal's requirements
        contradict.
    """
    req = site_requirements(inst)
    if req.impossible:
        return None
    # the goal sites, and every site some object may end at alone (there its span reaches 0)
    alone = [next(iter(sites)) for sites in req.allowed.values() if len(sites) == 1]
    centres = list(dict.fromkeys([*inst.goal_sites, *alone]))
    if not centres:
        return None
    units = _Units(inst)
    divisor = 1 if inst.combine is Combine.SUM else max(1, inst.n_robots)

    def bound(s: State) -> float:
        bundles = _bundles(inst, s, req.allowed)
        if bundles is None:
            return INF
        if not bundles:
            return 0.0
        best = max(_integral(inst, s, bundles, z, units) for z in centres)
        return best / divisor

    return bound


class _Units:
    """What the units can tow: the largest solo capacity, the pair capacity, and which units the mode allows."""

    def __init__(self, inst: Instance) -> None:
        self.solo = max(inst.solo_capacity_units) if inst.mode.allows_solo and inst.n_robots else 0
        self.pair = inst.pair_capacity_units if inst.mode.allows_pairs and inst.n_robots >= 2 else 0


def _bundles(inst: Instance, s: State, allowed: dict[int, frozenset[int]]) -> list[tuple[int, int, frozenset[int]]] | None:
    """The bundles that must move: (site, mass, sites all of it may end at); None if one has nowhere to end."""
    members: dict[int, list[int]] = defaultdict(list)
    for o, x in enumerate(s.obj_site):
        members[x].append(o)
    units = inst.mass_units
    out = []
    for x, objs in members.items():
        if all(o not in allowed or x in allowed[o] for o in objs):
            continue
        ends = frozenset(range(inst.n_sites))
        for o in objs:
            if o in allowed:
                ends &= allowed[o]
        if not ends:
            return None
        out.append((x, sum(units[o] for o in objs), ends))
    return out


def _integral(inst: Instance, s: State, bundles: list[tuple[int, int, frozenset[int]]], z: int, units: _Units) -> float:
    """``∫ max(N(r), 2N(r) − k(r)) dr`` for the levels of ``f = dist(·, z)``."""
    d = inst.dist
    spans = [(max(d[e][z] for e in ends), d[x][z], mass) for x, mass, ends in bundles]
    starts = [d[p][z] for p in s.robot_pos]
    cuts = sorted({v for lo, hi, _ in spans for v in (lo, hi)} | set(starts))
    total = 0.0
    for lo, hi in zip(cuts, cuts[1:], strict=False):
        if hi <= lo:
            continue
        masses = [m for a, b, m in spans if a <= lo and hi <= b]
        if not masses:
            continue
        need = _least_crossings(masses, units)
        if need == INF:
            return INF
        beyond = sum(1 for v in starts if v >= hi)
        total += (hi - lo) * max(need, 2 * need - beyond)
    return total


def _least_crossings(masses: list[int], units: _Units) -> float:
    """The least ``2P + S`` of the module docstring for bundles of ``masses`` (``inf``: some bundle cannot move)."""
    total = sum(masses)
    heavy = [m for m in masses if m > units.solo]
    if any(m > units.pair for m in heavy):
        return INF
    bulky = sum(1 for m in heavy if 2 * m > units.pair)
    low = max(bulky, -(-sum(heavy) // units.pair)) if heavy else 0
    best = INF
    high = -(-total // units.pair) if units.pair else 0
    for p in range(low, max(low, high) + 1):
        left = total - p * units.pair
        if left > 0 and units.solo == 0:
            continue
        solo = max(0, -(-left // units.solo)) if units.solo else 0
        best = min(best, 2 * p + solo)
    return best
