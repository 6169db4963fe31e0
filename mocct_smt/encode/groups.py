"""Delivery groups priced for the encoding's own bound: the load potentials of ``Encoding.remaining_bounds``.

This is the encoding's re-made version of the delivery-group argument
(written apart from the search heuristic's, so that ``smt --bounds static``
shares no code with ``astar``: a flaw in one cannot fool the cross-check of
the other), reduced to what a linear bound needs.

Notation: ``E`` is the union of the sites the goal allows the constrained
objects, ``φ(x) = dist(x, E)``, ``w(x, y) = dist(x, y) + φ(x) − φ(y) ≥ 0``
(``dist`` symmetric, so ``w`` obeys the triangle inequality), ``a_s = 1/m``
under ``combine: max`` (``m`` robots) and ``1`` under ``sum``, ``a_p = 2 a_s``.
A *hub* is a bundle site outside ``E``.

*Charges.* A robot of a unit with anchor ``a``, skim set ``S`` and
destination ``d`` pays ``ℓ ≥ dist(pos, a) + g(S) + dist(a, d) ≥ κ + φ(d) −
φ(pos)`` with ``κ = g(S) + dist(a, d) + φ(a) − φ(d) ≥ 0``. A step costs the
sum of its robots' ``ℓ`` (``sum``) or at least their mean over all ``m``
robots (``max``), and the ``φ`` terms telescope over a plan to at least
``−φ(pos)`` per robot, so a plan costs at least ``Σ_units |u| a_s κ_u −
a_s Σ_r φ(pos_r)``: a solo unit is charged ``a_s κ``, a pair ``a_p κ``.

*Groups.* Each required bundle (a hub holding a constrained object) enters
``E`` in one unit, and bundles never split, so the required bundles fall
into groups by their entry unit, whose mass is at most a capacity. A unit
that carries bundles of a group before its entry carries only that group's
bundles (they merge at its destination), so each unit is charged to one
group. Every object weighs more than a quarter of every capacity (the bound
is built only then), so a group has at most three bundles.

*A group's price* (:meth:`GroupPrices.price`), a lower bound on the charges
of its units:

* before the entry, a move of a bundle from ``x`` to ``y`` is charged at
  least ``a_s w(x, y)`` (a solo unit: ``a_s κ ≥ a_s w(x, y)``; a pair that
  moves one or two bundles of the group: ``a_p κ ≥ a_s (w(x₁, y) + w(x₂, y))``,
  since ``w(x, d) ≤ κ`` for ``x ∈ S`` by the hull, ``g(S) ≥ 2 dist(a, x)``,
  Euclidean). A bundle no solo robot can tow moves only with a pair; with
  another bundle of a group of at most two it would carry the whole group
  (the entry), so before the entry it moves alone, at ``a_p w``. So the
  moves before the entry cost at least the cheapest *forest* of bundle moves
  from the group's sites to the sites where the entry finds them
  (:meth:`GroupPrices.tree`, exact over at most three leaves, merging at
  hubs; ``w``'s triangle inequality makes a direct move the cheapest path);
* the *entry*, the unit that moves the group into ``E``: a solo robot towing
  the merged group from a hub ``v`` to ``d ∈ E`` is charged at least
  ``a_s · 2φ(v)`` (``κ = dist(v, d) + φ(v) ≥ 2 φ(v)``); a pair
  anchored at ``a`` with skim set ``S`` (within its reach of ``a``) at least
  ``a_p (g(S ∪ {a}) + 2 φ(a))`` (``κ = g + dist(a, d) + φ(a)`` with
  ``d ∈ E``; the hull only grows with ``S``, so a skim set holding other
  bundles too is charged no less);
  an entry anchored in ``E`` holds at most two of the group's bundles and is
  charged at least ``a_p g``, no less than merging them at a hub and
  entering from there would be charged (``φ(x) ≤ dist(x, a)``);
* a single bundle no solo robot can tow: ``a_p · 2 φ(x)``;
* the price is made monotone: at least every sub-group's (dropping a bundle
  from a group's plan leaves a plan of the smaller group that costs no more).

*Potentials.* :func:`load_potentials` finds numbers ``P(x, λ) ≥ 0`` for each
hub ``x`` and bundle mass ``λ``, non-decreasing in ``λ``, with ``Σ_{b ∈ G}
P(b) ≤ price(G)`` for every possible group ``G`` (at most three hubs, total
mass at most the largest capacity): a linear program (HiGHS), best at the
initial state. Then in any state, over the best grouping of its required
bundles, ``Σ_x P(x, load(x)) ≤ Σ_G price(G)``, and the plan from there costs
at least ``Σ_x P(x, load_x) − a_s Σ_r φ(pos_r)``: a bound that is linear in
threshold literals of the loads and in the robots' positions. (The load
counts the constrained objects only: a group's price is monotone in its
bundles' masses. A bundle heavier than every capacity never moves: the
state has no plan, and any bound holds.)
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Mapping
from dataclasses import dataclass, field

from ..deadline import check
from ..model import Combine, Instance
from ..partitions import set_partitions

__all__ = ["GroupPrices", "group_prices", "load_potentials"]

INF = math.inf
#: most hubs and most distinct bundle masses for which the potentials are built
MAX_HUBS = 16
MAX_LOADS = 6

Leaves = tuple[tuple[int, int], ...]  # (hub, mass) of a group's bundles, sorted


@dataclass
class GroupPrices:
    """The prices of delivery groups of one instance (module docstring), with their memo tables."""

    inst: Instance
    phi: Mapping[int, float]
    hubs: list[int]
    near: dict[int, list[int]]
    c1: int
    c2: int
    cmax: int
    a_s: float
    _hub_index: dict[int, int] = field(default_factory=dict)
    _trees: dict[Leaves, list[float]] = field(default_factory=dict)
    _prices: dict[Leaves, float] = field(default_factory=dict)

    def __post_init__(self) -> None:
        self._hub_index = {v: i for i, v in enumerate(self.hubs)}

    @property
    def a_p(self) -> float:
        """The pair charge: both robots of a pair pay the unit's path."""
        return 2.0 * self.a_s

    def w(self, x: int, y: int) -> float:
        """The reduced length of a move from ``x`` to ``y``."""
        return self.inst.dist[x][y] + self.phi[x] - self.phi[y]

    def tree(self, leaves: Leaves) -> list[float]:
        """The cheapest charged forest merging ``leaves`` into one bundle at each hub (by index in ``hubs``)."""
        got = self._trees.get(leaves)
        if got is not None:
            return got
        heavy_alone = len(leaves) <= 2
        if len(leaves) == 1:
            x, mass = leaves[0]
            coef = self.a_p if (heavy_alone and mass > self.c1) else self.a_s
            got = [coef * self.w(x, v) for v in self.hubs]
        else:
            meet = [INF] * len(self.hubs)
            first, rest = leaves[0], leaves[1:]
            for r in range(len(rest)):
                for part in itertools.combinations(rest, r):
                    left = self.tree((first, *part))
                    right = self.tree(tuple(b for b in rest if b not in part))
                    meet = [min(m, lv + rv) for m, lv, rv in zip(meet, left, right, strict=True)]
            coef = self.a_s if sum(m for _, m in leaves) <= self.c1 else self.a_p
            got = [min(meet[i] + coef * self.w(u, v) for i, u in enumerate(self.hubs)) for v in self.hubs]
        self._trees[leaves] = got
        return got

    def _forest_into(self, blocks: list[Leaves], spots: tuple[int, ...]) -> float:
        """The cheapest forest taking each block to a distinct spot of ``spots`` (all blocks, all spots)."""
        index = self._hub_index
        best = INF
        for order in itertools.permutations(spots):
            v = sum(self.tree(b)[index[f]] for b, f in zip(blocks, order, strict=True))
            best = min(best, v)
        return best

    def pair_entry(self, leaves: Leaves) -> float:
        """The cheapest pair entry of the group: forest into a skim set ``S`` anchored at a hub, plus its charge."""
        best = INF
        partitions = {k: set_partitions(leaves, k) for k in range(1, len(leaves) + 1)}
        for a in self.hubs:
            check()
            base = self.a_p * 2.0 * self.phi[a]
            if base >= best:
                continue
            spots = [a, *self.near[a]]
            for k in range(1, len(leaves) + 1):
                for S in itertools.combinations(spots, k):
                    hull = self.inst.perimeter(S if a in S else (a, *S)) if (k > 1 or S[0] != a) else 0.0
                    entry = base + self.a_p * hull
                    if entry >= best:
                        continue
                    for blocks in partitions[k]:
                        best = min(best, entry + self._forest_into(blocks, S))
        return best

    def price(self, leaves: Leaves) -> float:
        """A lower bound on the charges of the units that deliver the group ``leaves``, monotone in the group."""
        got = self._prices.get(leaves)
        if got is not None:
            return got
        mass = sum(m for _, m in leaves)
        got = INF
        if mass <= self.c1:
            t = self.tree(leaves)
            got = min(t[i] + self.a_s * 2.0 * self.phi[v] for i, v in enumerate(self.hubs))
        if mass <= self.c2:
            if len(leaves) == 1 and mass > self.c1:
                got = self.a_p * 2.0 * self.phi[leaves[0][0]]
            else:
                got = min(got, self.pair_entry(leaves))
        if len(leaves) > 1 and got < INF:
            for j in range(len(leaves)):
                got = max(got, self.price(leaves[:j] + leaves[j + 1 :]))
        self._prices[leaves] = got
        return got


