"""The step model's admissible, consistent heuristic: every cost bound of the search engines, combined.

``h(s) = max(k · max(h_req(s), h_step(s)), h_pair(s), h_walk(s), h_count(s), h_del(s))``,
or ``inf`` for a provable dead end. ``h_walk`` is the robots' walks bound
(:mod:`.walk`), ``h_count`` the goal-count bound (:mod:`.count`) and
``h_del`` the delivery-group bound (:mod:`.delivery`: capacities, merges and
the way back; the strongest term on the paper's Figure 5 setting), each
argued in its module; the terms computed here are argued below. ``h`` is
cached on the objects' sites and the multiset of the robots' positions, the
only parts of a state any term reads. A maximum of admissible, consistent
functions is admissible and consistent, so each term is argued on its own.
``astar`` searches with it; ``smt`` (through its propagator and its step
prices, :mod:`.prices`) and ``lns`` (its lower bound and its repairs) use it too.

*Requirements from the goal.* The grounded goal
(:func:`mocct_smt.goals.ground`) is read, with polarity, for necessary
conditions of the form "object o ends at one of the sites ``A_o``"
(:func:`.requirements.site_requirements`, argued there): ``at(o, X)`` gives ``{X}``, ``!at(o, X)`` every
other bundle site, a conjunction intersects, a disjunction unites (a child
that constrains nothing makes the union unconstrained), ``->`` is ``!a | b``;
comparisons, counts and masses constrain nothing (sound: "no information").
``false`` makes the goal unsatisfiable (``h = inf``). Hence every goal state
puts each constrained object at a site of its ``A_o``.

For an object ``o`` at site ``x`` outside ``A_o``::

    h_o(s) = min_ρ dist(pos(ρ), x) + min_{a ∈ A_o} dist(x, a)

and ``h_req = k · max_o h_o`` with ``k = 2`` under ``combine: sum`` in
``pair-only`` mode (both robots of every unit pay the same path) and ``k = 1``
otherwise.

*Why it is admissible.* Every robot ρ of a unit pays
``ℓ(ρ) = dist(pos, a) + g(S) + dist(a, d) + overheads``; every step costs at
least ``ℓ(ρ)`` of each robot acting in it (``max``, or ``sum`` of
non-negative terms; ``2ℓ`` for a pair under ``sum``). If the bundle of site
``x ∈ S`` is moved, then ``ℓ(ρ) ≥ dist(pos, x) + dist(x, d)``: for
``x = a`` immediately, and for ``x ≠ a`` because the hull of ``S`` contains
``a`` and ``x``, so ``g(S) ≥ 2·dist(a, x)``, and the triangle inequality
gives ``dist(pos, a) + dist(a, x) ≥ dist(pos, x)`` and
``dist(x, a) + dist(a, d) ≥ dist(x, d)``. Object ``o`` must travel, in hops
of distinct steps (bundles do not chain within a step), from ``x`` to a site
of ``A_o``; the robot ρ of its first hop first travels, in earlier steps
where it acts, from where it is now to ``x``. These steps are distinct, each
costs at least the leg it contributes, and the legs chain (triangle
inequality) from ``pos(ρ)`` to ``x`` to ``A_o``. So any plan from ``s`` costs
at least ``h_o(s)``, and at least their maximum.

*Why it is consistent.* Take a step of cost ``c`` from ``s`` to ``s'``. If
``o`` does not move, the robot ρ' minimising ``h_o(s')`` either did not act
(same position) or paid ``c ≥ dist(pos(ρ'), pos'(ρ'))``, so
``h_o(s) ≤ c + h_o(s')``. If ``o`` hops from ``x`` to ``y`` with robot ρ,
``h_o(s) ≤ dist(pos(ρ), x) + dist(x, y) + dist(y, A_o) ≤ c + h_o(s')``. A
maximum of consistent functions is consistent.

The argument needs the triangle inequality between hull perimeters and
``dist``, which holds when ``dist`` is Euclidean or no skim set has two sites
(no coordinates). With coordinates *and* a travel-cost matrix that is not
Euclidean, ``h_req`` is switched off.

*One more step.* While the goal is false at least one step is needed, and
any step costs at least ``ℓ`` of one of its robots, which is at least
``h_step(s) = k · min_{ρ, a} (dist(pos(ρ), a) + min_{d ≠ a} dist(a, d))`` over
non-empty sites ``a`` some unit could move. Since ``h_step(s) ≤ c`` for every
step leaving ``s``, it is admissible and consistent. ``h_step`` is ``0`` at a
goal state, so is ``h``: the fallback where the goal gives nothing.

*Bundles only a pair can move* (``h_pair``). A bundle heavier than every
solo capacity (every bundle in ``pair-only`` mode) moves only with a pair,
on every hop it makes: bundles never split and only gain mass. If it holds
an object ``o`` outside ``A_o`` at site ``x``, the pair ``{ρ, ρ'}`` of its
first hop pays ``ℓ ≥ dist(pos, x) + dist(x, d)`` for *both* robots (as
above), each after travelling from where it is now to ``x``, and the later
hops are again pairs. Hence ``combine: max`` costs at least
``d₂ + dist(x, A_o)``, with ``d₂`` the second-smallest robot distance to
``x`` (the farther robot of the pair is at least that far), and ``sum`` at
least ``d₁ + d₂ + 2·dist(x, A_o)``. Consistent as ``h_o``: a step where the
bundle stays moves each robot by at most ``c`` (order statistics are
1-Lipschitz), and a hop ``x → y`` costs at least ``d₂ + dist(x, y)``.

*Dead ends* (``h = inf``). Bundles never split; a bundle heavier than every
unit's capacity never moves again. If it holds an object that must still
move, or the goal is false and no bundle can move at all, no plan exists.
"""

