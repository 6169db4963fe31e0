"""The delivery-group bound: a lower bound that sees capacities, merges and the way back.

The other terms of the ``astar`` heuristic (:mod:`.astar`) look at one
object or at the robots' walks, so they miss what makes MOCCT plans
expensive: a solo robot tows one bundle at a time (``C1``), so every far
object costs a trip out *and* back, and a pair only saves when it skims a
bundle of several objects, which first have to be gathered. On the paper's
Figure 5 instances the old heuristic gave 40–50 % of the optimum at the
root. This bound gives about 90 %.

Notation
--------
``E`` is the union of the sites the goal allows the constrained objects
(:func:`.astar.site_requirements`), ``φ(x) = dist(x, E)``, and
``w(x, y) = dist(x, y) + φ(x) − φ(y) ≥ 0`` the *reduced length* of a move
from ``x`` to ``y``. ``w`` obeys the triangle inequality (it is ``dist``
plus a telescoping term). ``a_s = 1/m`` under ``combine: max`` with ``m``
robots and ``1`` under ``sum``; ``a_p = 2 a_s``.

The bound
---------
``h_del(s) = max(0, F(s) − a_s · Σ_ρ φ(pos(ρ)))``, where ``F`` is the
cheapest partition of the *required* bundles (sites outside ``E`` holding a
constrained object) into *delivery groups* of total mass at most a capacity,
each priced by ``LB(G)`` below.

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

*A group's price* ``LB(G)``. Before the entry, the group's bundles travel
and merge along a tree. A solo move ``x → y`` is charged ``a_s w(x, y)``; a
pair move is charged ``a_p κ ≥ a_p w(x, y)`` for every ``x ∈ S`` (the hull
of ``S`` has perimeter ``g ≥ 2 dist(a, x)``, Euclidean), hence at least
``a_s (w(x₁, y) + w(x₂, y))`` when it carries two bundles; a move carrying
all of the group's bundles is priced below as an entry. So the moves before
the entry cost at least ``a_s`` times the cheapest Steiner arborescence in
``w`` from the group's sites to the bundles' last sites (merges at bundle
sites outside ``E``, exact Dreyfus–Wagner over at most three leaves). The
entry from anchor ``a`` costs ``a_s κ ≥ a_s · 2 φ(a)`` (solo: the group is
one bundle at ``a``) or ``a_p (g + 2 φ(a))`` (pair). For a pair, the at most
three last sites ``s_f`` of ``S`` satisfy ``Σ_f dist(s_f, a) ≤ g`` and
``w(y, s_f) ≥ w(y, a) − 2 dist(s_f, a)``, so ``a_p g`` pays for extending
every branch to ``a``. Hence::

    LB(G) = min_a  a_s · T(G, a) + c(G) · 2 φ(a)

with ``T(G, a)`` the tree from ``G``'s sites to root ``a`` and ``c(G) = a_s``
when a solo robot can tow the group's mass, else ``a_p``. A single bundle
no solo robot can tow moves only with pairs, each charged ``a_p w``, so its
price is ``a_p · 2 φ(x)``. Any plan from ``s`` costs at least
``Σ_G LB(G) − a_s Σ_ρ φ(pos(ρ))`` for its own grouping, hence at least
``h_del(s)``.

*Consistent.* A step of cost ``c`` from ``s`` to ``s'``: take the best
grouping of ``s'`` and its trees. An entry unit of the step is a group of
``s`` whose price is at most its charge (anchor ``a``, star tree). A unit
moving bundles to ``d ∉ E`` extends the tree of the group holding ``d`` in
``s'`` by its moved bundles' edges into ``d``, each within the unit's
charge as above (a unit moving three bundles: the tree through ``a`` and
``d``, within ``a_p (g + w(a, d))``). Bundles that became required in the
step only raise ``F(s')`` (``F`` is monotone in the set of bundles). The
robots' term changes by exactly the telescoping part of the step's charges.
So ``h_del(s) ≤ c + h_del(s')``.

Where it applies: some object is constrained, ``dist`` is symmetric, hull
perimeters obey the triangle inequality with ``dist`` (Euclidean, or no two
sites can be skimmed together), every object weighs more than a quarter of
every capacity, and at most :data:`MAX_HUBS` sites lie outside ``E``
(the trees cost ``O(sites²)`` per group). With more than :data:`MAX_EXACT`
required bundles the partition is bounded from below by pricing each bundle
at its cheapest share ``LB(G) / |G|`` of a group containing it.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Callable

from ..model import Combine, Instance
from ..steps import State

__all__ = ["MAX_EXACT", "MAX_HUBS", "delivery_bound"]

INF = math.inf

#: most sites outside ``E`` for which the bound is built
MAX_HUBS = 40
#: most required bundles for which the partition is exact
MAX_EXACT = 12


def _symmetric(d: tuple[tuple[float, ...], ...]) -> bool:
    n = len(d)
    return all(math.isclose(d[i][j], d[j][i], rel_tol=1e-9, abs_tol=1e-9) for i in range(n) for j in range(i))


def delivery_bound(inst: Instance) -> Callable[[State], float] | None:
    """The delivery-group bound ``h_del`` of the module docstring, or None where it does not apply.

    Parameters
    ----------
    inst
        The instance.

    Returns
    -------
    Callable or None
        ``h_del(state)``: an admissible, consistent lower bound on the cost
        of any plan from ``state`` to a goal.
    """
    from .astar import _euclidean, site_requirements  # the shared goal reading

    req = site_requirements(inst)
    if req.impossible or not req.allowed or inst.n_robots == 0:
        return None
    d = inst.dist
    if not _symmetric(d) or any(math.isinf(v) for row in d for v in row):
        return None
    pairs_ok = inst.mode.allows_pairs and inst.n_robots >= 2
    solo_ok = inst.mode.allows_solo
    if pairs_ok and inst.can_skim and not _euclidean(inst):
        return None
    c1 = max(inst.solo_capacity_units) if solo_ok else -1
    c2 = inst.pair_capacity_units if pairs_ok else -1
    cmax = max(c1, c2)
    masses = inst.mass_units
    if cmax < 0 or 4 * min(masses) <= cmax:
        return None
    ends = frozenset().union(*req.allowed.values())
    n = inst.n_sites
    phi = [min(d[x][e] for e in ends) for x in range(n)]
    hubs = [x for x in inst.bundle_sites if x not in ends]
    if len(hubs) > MAX_HUBS:
        return None
    w = [[d[x][y] + phi[x] - phi[y] for y in range(n)] for x in range(n)]
    a_s = 1.0 / inst.n_robots if inst.combine is Combine.MAX else 1.0
    a_p = 2.0 * a_s
    allowed = req.allowed
    n_obj = len(masses)

    Leaves = tuple[tuple[int, int], ...]  # (site, mass) of a group's bundles, sorted
    trees: dict[Leaves, list[float]] = {}

    def tree(leaves: Leaves) -> list[float]:
        """The charged cost of the cheapest arborescence from ``leaves`` to each hub (index in ``hubs``).

        A leaf's moves are charged ``a_s w``; a merged bundle no solo robot can
        tow moves alone with a pair (with the rest of its group it would be
        the group's entry unit), charged ``a_p w``.
        """
        got = trees.get(leaves)
        if got is not None:
            return got
        if len(leaves) == 1:
            row = w[leaves[0][0]]
            got = [a_s * row[v] for v in hubs]
        else:
            # merge[u]: the leaves split in two subtrees meeting at hub u
            merge = [INF] * len(hubs)
            first, rest = leaves[0], leaves[1:]
            for r in range(len(rest)):
                for part in itertools.combinations(rest, r):
                    left_t = tree((first, *part))
                    right_t = tree(tuple(x for x in rest if x not in part))
                    for i in range(len(hubs)):
                        v = left_t[i] + right_t[i]
                        if v < merge[i]:
                            merge[i] = v
            coef = a_s if sum(m for _, m in leaves) <= c1 else a_p
            got = [min(merge[i] + coef * w[u][v] for i, u in enumerate(hubs)) for v in hubs]
        trees[leaves] = got
        return got

    # the hubs within a pair's reach of each hub (the candidates for a skim set with that anchor)
    reach = 0.0
    if pairs_ok:
        reach = max(inst.reach(r, q) for r in range(inst.n_robots) for q in range(r + 1, inst.n_robots))
    hub_index = {v: i for i, v in enumerate(hubs)}
    near = {
        a: [b for b in hubs if b != a and inst.can_skim and d[a][b] <= reach] for a in hubs
    }
    prices: dict[Leaves, float] = {}

    def blocks(leaves: Leaves, k: int) -> list[list[Leaves]]:
        """The partitions of ``leaves`` into ``k`` non-empty blocks (each block sorted)."""
        if k == 1:
            return [[leaves]]
        out: list[list[tuple[int, ...]]] = []
        for labels in itertools.product(range(k), repeat=len(leaves)):
            if len(set(labels)) != k or labels[0] != 0:
                continue
            # canonical: block i first appears before block i + 1
            firsts = [labels.index(i) for i in range(k)]
            if firsts != sorted(firsts):
                continue
            out.append([tuple(x for x, lab in zip(leaves, labels) if lab == i) for i in range(k)])
        return out

    def pair_entry(leaves: Leaves) -> float:
        """Cheapest forest into a skim set ``S`` (anchor ``a``) plus the pair's entry from ``S``."""
        best_v = INF
        for a in hubs:
            base = a_p * 2.0 * phi[a]
            if base >= best_v:
                continue
            others = near[a]
            for k in range(1, len(leaves) + 1):
                for extra in itertools.combinations(others, k - 1):
                    S = (a, *extra)
                    entry = base + a_p * inst.perimeter(S)
                    if entry >= best_v:
                        continue
                    for part in blocks(leaves, k):
                        for order in itertools.permutations(S):
                            v = entry + sum(
                                tree(block)[hub_index[f]] for block, f in zip(part, order)
                            )
                            if v < best_v:
                                best_v = v
        return best_v

    def price(leaves: Leaves) -> float:
        """``LB(G)`` of a group of bundles ``leaves``."""
        got = prices.get(leaves)
        if got is not None:
            return got
        mass = sum(m for _, m in leaves)
        got = INF
        if mass <= c1:
            # a solo robot tows the group, merged into one bundle at a
            t = tree(leaves)
            got = min(t[i] + a_s * 2.0 * phi[v] for i, v in enumerate(hubs))
        if mass <= c2:
            if len(leaves) == 1 and mass > c1:
                # every move of this bundle is a pair's, charged a_p w
                got = a_p * 2.0 * phi[leaves[0][0]]
            elif got > 0.0:
                got = min(got, pair_entry(leaves))
        prices[leaves] = got
        return got

    best: dict[tuple[tuple[int, int], ...], float] = {}

    def partition(bundles: tuple[tuple[int, int], ...]) -> float:
        """``F``: the cheapest grouping of ``bundles`` ((site, mass), sorted by site)."""
        if not bundles:
            return 0.0
        got = best.get(bundles)
        if got is not None:
            return got
        (x, mx), rest = bundles[0], bundles[1:]
        got = INF
        for r in range(3):
            for part in itertools.combinations(range(len(rest)), r):
                mass = mx + sum(rest[i][1] for i in part)
                if mass > cmax:
                    continue
                p = price(((x, mx), *(rest[i] for i in part)))
                if p >= got:
                    continue
                left = tuple(b for i, b in enumerate(rest) if i not in part)
                v = p + partition(left)
                if v < got:
                    got = v
        best[bundles] = got
        return got

    def shares(bundles: tuple[tuple[int, int], ...]) -> float:
        """A lower bound on ``F``: each bundle at its cheapest share of a group."""
        total = 0.0
        for j, (x, mx) in enumerate(bundles):
            others = bundles[:j] + bundles[j + 1 :]
            cheapest = INF
            for r in range(3):
                for part in itertools.combinations(others, r):
                    mass = mx + sum(b[1] for b in part)
                    if mass > cmax:
                        continue
                    v = price(tuple(sorted(((x, mx), *part)))) / (r + 1)
                    if v < cheapest:
                        cheapest = v
            total += cheapest
        return total

    def h_del(s: State) -> float:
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
        f = partition(bundles) if len(bundles) <= MAX_EXACT else shares(bundles)
        if f == INF:
            return INF
        v = f - a_s * sum(phi[p] for p in s.robot_pos)
        return v if v > 0.0 else 0.0

    return h_del