def group_prices(inst: Instance, ends: frozenset[int], phi: Mapping[int, float]) -> GroupPrices | None:
    """The group prices of ``inst`` for the ends ``E`` and ``φ``, or None where the argument does not apply.

    It applies when some unit can move an object, ``dist`` is symmetric and
    finite (checked by the caller through ``φ``), every object weighs more
    than a quarter of every capacity, and at most :data:`MAX_HUBS` hubs exist.
    The caller checks the hull inequality (Euclidean, or no skimming).
    """
    pairs_ok = inst.mode.allows_pairs and inst.n_robots >= 2
    c1 = max(inst.solo_capacity_units) if inst.mode.allows_solo else -1
    c2 = inst.pair_capacity_units if pairs_ok else -1
    cmax = max(c1, c2)
    masses = inst.mass_units
    if not masses or cmax < 0 or 4 * min(masses) <= cmax or inst.n_robots == 0:
        return None
    hubs = [x for x in inst.bundle_sites if x not in ends]
    if not hubs or len(hubs) > MAX_HUBS or any(math.isinf(phi[x]) for x in hubs):
        return None
    reach = 0.0
    if pairs_ok and inst.can_skim:
        reach = max(inst.reach(r, q) for r in range(inst.n_robots) for q in range(r + 1, inst.n_robots))
    d = inst.dist
    near = {a: [b for b in hubs if b != a and d[a][b] <= reach] for a in hubs}
    a_s = 1.0 / inst.n_robots if inst.combine is Combine.MAX else 1.0
    return GroupPrices(inst, phi, hubs, near, c1, c2, cmax, a_s)


