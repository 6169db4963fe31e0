"""The delivery-group bound: a lower bound that sees capacities, merges and the way back.

The other terms of the ``astar`` heuristic (:mod:`.heuristic`) look at one
object or at the robots' walks, so they miss what makes MOCCT plans
expensive: a solo robot tows one bundle at a time (``C1``), so every far
object costs a trip out *and* back, and a pair only saves when it skims a
bundle of several objects, which first have to be gathered. On the paper's
Figure 5 instances the old heuristic gave 40–50 % of the optimum at the
root. This bound gives 85–90 %, and makes ``astar`` prove n = 8 in seconds.

Notation
--------
``E`` is the union of the sites the goal allows the constrained objects
(:func:`.requirements.site_requirements`), ``φ(x) = dist(x, E)``, and
``w(x, y) = dist(x, y) + φ(x) − φ(y) ≥ 0`` the *reduced length* of a move
from ``x`` to ``y``. ``w`` obeys the triangle inequality (it is ``dist``
plus a telescoping term). ``a_s = 1/m`` under ``combine: max`` with ``m``
robots and ``1`` under ``sum``; ``a_p = 2 a_s``.

The bound
---------
``h_del(s) = max(0, F(s) − a_s · Σ_ρ φ(pos(ρ)))``, where ``F`` is the
cheapest partition of the *required* bundles (sites outside ``E`` holding a
constrained object) into *delivery groups* of total mass at most a capacity,
each priced by ``LB(G)`` below (and a second weighting of the robots under
``combine: max`` with two robots, below).

*Step costs as charges.* A robot ρ of a unit ``u`` (anchor ``a``, skim set
``S``, destination ``d``; ``S = {a}`` and ``g = 0`` for a solo unit) pays
``ℓ(ρ) ≥ dist(pos, a) + g(S) + dist(a, d)``. With ``κ_u = g(S) + dist(a, d)
+ φ(a) − φ(d)``, ``ℓ(ρ) ≥ κ_u + φ(d) − φ(pos(ρ))`` because
``dist(pos, a) ≥ φ(a) − φ(pos)`` (``dist`` symmetric). Under ``sum`` a step
costs ``Σ_ρ ℓ(ρ)``; under ``max`` at least ``(1/m) Σ_ρ ℓ(ρ)`` (a maximum is
at least the mean, idle robots count 0). Summing over the plan, the robots'
``φ`` terms telescope to ``φ(end) − φ(start) ≥ −φ(pos(ρ))``, so any plan from
``s`` costs at least ``Σ_u |u| a_s κ_u − a_s Σ_ρ φ(pos(ρ))``: a solo unit is
charged ``a_s κ_u`` and a pair ``a_p κ_u``. Each charge is ≥ 0.

*Delivery groups.* Each required object first enters ``E`` in some unit;
bundles never split, so every object of a bundle enters in the same unit,
and the required bundles of ``s`` fall into groups by that unit. Every unit
before a group's entry that carries one of its bundles carries only its
bundles (they merge at ``d ∉ E``), so the units are charged to one group
each. The entry unit carries the whole group: its mass is at most a unit's
capacity, and since every object weighs more than a quarter of every
capacity (the bound is used only then), a group has at most three bundles.

*A group's price* ``LB(G)``. Before its entry, the group's bundles travel
and merge along a tree. A solo move ``x → y`` is charged ``a_s w(x, y)``. A
pair move is charged ``a_p κ ≥ a_p w(x, y)`` for every ``x ∈ S`` (the hull
of ``S`` has perimeter ``g ≥ 2 dist(a, x)``, Euclidean, and the triangle
inequality), hence at least ``a_s (w(x₁, y) + w(x₂, y))`` when it carries two
bundles. The first unit that carries *all* of the group's bundles is priced
as its entry: if its destination ``d`` is not in ``E``, the group still has
to go from ``d`` to ``E``, at least ``a_p · 2 φ(d)`` more (or, if a solo robot
can tow it, the tree through ``a`` and ``d`` below covers it), and
``a_p (g + w(a, d)) + a_p 2 φ(d) ≥ a_p (g + 2 φ(a))``. A bundle no solo robot
can tow moves only with pairs: alone (or with bundles of no group) at
``a_p w``; with another bundle of its group at ``a_s w`` each (in groups of
three, the only case where that is not the entry). So the moves before the
entry cost at least the cheapest *forest* (:func:`tree`, exact
Dreyfus–Wagner over at most three leaves, merges at bundle sites outside
``E``) from the group's sites to the sites of the entry's skim set ``S``,
with those charges, and the entry from anchor ``a`` costs at least
``a_p (g(S ∪ {a}) + 2 φ(a))`` for a pair (``S`` within the largest reach of
``a``) or ``a_s · 2 φ(a)`` for a solo robot (the group merged at ``a``), since
``dist(a, e) ≥ φ(a)`` for ``e ∈ E``. ``LB(G)`` is the least over anchors,
skim sets and forests, enumerated exactly. (An entry anchored at a site
``a ∈ E`` also moves a bundle already there, so it holds at most two of the
group's bundles; it is charged at least ``a_p g(S ∪ {a})``, and the forest
merging them at one of their sites ``s₁`` costs at most
``a_p (dist(s₂, s₁) + φ(s₂) − φ(s₁)) + a_p 2 φ(s₁) ≤ a_p g({a, s₁, s₂})``,
as ``φ(x) ≤ dist(x, a)``.)

*Monotone.* Dropping a bundle from a group's plan leaves a plan for the
smaller group that costs no more (its moves carry less; a skim set loses a
site, which is why the anchor may be any hub within reach and the hull is
taken with it). So the least cost of a group is at least that of each of
its sub-groups, and the price used, ``max(LB(G), max_b price(G − b))``, is
still a lower bound; it is monotone in the group and in its bundles' masses
(heavier bundles only raise the charges and shrink the choices).

*Weights of the robots.* Under ``combine: max`` with two robots, a step also
costs at least the path of one chosen robot (weight 1, the other 0): then
solo moves may be charged 0 (``a_s = 0``, the other robot's), a pair
``a_p = 1``, and the robots' term is ``φ`` of the chosen robot, taken as the
one nearest ``E``. ``h_del`` is the larger of the two weightings; each is an
admissible, consistent bound by the same argument, and so is their maximum.

*Consistent.* A step of cost ``c`` from ``s`` to ``s'``: take the best
grouping of ``s'`` and its forests. An entry unit of the step is a group of
``s`` whose price is at most its charge (anchor ``a``, no forest). A unit
moving bundles to ``d ∉ E`` extends the forest of the group holding ``d`` in
``s'`` by its moved bundles' edges into ``d``, each within the unit's charge
as above. Bundles that became required in the step only raise the prices
of ``s'`` (monotone). The robots' term changes by exactly the telescoping
part of the step's charges. So ``h_del(s) ≤ c + h_del(s')``.
tests/bounds/test_delivery.py checks both properties by brute force on
random tiny instances (every mode and combine, 2–3 robots, mixed masses and
capacities, two goals, docked pairs, a robot started off the goal).

Where it applies: some object is constrained, ``dist`` is symmetric, hull
perimeters obey the triangle inequality with ``dist`` (Euclidean, or no two
sites can be skimmed together), every object weighs more than a quarter of
every capacity, at most :data:`MAX_HUBS` sites lie outside ``E`` (the
forests cost ``O(sites²)`` per group) and at most :data:`MAX_EXACT` objects are
constrained (the partition is exact over subsets of the required bundles).
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Callable
from dataclasses import dataclass

from ..deadline import check
from ..model import Combine, Instance
from ..partitions import set_partitions
from ..steps import State
from .premises import BUNDLES_OF_THREE, HULLS_METRIC, SYMMETRIC_ROADS, Premise
from .requirements import site_requirements

__all__ = ["MAX_EXACT", "MAX_HUBS", "PREMISES", "delivery_bound"]

#: What the argument assumes (checked by :func:`~.catalog.applies`): the
#: charges' ``dist(pos, a) ≥ φ(a) − φ(pos)`` (symmetric, finite roads), the
#: skim sets' ``g ≥ 2·dist(a, x)`` (hulls metric), groups of at most three
#: bundles (every mass above a quarter of every capacity).
PREMISES: dict[str, tuple[Premise, ...]] = {"delivery": (HULLS_METRIC, SYMMETRIC_ROADS, BUNDLES_OF_THREE)}

INF = math.inf

#: most sites outside ``E`` for which the bound is built
MAX_HUBS = 40
#: most constrained objects for which the bound is built
MAX_EXACT = 12
#: most groupings kept in memory; the memo starts over when full
MAX_MEMO = 1_000_000


Leaves = tuple[tuple[int, int], ...]  # (site, mass) of a group's bundles, sorted


@dataclass(frozen=True)
class _Setting:
    """What every grouping reads: the instance, ``φ``, ``w``, the hubs, the capacities and the weights."""

    inst: Instance
    #: ``φ(x) = dist(x, E)``
    phi: list[float]
    #: the reduced lengths ``w(x, y)``
    w: list[list[float]]
    #: the bundle sites outside ``E``
    hubs: list[int]
    hub_index: dict[int, int]
    #: the hubs within a pair's reach of each hub: the sites a skim set anchored there may hold
    near: dict[int, list[int]]
    c1: int
    c2: int
    cmax: int
    ends: frozenset[int]
    #: the sites the goal allows each constrained object
    allowed: dict[int, frozenset[int]]
    #: ``a_s`` of the robots' mean weighting
    mean: float
    pairs_ok: bool


def _setting(inst: Instance) -> _Setting | None:
    """The bound's setting for ``inst``, or None where the bound does not apply (module docstring)."""
    req = site_requirements(inst)
    if req.impossible or not req.allowed or inst.n_robots == 0:
        return None
    d = inst.dist
    pairs_ok = inst.mode.allows_pairs and inst.n_robots >= 2
    solo_ok = inst.mode.allows_solo
    c1 = max(inst.solo_capacity_units) if solo_ok else -1
    c2 = inst.pair_capacity_units if pairs_ok else -1
    cmax = max(c1, c2)
    if cmax < 0:
        return None  # nothing can move
    ends = frozenset().union(*req.allowed.values())
    n = inst.n_sites
    check()
    phi = [min(d[x][e] for e in ends) for x in range(n)]
    hubs = [x for x in inst.bundle_sites if x not in ends]
    if len(hubs) > MAX_HUBS or len(req.allowed) > MAX_EXACT:
        return None
    w = [[d[x][y] + phi[x] - phi[y] for y in range(n)] for x in range(n)]
    mean = 1.0 / inst.n_robots if inst.combine is Combine.MAX else 1.0

    # the hubs within a pair's reach of each hub: the sites a skim set anchored there may hold
    reach = 0.0
    if pairs_ok and inst.can_skim:
        reach = max(inst.reach(r, q) for r in range(inst.n_robots) for q in range(r + 1, inst.n_robots))
    hub_index = {v: i for i, v in enumerate(hubs)}
    near = {a: [b for b in hubs if b != a and d[a][b] <= reach] for a in hubs} if reach > 0 else {a: [] for a in hubs}
    return _Setting(inst, phi, w, hubs, hub_index, near, c1, c2, cmax, ends, req.allowed, mean, pairs_ok)