from __future__ import annotations

import math
from collections.abc import Callable

from ..model import Combine, Instance, Mode
from ..steps import State
from .count import count_bound
from .delivery import delivery_bound
from .requirements import euclidean, only_at_atoms, site_requirements
from .walk import walk_bound

__all__ = ["astar_heuristic"]

INF = math.inf
#: Most heuristic values kept (about 200 bytes each); the cache starts over when full.
_H_CACHE_SIZE = 1_000_000


def astar_heuristic(inst: Instance) -> Callable[[State], float]:
    """The admissible, consistent heuristic of the module docstring (the one ``astar`` searches with).

    Parameters
    ----------
    inst
        The instance.

    Returns
    -------
    Callable
        ``h(state)``: a lower bound on the optimal cost from ``state`` to a
        goal (``inf`` when no plan exists from it).
    """
    h_uncached = _uncached_heuristic(inst)
    # h reads the robots' positions only as a multiset (every term takes a
    # minimum, a sorted order or a sum over them), and never their partners
    cache: dict[tuple[tuple[int, ...], tuple[int, ...]], float] = {}

    def h(s: State) -> float:
        """``h(s)``, cached on the objects' sites and the multiset of the robots' positions."""
        key = (s.obj_site, tuple(sorted(s.robot_pos)))
        v = cache.get(key)
        if v is None:
            if len(cache) >= _H_CACHE_SIZE:
                cache.clear()  # bounded: smt's propagator asks for states without end
            v = cache[key] = h_uncached(s)
        return v

    return h