def _loads(masses: list[int], cmax: int) -> list[int]:
    """Every bundle mass of at most three objects that some unit can carry, sorted."""
    out: set[int] = set()
    for k in (1, 2, 3):
        for combo in itertools.combinations(masses, k):
            if sum(combo) <= cmax:
                out.add(sum(combo))
    return sorted(out)


def load_potentials(
    prices: GroupPrices, constrained: list[int], weights: Mapping[tuple[int, int], float] | None
) -> dict[tuple[int, int], float] | None:
    """Potentials ``P(hub, load)`` whose sum over any grouping is at most the groups' prices (module docstring).

    Parameters
    ----------
    prices
        The group prices.
    constrained
        The objects the goal constrains (their masses make the loads).
    weights
        What the linear program maximises, by ``(hub, load)``, plus a little
        for every pair (the initial loads, to make the potentials best at the
        initial state); None: every pair alike.

    Returns
    -------
    dict or None
        ``{(hub, load): P}`` with every group constraint checked exactly
        after the solve (scaled down if the solver's tolerance broke one), or
        None when there are too many loads or the program fails.
    """
    from scipy.optimize import linprog

    masses = [prices.inst.mass_units[o] for o in constrained]
    loads = _loads(masses, prices.cmax)
    if not loads or len(loads) > MAX_LOADS:
        return None
    keys = [(x, m) for x in prices.hubs for m in loads]
    col = {k: i for i, k in enumerate(keys)}
    rows: list[tuple[list[int], float]] = []
    for size in (1, 2, 3):
        for xs in itertools.combinations(prices.hubs, size):
            for ms in itertools.product(loads, repeat=size):
                if sum(ms) > prices.cmax:
                    continue
                p = prices.price(tuple(sorted(zip(xs, ms, strict=True))))
                if p < INF:
                    rows.append(([col[x, m] for x, m in zip(xs, ms, strict=True)], p))
    a_ub = [[0.0] * len(keys) for _ in rows]
    b_ub = [p for _, p in rows]
    for row, (cols, _) in zip(a_ub, rows, strict=True):
        for c in cols:
            row[c] += 1.0
    for x in prices.hubs:  # non-decreasing in the load
        for lo, hi in itertools.pairwise(loads):
            row = [0.0] * len(keys)
            row[col[x, lo]], row[col[x, hi]] = 1.0, -1.0
            a_ub.append(row)
            b_ub.append(0.0)
    objective = [-0.01 if weights is not None else -1.0] * len(keys)
    for key, weight in (weights or {}).items():
        if key in col:
            objective[col[key]] -= weight
    res = linprog(objective, A_ub=a_ub or None, b_ub=b_ub or None, bounds=[(0, None)] * len(keys), method="highs")
    if res.status != 0 or res.x is None:
        return None
    values = [float(v) for v in res.x]
    pot = {k: max(0.0, values[col[k]]) for k in keys}
    return _within_prices(pot, rows, keys)


def _within_prices(
    pot: dict[tuple[int, int], float], rows: list[tuple[list[int], float]], keys: list[tuple[int, int]]
) -> dict[tuple[int, int], float]:
    """``pot`` scaled down until every group constraint holds exactly (the solver's tolerance may break one)."""
    worst = 1.0
    for cols, p in rows:
        total = sum(pot[keys[c]] for c in cols)
        if total > p:
            worst = max(worst, total / p if p > 0 else INF)
    if worst == INF:
        return {k: 0.0 for k in pot}
    factor = (1.0 - 1e-9) / worst
    return {k: v * factor for k, v in pot.items()}