def delivery_bound(inst: Instance, core: str = "python") -> Callable[[State], float] | None:
    """The delivery-group bound ``h_del`` of the module docstring, or None where it does not apply.

    Parameters
    ----------
    inst
        The instance.
    core
        ``"compiled"``: the per-state part (``h_del`` and the grouping
        ``F``) by the compiled core (:mod:`mocct_smt.core`, equal values)
        where it is built and applies; ``"python"``: all in Python.

    Returns
    -------
    Callable or None
        ``h_del(state)``: an admissible, consistent lower bound on the cost
        of any plan from ``state`` to a goal.
    """
    st = _setting(inst)
    if st is None:
        return None
    allowed = st.allowed
    masses = inst.mass_units
    n_obj = len(masses)
    phi, ends, mean = st.phi, st.ends, st.mean

    compiled = core == "compiled" and _compiled_applies(inst, st)
    by_mean = _grouping(st, mean, 2.0 * mean, compiled)
    # combine max with two robots: a step costs at least either robot's path,
    # so weight one robot 1 and the other 0 (solo moves of the other are free)
    two = inst.combine is Combine.MAX and inst.n_robots == 2 and st.pairs_ok
    by_one = _grouping(st, 0.0, 1.0, compiled, share=by_mean) if two else None
    if compiled:
        from ..core import CDeliveryBound

        term: Callable[[State], float] = CDeliveryBound(
            n_obj, inst.n_sites, masses, allowed, ends, phi, mean, by_mean, by_one
        )
        return term

    def h_del(s: State) -> float:
        """``h_del(s)``: the larger of the two weightings of the robots, at least 0."""
        obj_site = s.obj_site
        load: dict[int, int] = {}
        required: set[int] = set()
        for o in range(n_obj):
            x = obj_site[o]
            load[x] = load.get(x, 0) + masses[o]
            if o in allowed and x not in ends:
                required.add(x)
        if not required:
            return 0.0
        bundles = tuple((x, load[x]) for x in sorted(required))
        f = by_mean(bundles)
        if f == INF:
            return INF
        v = f - mean * sum(phi[p] for p in s.robot_pos)
        if by_one is not None:
            # the plan costs at least the path of the robot nearest E (weight 1)
            u = by_one(bundles) - min(phi[p] for p in s.robot_pos)
            if u > v:
                v = u
        return v if v > 0.0 else 0.0

    return h_del