def _uncached_heuristic(inst: Instance) -> Callable[[State], float]:
    """``h`` without its cache: ``max(k · max(h_req, h_step), h_pair, h_walk, h_count, h_del)``, or inf at a dead end."""
    req = site_requirements(inst)
    d = inst.dist
    n_sites = inst.n_sites
    k = 2.0 if (inst.combine is Combine.SUM and inst.mode is Mode.PAIR_ONLY) else 1.0
    # capacities and loads in the instance's exact integer mass units
    caps: list[int] = []
    if inst.mode.allows_solo:
        caps += inst.solo_capacity_units
    if inst.mode.allows_pairs and inst.n_robots >= 2:
        caps.append(inst.pair_capacity_units)
    max_cap = max(caps) if caps else -1
    # cheapest way from each site to each object's allowed sites
    to_allowed: dict[int, tuple[float, ...]] = {
        o: tuple(min(d[x][a] for a in sites) for x in range(n_sites))
        for o, sites in req.allowed.items()
    }
    allowed = {o: req.allowed[o] for o in to_allowed}
    use_req = euclidean(inst)
    step_term = _step_term(inst, max_cap)
    goal_test = inst.goal_test
    masses = inst.mass_units
    walk = walk_bound(inst)
    deliver = delivery_bound(inst)
    combine_max = inst.combine is Combine.MAX
    two_robots = inst.mode.allows_pairs and inst.n_robots >= 2
    # heaviest bundle a solo robot can tow (none in pair-only mode)
    max_solo = max(inst.solo_capacity_units) if inst.mode.allows_solo else -1
    h_count = _count_term(inst, use_req)

    def h_uncached(s: State) -> float:
        """The maximum of every term at ``s`` (``h_req`` and ``h_pair`` computed here)."""
        if req.impossible:
            return INF
        obj_site = s.obj_site
        if goal_test(obj_site):
            return 0.0
        load: dict[int, int] = {}
        for o, x in enumerate(obj_site):
            load[x] = load.get(x, 0) + masses[o]
        best = 0.0
        pair_best = 0.0
        robot_pos = s.robot_pos
        for o, sites in allowed.items():
            x = obj_site[o]
            if x in sites:
                continue
            if load[x] > max_cap:
                return INF
            if use_req:
                if two_robots and load[x] > max_solo:
                    # only a pair can move this bundle, on every hop it makes
                    d1, d2 = sorted(d[p][x] for p in robot_pos)[:2]
                    w = to_allowed[o][x]
                    v = d2 + w if combine_max else d1 + d2 + 2.0 * w
                    if v > pair_best:
                        pair_best = v
                    approach = d1
                else:
                    approach = min(d[p][x] for p in robot_pos)
                v = approach + to_allowed[o][x]
                if v > best:
                    best = v
        step = step_term(load, robot_pos)
        if step == INF:
            return INF  # nothing can move and the goal is false
        v = max(k * max(best, step), pair_best)
        if h_count is not None:
            w = h_count(s)
            if w > v:
                v = w
        if walk is not None:
            w = walk(s)
            if w > v:
                v = w
        if deliver is not None:
            w = deliver(s)
            if w > v:
                v = w
        return v

    return h_uncached


def _step_term(inst: Instance, max_cap: int) -> Callable[[dict[int, int], tuple[int, ...]], float]:
    """``h_step / k``: the cheapest approach and first move out of a site some unit could move (inf: none)."""
    d = inst.dist
    bundle_sites = inst.bundle_sites
    # cheapest first move out of each site
    leave = tuple(
        min((d[a][b] for b in bundle_sites if b != a), default=INF) for a in range(inst.n_sites)
    )

    def step_term(load: dict[int, int], robot_pos: tuple[int, ...]) -> float:
        """The least ``dist(pos(ρ), a) + leave(a)`` over the robots and the movable bundles' sites ``a``."""
        step = INF
        for a, m in load.items():
            if m > max_cap:
                continue
            la = leave[a]
            for p in robot_pos:
                v = d[p][a] + la
                if v < step:
                    step = v
        return step

    return step_term


def _count_term(inst: Instance, use_req: bool) -> Callable[[State], float] | None:
    """``h_count``, or None where it does not apply or adds nothing to ``h_req``."""
    counts = count_bound(inst)
    h_count = counts.h if counts is not None else None
    if h_count is not None and use_req and only_at_atoms(inst):
        # a conjunction of at(o, X): every count bound is an arrival at the
        # object's one allowed site, which h_req already charges
        h_count = None
    return h_count