#: The compiled part holds masses and capacities as 64-bit integers.
_INT64_ROOM = 2**62


def _compiled_applies(inst: Instance, st: _Setting) -> bool:
    """Whether the compiled per-state part is built and the instance fits it."""
    from ..core import COMPILED

    return COMPILED and sum(inst.mass_units) + abs(st.cmax) < _INT64_ROOM


def _grouping(
    st: _Setting, a_s: float, a_p: float, compiled: bool = False, share: Callable[[Leaves], float] | None = None
) -> Callable[[Leaves], float]:
    """``F`` with solo moves charged ``a_s w`` and pair moves ``a_p κ`` (fresh memo tables; compiled or Python;
    compiled, its memo table shared with the compiled grouping ``share``, if given)."""
    if compiled:
        from ..core import CGroupPrice, CPartition

        # the group prices in C too: the same enumeration as _group_price's (equal values)
        c_price = CGroupPrice(
            st.hubs, st.w, st.phi, st.near, st.c1, st.c2, a_s, a_p, st.inst.perimeter, check, _PARTITIONS, _PERMUTATIONS
        )
        partition: Callable[[Leaves], float] = CPartition(
            c_price, st.cmax, MAX_MEMO, check, st.inst.n_sites, st.inst.n_objects, sum(st.inst.mass_units), share
        )
        return partition
    tree = _tree_costs(st, a_s, a_p)
    price = _group_price(st, a_s, a_p, tree, _pair_entry(st, a_p, tree))
    return _partition(st, price)


#: what the compiled group prices enumerate, in the reference's order: ``set_partitions(range(n), k)`` of a
#: group's ``n`` (at most three) leaves into ``k`` blocks, and the orders of ``k`` skim sites
_PARTITIONS = {n: {k: set_partitions(tuple(range(n)), k) for k in range(1, n + 1)} for n in range(1, 4)}
_PERMUTATIONS = {k: list(itertools.permutations(range(k))) for k in range(1, 4)}


def _tree_costs(st: _Setting, a_s: float, a_p: float) -> Callable[[Leaves, bool], list[float]]:
    """:func:`tree` under the charges ``a_s``, ``a_p``, with its memo table."""
    hubs, w, c1 = st.hubs, st.w, st.c1
    trees: dict[tuple[Leaves, bool], list[float]] = {}

    def tree(leaves: Leaves, heavy_alone: bool) -> list[float]:
        """The charged cost of the cheapest arborescence from ``leaves`` to each hub (index in ``hubs``).

        A leaf's moves are charged ``a_s w``, or ``a_p w`` for a leaf no solo
        robot can tow when ``heavy_alone`` (its group has at most two bundles,
        so a pair carrying it with another of them is the group's entry
        unit). A merged bundle no solo robot can tow moves alone with a pair
        (with the rest of its group it would be the entry unit): ``a_p w``.
        """
        key = (leaves, heavy_alone)
        got = trees.get(key)
        if got is not None:
            return got
        if len(leaves) == 1:
            x, mass = leaves[0]
            coef = a_p if (heavy_alone and mass > c1) else a_s
            row = w[x]
            got = [coef * row[v] for v in hubs]
        else:
            # merge[u]: the leaves split in two subtrees meeting at hub u
            merge = [INF] * len(hubs)
            first, rest = leaves[0], leaves[1:]
            for r in range(len(rest)):
                for part in itertools.combinations(rest, r):
                    left_t = tree((first, *part), heavy_alone)
                    right_t = tree(tuple(x for x in rest if x not in part), heavy_alone)
                    for i in range(len(hubs)):
                        v = left_t[i] + right_t[i]
                        if v < merge[i]:
                            merge[i] = v
            coef = a_s if sum(m for _, m in leaves) <= c1 else a_p
            got = [min(merge[i] + coef * w[u][v] for i, u in enumerate(hubs)) for v in hubs]
        trees[key] = got
        return got

    return tree


def _pair_entry(
    st: _Setting, a_p: float, tree: Callable[[Leaves, bool], list[float]]
) -> Callable[[Leaves], float]:
    """:func:`pair_entry` under the pair charge ``a_p``, over the forests of ``tree``."""
    inst, phi, near, hub_index, hubs = st.inst, st.phi, st.near, st.hub_index, st.hubs

    def pair_entry(leaves: Leaves) -> float:
        """Cheapest forest into the sites ``S`` of a pair's entry unit (anchor ``a``) plus that unit's charge.

        The anchor is any hub with ``S`` within reach, the hull taken over
        ``S ∪ {a}``: the entry of a larger group this one is part of (the
        bound is made monotone in the group, :func:`price`) also fits.
        """
        heavy_alone = len(leaves) <= 2
        best_v = INF
        partitions: dict[int, list[list[Leaves]]] = {}  # by block count: the same at every hub
        for a in hubs:
            check()
            base = a_p * 2.0 * phi[a]
            if base >= best_v:
                continue
            spots = [a, *near[a]]
            for k in range(1, len(leaves) + 1):
                if k not in partitions:
                    partitions[k] = set_partitions(leaves, k)
                parts = partitions[k]
                for S in itertools.combinations(spots, k):
                    hull = inst.perimeter(S if a in S else (a, *S)) if k > 1 or S[0] != a else 0.0
                    entry = base + a_p * hull
                    if entry >= best_v:
                        continue
                    for part in parts:
                        for order in itertools.permutations(S):
                            v = entry + sum(
                                tree(block, heavy_alone)[hub_index[f]] for block, f in zip(part, order, strict=True)
                            )
                            if v < best_v:
                                best_v = v
        return best_v

    return pair_entry


def _group_price(
    st: _Setting,
    a_s: float,
    a_p: float,
    tree: Callable[[Leaves, bool], list[float]],
    pair_entry: Callable[[Leaves], float],
) -> Callable[[Leaves], float]:
    """:func:`price` under the charges ``a_s``, ``a_p``, with its memo table."""
    phi, hubs, c1, c2 = st.phi, st.hubs, st.c1, st.c2
    prices: dict[Leaves, float] = {}

    def price(leaves: Leaves) -> float:
        """``LB(G)`` of a group of bundles ``leaves``, made monotone: at least every sub-group's."""
        got = prices.get(leaves)
        if got is not None:
            return got
        mass = sum(m for _, m in leaves)
        got = INF
        if mass <= c1:
            # a solo robot can tow the group, merged into one bundle at a hub
            t = tree(leaves, len(leaves) <= 2)
            got = min(t[i] + a_s * 2.0 * phi[v] for i, v in enumerate(hubs))
        if mass <= c2:
            if len(leaves) == 1 and mass > c1:
                # every move of this bundle is a pair's, charged a_p w
                got = a_p * 2.0 * phi[leaves[0][0]]
            else:
                got = min(got, pair_entry(leaves))
        if len(leaves) > 1 and got < INF:
            for j in range(len(leaves)):
                sub = price(leaves[:j] + leaves[j + 1 :])
                if sub > got:
                    got = sub
        prices[leaves] = got
        return got

    return price


def _partition(st: _Setting, price: Callable[[Leaves], float]) -> Callable[[Leaves], float]:
    """:func:`partition` over the group prices ``price``, with its bounded memo table."""
    cmax = st.cmax
    best: dict[Leaves, float] = {}

    def partition(bundles: Leaves) -> float:
        """``F``: the cheapest grouping of ``bundles`` ((site, mass), sorted by site)."""
        if not bundles:
            return 0.0
        got = best.get(bundles)
        if got is not None:
            return got
        check()
        first, rest = bundles[0], bundles[1:]
        got = INF
        for r in range(3):
            for part in itertools.combinations(range(len(rest)), r):
                mass = first[1] + sum(rest[i][1] for i in part)
                if mass > cmax:
                    continue
                p = price((first, *(rest[i] for i in part)))
                if p >= got:
                    continue
                v = p + partition(tuple(b for i, b in enumerate(rest) if i not in part))
                if v < got:
                    got = v
        if len(best) >= MAX_MEMO:
            best.clear()  # bounded: a long solve meets configurations without end
        best[bundles] = got
        return got

    return partition
