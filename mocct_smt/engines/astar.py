"""The ``astar`` engine: A* over the full step model, with an admissible, consistent heuristic.

The search space and the successors are those of ``exact`` (every unit, skim
set and destination of :func:`mocct_smt.steps.successors`), on the shared core
(:func:`.search.best_first`, canonical keys collapsing interchangeable
robots). Only the order of expansion differs: ``f = g + h`` with the
heuristic below, so the first goal popped is optimal within the horizon.

The heuristic
-------------
``h(s) = max(k · max(h_req(s), h_step(s)), h_pair(s), h_walk(s), h_count(s), h_del(s))``,
or ``inf`` for a provable dead end. ``h_del`` is the delivery-group bound of
:mod:`.delivery` (capacities, merges and the way back), argued there; it is
the strongest term on the paper's Figure 5 setting. ``h`` is cached on the
objects' sites and the multiset of the robots' positions, the only parts of
a state any term reads. A maximum of admissible, consistent functions is
admissible and consistent, so each term is argued on its own below.

*Requirements from the goal.* The grounded goal
(:func:`mocct_smt.goals.ground`) is read, with polarity, for necessary
conditions of the form "object o ends at one of the sites ``A_o``"
(:func:`site_requirements`): ``at(o, X)`` gives ``{X}``, ``!at(o, X)`` every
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

*Robots' walks* (``h_walk``, :func:`walk_bound`). ``X(s)``: the sites
holding an object outside its ``A_o``; each must be a source of some later
operation. A robot's path ℓ in a step is at least a walk, in the metric
closure ``D`` of ``dist`` (``D ≤ dist``), from its position through every
source it moves to the destination: ``pos → s → d`` for a solo unit;
``pos → a → (tour of S) → a → d`` for a pair, because a skim set of at most
three sites lies on its hull, so ``g(S)`` is a closed tour through ``S``
(hence ``h_walk`` is used only when no four sites fit in ``C2``, i.e. every
object is heavier than ``C2/4``, and ``dist`` is Euclidean, or nobody
skims). Over the plan, robot ρ's walks chain into one walk ``W_ρ`` from
``pos(ρ)``, whose length is at most the total ``L_ρ`` of its paths. Every
site of ``X(s)`` lies on some ``W_ρ``; with two robots, a site only a pair
can move lies on both. When every object is constrained, every robot
acting in the last step ends in ``E = ∪ A_o``. Under ``combine: max`` every
step costs at least each acting robot's path, so the plan costs at least
``max_ρ L_ρ``; under ``sum``, exactly ``Σ_ρ L_ρ``. So ``h_walk`` is the
minimum, over the ways to split ``X(s)`` among the robots (and to choose one
robot that ends in ``E``), of ``max`` (or ``Σ``) of the shortest walks
(Held-Karp over the sites, memoised) from each robot through its share,
shortcut by the triangle inequality of ``D``. Consistent: after a step of
cost ``c``, a split for ``s'`` extends to one for ``s`` by giving each
source moved in the step to a robot of its unit; that robot's walk in the
step (``≤ ℓ_ρ ≤ c``, or its share of ``c`` under ``sum``) followed by its
walk for ``s'`` visits its share for ``s``. Only used with at most three
robots (the splits number ``m^|X|``). Its cost is exponential in ``|X|``:
it gets a budget (a cap on the subsets, a share of the time left at its
first state) and beyond it a polynomial fallback, the same bound over a
fixed family of small site groups, admissible and consistent too
(:class:`WalkBound`).

*Goal counts* (``h_count``, :class:`CountBound`). Goals such as F3
(``0 < num(G2) < num(G1) & ...``) give ``h_req`` nothing. The goal is a
function of the count matrix ``v[k, x]`` (objects of class ``k`` at each site
``x`` the goal names): objects of one tag set and mass that the goal never
names are interchangeable for it (quantifiers, ``count`` and ``num`` are
symmetric in them), and so are the sites it never names. ``V``, the
matrices where the goal holds, is enumerated once on representatives.
Every goal state has some ``v ∈ V``; reaching it from ``s`` takes at least
``d = v[k, x] − cur[k, x]`` distinct class-``k`` objects arriving at ``x`` and
``e = cur[k, x] − v[k, x]`` leaving it. An object arriving at ``x`` from ``y``
costs the plan at least ``c_o(x) = min_ρ dist(pos(ρ), y) + dist(y, x)``
(the argument of ``h_o``: its hops chain from ``y`` to ``x`` after its first
robot reaches ``y``); one leaving ``y`` at least ``min_ρ dist(pos(ρ), y) +
leave(y)`` (the argument of ``h_step``). So the plan costs at least the
``d``-th smallest arrival cost and the ``e``-th smallest leave cost of every
``(k, x)``, and ``h_count(s) = min_{v ∈ V} max_{(k, x)}`` of those.
Consistent: after a step of cost ``c`` from ``s`` to ``s'``, for the same
``v`` the objects counted at ``s'`` cost at most ``c`` more at ``s``
(consistency of ``c_o`` and of the leave cost), and the objects that arrive
at (leave) ``x`` in the step, which make up the difference between the
demands at ``s`` and ``s'``, cost at most ``c`` at ``s``. Used when ``h_req`` is
(the triangle inequality) and ``V`` is small, and not when the grounded goal
is a conjunction of ``at(o, X)`` atoms: then every demand is one object's
arrival at its one allowed site, which ``h_req`` already charges.

*The last step* (:meth:`CountBound.last_step`, on intermediate nodes of a
plan's last step, :func:`last_step_bound`). The goal must hold after the
step, so every arrival and departure above happens in this step, in one
hop, by a unit still to commit (committed robots act once per step), and
not from a destination of the step (a destination is never a source). The
same bound with only the undecided robots approaching, and objects at the
step's destinations fixed, bounds the largest path of the remaining units
(``inf``: no completion reaches the goal); the shared core combines it with
the partial step's cost as it does ``h(s_p)`` (:mod:`.search`).
tests/engines/test_decomposition.py checks it by brute force.

*Steps still needed* (:func:`steps_lower_bound`, used to drop nodes that
cannot finish within the horizon). Take sites holding objects that must
still move, pairwise farther apart than twice the largest pair reach (any two
distinct sites when no pair can skim). A unit moves the bundles of one skim
set, whose sites all lie within reach of its anchor, so the first moves of
these objects are distinct operations; a step has at most ``m`` units (``m``
robots; ``m // 2`` in ``pair-only`` mode). Hence at least
``ceil(|F| / units)`` steps remain, ``F`` any such set (found greedily).

*Dead ends* (``h = inf``). Bundles never split; a bundle heavier than every
unit's capacity never moves again. If it holds an object that must still
move, or the goal is false and no bundle can move at all, no plan exists.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from typing import Any

from ..deadline import active, check, current
from ..errors import DeadlineReached
from ..goals import Op
from ..model import Combine, Instance, Mode
from ..plan import SolveResult
from ..steps import State
from .base import EngineOptions
from .delivery import delivery_bound
from .requirements import SiteRequirements, euclidean, only_at_atoms, site_requirements
from .search import (
    SearchLimits,
    best_first,
    canonical_key,
    decompose_option,
    decomposed,
    full_successors,
    search_limits,
    stopped_early,
)

__all__ = [
    "SiteRequirements",
    "astar_heuristic",
    "run",
    "site_requirements",
    "solve_astar",
    "steps_lower_bound",
    "walk_bound",
    "WalkBound",
]

INF = math.inf
#: Most heuristic values kept (about 200 bytes each); the cache starts over when full.
_H_CACHE_SIZE = 1_000_000


def astar_heuristic(inst: Instance) -> Callable[[State], float]:
    """The admissible, consistent heuristic of the module docstring.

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
    req = site_requirements(inst)
    d = inst.dist
    n_sites = inst.n_sites
    bundle_sites = inst.bundle_sites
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
    # cheapest first move out of each site
    leave = tuple(
        min((d[a][b] for b in bundle_sites if b != a), default=INF) for a in range(n_sites)
    )
    goal_test = inst.goal_test
    masses = inst.mass_units
    walk = walk_bound(inst)
    deliver = delivery_bound(inst)
    combine_max = inst.combine is Combine.MAX
    two_robots = inst.mode.allows_pairs and inst.n_robots >= 2
    # heaviest bundle a solo robot can tow (none in pair-only mode)
    max_solo = max(inst.solo_capacity_units) if inst.mode.allows_solo else -1

    counts = count_bound(inst)
    h_count = counts.h if counts is not None else None
    if h_count is not None and use_req and only_at_atoms(inst):
        # a conjunction of at(o, X): every count bound is an arrival at the
        # object's one allowed site, which h_req already charges
        h_count = None
    # h reads the robots' positions only as a multiset (every term takes a
    # minimum, a sorted order or a sum over them), and never their partners
    cache: dict[tuple[tuple[int, ...], tuple[int, ...]], float] = {}

    def h(s: State) -> float:
        key = (s.obj_site, tuple(sorted(s.robot_pos)))
        v = cache.get(key)
        if v is None:
            if len(cache) >= _H_CACHE_SIZE:
                cache.clear()  # bounded: smt's propagator asks for states without end
            v = cache[key] = h_uncached(s)
        return v

    def h_uncached(s: State) -> float:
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
        step = INF
        for a, m in load.items():
            if m > max_cap:
                continue
            la = leave[a]
            for p in robot_pos:
                v = d[p][a] + la
                if v < step:
                    step = v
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

    return h


class CountBound:
    """The goal-count bound ``h_count`` of the module docstring, and its last-step form.

    Built by :func:`count_bound`. The goal is read as a function of the
    *count matrix* ``v[k, x]``: how many objects of class ``k`` stand at each
    site ``x`` the goal names (objects of one class, same tags and mass and
    never named by the goal, are interchangeable for it; sites it never names
    are interchangeable too). ``V``, the matrices where the goal holds, is
    enumerated once. For a state and a matrix ``v``: at a named site ``x``, at
    least ``d = v[k, x] - cur[k, x]`` objects of class ``k`` must arrive and at
    least ``e = cur[k, x] - v[k, x]`` must leave. An object ``o`` at ``y``
    arriving at ``x`` costs every plan at least
    ``c_o(x) = min_ρ dist(pos(ρ), y) + dist(y, x)`` (the argument of ``h_o``);
    one leaving ``y`` at least ``min_ρ dist(pos(ρ), y) + leave(y)`` (that of
    ``h_step``). So the plan costs at least the ``d``-th smallest ``c_o(x)``
    over class-``k`` objects not at ``x``, and the ``e``-th smallest leave cost
    over those at ``x`` (``inf`` when too few exist); ``cost(s, v)`` is the
    largest of these over ``(k, x)``, and ``h_count(s) = min_{v ∈ V} cost(s, v)``.
    """

    def __init__(
        self,
        inst: Instance,
        classes: list[int],
        named: list[int],
        matrices: list[tuple[int, ...]],
    ) -> None:
        self.inst = inst
        self.cls = tuple(classes)
        self.n_classes = max(classes) + 1
        self.named = tuple(named)
        self.V = matrices
        d = inst.dist
        bundle_sites = inst.bundle_sites
        self.leave = tuple(min((d[a][b] for b in bundle_sites if b != a), default=INF) for a in range(inst.n_sites))
        self.d = d
        # per site y: its column offset and distance to each named site
        self.to_named = tuple(tuple(d[y][x] for x in named) for y in range(inst.n_sites))
        self.named_col = tuple(named.index(y) if y in named else -1 for y in range(inst.n_sites))

    def _cost(self, s: State, robots: list[int], blocked: int) -> float:
        """``min_v cost(s, v)``, the approaching robots being ``robots``; objects at ``blocked`` sites cannot move."""
        check()
        d = self.d
        pos = [s.robot_pos[r] for r in robots]
        nn = len(self.named)
        ncol = self.n_classes * nn
        arrive: list[list[float]] = [[] for _ in range(ncol)]
        leave_c: list[list[float]] = [[] for _ in range(ncol)]
        cur = [0] * ncol
        approach: dict[int, float] = {}
        cls = self.cls
        to_named = self.to_named
        named_col = self.named_col
        leave = self.leave
        for o, y in enumerate(s.obj_site):
            a = approach.get(y)
            if a is None:
                a = INF if (blocked >> y & 1 or not pos) else min([d[p][y] for p in pos])
                approach[y] = a
            base = cls[o] * nn
            here = named_col[y]
            for j, dist_x in enumerate(to_named[y]):
                if j == here:
                    cur[base + j] += 1
                    leave_c[base + j].append(a + leave[y])
                else:
                    arrive[base + j].append(a + dist_x)
        for lst in arrive:
            lst.sort()
        for lst in leave_c:
            lst.sort()
        best = INF
        for v in self.V:
            worst = 0.0
            for c in range(ncol):
                diff = v[c] - cur[c]
                if diff > 0:
                    lst = arrive[c]
                    val = lst[diff - 1] if diff <= len(lst) else INF
                elif diff < 0:
                    lst = leave_c[c]
                    val = lst[-diff - 1] if -diff <= len(lst) else INF
                else:
                    continue
                if val > worst:
                    worst = val
                    if worst >= best:
                        break
            if worst < best:
                best = worst
                if best == 0.0:
                    break
        return best

    def h(self, s: State) -> float:
        """``h_count(s)`` (every robot may approach)."""
        return self._cost(s, list(range(self.inst.n_robots)), 0)

    def last_step(self, s: State, undecided: int, blocked: int) -> float:
        """A bound on any completion of a partial step that must reach the goal.

        ``s`` is the state with the committed units applied, ``undecided`` the
        robots still to decide, ``blocked`` the step's destinations so far.
        Every object that must still arrive at or leave a named site moves in
        this step, in one hop, by an undecided robot, and not from a
        destination of the step (a destination is never a source): so the
        same bound with only the undecided robots approaching and objects at
        ``blocked`` sites fixed bounds the remaining units' largest path
        (``inf``: no completion reaches the goal).
        """
        robots = [r for r in range(self.inst.n_robots) if undecided >> r & 1]
        return self._cost(s, robots, blocked)


def count_bound(inst: Instance, max_matrices: int = 20000, max_goal_matrices: int = 2000) -> CountBound | None:
    """The :class:`CountBound` of ``inst``, or None where it does not apply.

    It applies when hull perimeters and ``dist`` obey the triangle inequality
    together (as ``h_req``), the count matrices number at most
    ``max_matrices`` and those satisfying the goal at most
    ``max_goal_matrices`` (each state scans them).
    """
    from itertools import product

    if not euclidean(inst):
        return None
    named_ids: set[str] = set()
    named_objects: set[str] = set()
    stack = [inst.goal]
    while stack:
        node = stack.pop()
        if node.op in (Op.AT, Op.NUM, Op.MASS):
            named_ids.add(str(node.name))
        if node.op is Op.OBJ:
            named_objects.add(str(node.name))
        stack.extend(node.args)
    site_index = inst.site_index
    named = sorted(site_index[x] for x in named_ids if x in site_index)
    if not named:
        return None
    keys: dict[tuple[Any, ...], int] = {}
    classes = []
    for o in inst.objects:
        kind = (tuple(sorted(o.tags)), o.exact_mass, o.id if o.id in named_objects else None)
        classes.append(keys.setdefault(kind, len(keys)))
    K = len(keys)
    sizes = [classes.count(k) for k in range(K)]
    spare = [x for x in inst.bundle_sites if x not in named]
    nn = len(named)

    def splits(total: int) -> list[tuple[int, ...]]:
        """Ways to put ``total`` objects on the named sites (the rest elsewhere, if a spare site exists)."""
        out = []
        for combo in product(range(total + 1), repeat=nn):
            t = sum(combo)
            if t == total or (t < total and spare):
                out.append(combo)
        return out

    per_class = [splits(n) for n in sizes]
    count = 1
    for p in per_class:
        count *= len(p)
        if count > max_matrices:
            return None
    members = [[o for o in range(inst.n_objects) if classes[o] == k] for k in range(K)]
    goal_test = inst.goal_test
    matrices = []
    for choice in product(*per_class):
        check()
        sites = [spare[0] if spare else named[0]] * inst.n_objects
        for k, combo in enumerate(choice):
            it = iter(members[k])
            for j, c in enumerate(combo):
                for _ in range(c):
                    sites[next(it)] = named[j]
        if goal_test(tuple(sites)):
            matrices.append(tuple(c for combo in choice for c in combo))
            if len(matrices) > max_goal_matrices:
                return None
    return CountBound(inst, classes, named, matrices)


def _metric_closure(dist: tuple[tuple[float, ...], ...]) -> list[list[float]]:
    """Shortest-path distances over ``dist`` (Floyd-Warshall, one site at a time under the deadline): never above ``dist``."""
    import numpy as np

    d = np.array(dist, dtype=float)
    for k in range(len(d)):
        check()
        np.minimum(d, d[:, k, None] + d[None, k, :], out=d)
    return [list(map(float, row)) for row in d]


def walk_bound(inst: Instance) -> Callable[[State], float] | None:
    """The robots' walks bound ``h_walk`` of the module docstring, or None where it does not apply.

    Parameters
    ----------
    inst
        The instance.

    Returns
    -------
    Callable or None
        ``h_walk(state)`` (a :class:`WalkBound`); None when a skim set may
        hold four or more sites (its hull need not pass through them), when
        hull perimeters and ``dist`` disagree, or when the robots' partitions
        would be too many to enumerate (more than 3 robots).
    """
    req = site_requirements(inst)
    if req.impossible or not req.allowed:
        return None
    m = inst.n_robots
    if m == 0 or m > 3:
        return None
    if inst.mode.allows_pairs and inst.can_skim and m >= 2:
        # a skim set of at most three sites lies on its hull, so g(S) is a
        # closed tour through S; that needs every site to hold mass > C2 / 4
        min_mass = min(inst.mass_units)
        if not (4 * min_mass > inst.pair_capacity_units and euclidean(inst)):
            return None
    return WalkBound(inst, req.allowed)


#: The exact walk bound is used only if a state's walks through ``q`` sites
#: (``q`` the constrained objects, the most sites a state can have to visit)
#: need at most this many Held-Karp entries (``q · 2^q``) and robot splits (``m^q``).
WALK_MAX_SUBSETS = 200_000
#: Share of the time left (at most :data:`WALK_SHARE_CAP` seconds) that the
#: exact bound may take at its first state; past it, the fallback is used.
WALK_SHARE = 0.1
WALK_SHARE_CAP = 5.0
#: Sites per group of the fallback, by number of robots (a group costs ``k · 2^k`` entries and ``m^k`` splits).
WALK_GROUP = {1: 10, 2: 8, 3: 5}
#: Most groups of the fallback (the farthest clusters first).
WALK_MAX_GROUPS = 16


class _OverBudget(Exception):
    """The exact walk bound's first state took more than its budget."""


class WalkBound:
    """``h_walk`` (module docstring): exact Held-Karp within a budget, else a fixed family of site groups.

    *Exact.* ``h_walk(s)`` is the least, over the splits of ``X(s)`` among
    the robots, of the ``max`` (or ``Σ``) of their shortest walks. Its cost
    is exponential in ``|X(s)|``, so it is used only when
    :data:`WALK_MAX_SUBSETS` allows it for every state (``|X(s)|`` is at most
    the number of constrained objects) and its first state is computed within
    :data:`WALK_SHARE` of the time left (and at most
    :data:`WALK_MAX_SUBSETS` entries).

    *Fallback* (otherwise, decided before any value is returned, so the
    search sees one function). A family ``Y_1, …, Y_r`` of site groups of at
    most ``k`` sites (:data:`WALK_GROUP`), fixed when the bound is built
    (farthest-first clusters of the bundle sites, :meth:`_groups`), and
    ``h_fb(s) = max_i W_s(Y_i ∩ X(s))``, where ``W_s(Z)`` is the exact bound
    with ``Z`` as the sites to visit (and the sites of ``Z`` only a pair can
    move as the shared ones). Each term costs ``O(k · 2^k + m^k)`` per
    state, so ``h_fb`` is linear in the sites.

    *Admissible.* Walks that visit every site of ``X(s)`` visit every site
    of ``Y_i ∩ X(s)``, and a walk through a superset is at least as long as
    the shortest walk through the subset (shortcut it, triangle inequality
    of ``D``); so ``W_s(Y_i ∩ X(s)) ≤ W_s(X(s)) ≤`` the cost of every plan.

    *Consistent.* Take a step of cost ``c`` from ``s`` to ``s'``. A site of
    ``X(s)`` that is not a source of the step keeps its misplaced object, so
    ``Y_i ∩ X(s) ⊆ (Y_i ∩ X(s')) ∪ M`` with ``M`` the step's sources; a
    shared site that does not move stays shared (bundles only gain mass).
    The exact bound's consistency argument (module docstring) extends a
    split for ``s'`` of ``Z' = Y_i ∩ X(s')`` into one for ``s`` of
    ``Z' ∪ M`` within ``c``, so
    ``W_s(Y_i ∩ X(s)) ≤ W_s(Z' ∪ M) ≤ c + W_{s'}(Z') ≤ c + h_fb(s')``, and a
    maximum of consistent functions is consistent. The family is fixed:
    choosing it by state would break this. tests/engines/test_walk_bound.py
    checks ``h_fb ≤ h_walk`` exactly, ``h_fb ≤`` the optimum from ``exact``,
    and consistency on every step, on random small instances.
    """

    def __init__(self, inst: Instance, allowed: dict[int, frozenset[int]], *, exact: bool | None = None) -> None:
        self.allowed = allowed
        m = inst.n_robots
        q = len(allowed)
        fits = q * 2**q <= WALK_MAX_SUBSETS and m**q <= WALK_MAX_SUBSETS
        #: None: undecided (exact, on trial at the first state); True: exact; False: the fallback
        self.exact: bool | None = (None if fits else False) if exact is None else exact
        # the closure even of Euclidean distances: a sum of two legs may round below the direct one
        self.D = _metric_closure(inst.dist)
        D = self.D
        # every object constrained: the plan's last step ends in the union of the A_o
        self.to_end: tuple[float, ...] | None = None
        if len(allowed) == inst.n_objects:
            ends = frozenset().union(*allowed.values())
            self.to_end = tuple(min(D[x][e] for e in ends) for x in range(inst.n_sites))
        self.combine_max = inst.combine is Combine.MAX
        # with two robots the only pair is both of them: a bundle no solo
        # robot can tow is visited by both
        self.max_solo = max(inst.solo_capacity_units) if inst.mode.allows_solo else -1
        self.both_heavy = m == 2
        self.masses = inst.mass_units
        self.groups = self._groups(inst, WALK_GROUP[m])
        self.paths: dict[tuple[int, int, bool], float] = {}
        self.memo: dict[tuple[int, int, tuple[int, ...]], float] = {}
        self._budget: tuple[int, float] | None = None  # (entries left, perf_counter instant) on trial
        self._ticks = 0

    def _groups(self, inst: Instance, k: int) -> tuple[int, ...]:
        """The fallback's fixed family: farthest-first clusters of ``k`` bundle sites, as bitmasks."""
        D = self.D
        sites = list(inst.bundle_sites)
        starts = {r.start for r in inst.robots}
        far = self.to_end or tuple(min(D[p][x] for p in starts) for x in range(inst.n_sites))
        left = sorted(sites, key=lambda x: (-far[x], x))
        out: list[int] = []
        while left and len(out) < WALK_MAX_GROUPS:
            check()
            seed = left[0]
            near = sorted(left, key=lambda y: (D[seed][y], y))[:k]
            out.append(sum(1 << x for x in near))
            left = [x for x in left if x not in near]
        return tuple(out)

    def _spend(self) -> None:
        """Count one unit of work: ask the deadline now and then; on trial, past its budget, raise :class:`_OverBudget`."""
        self._ticks += 1
        if not self._ticks & 1023:
            check()
        if self._budget is None:
            return
        n, until = self._budget
        self._budget = (n - 1, until)
        if n <= 0 or (not n & 255 and time.perf_counter() > until):
            raise _OverBudget

    def path(self, cur: int, mask: int, end: bool) -> float:
        """Shortest walk from ``cur`` through the sites of ``mask`` (then to an end site)."""
        if mask == 0:
            return self.to_end[cur] if (end and self.to_end is not None) else 0.0
        key = (cur, mask, end)
        v = self.paths.get(key)
        if v is None:
            self._spend()
            v = INF
            row = self.D[cur]
            rest = mask
            while rest:
                bit = rest & -rest
                rest ^= bit
                x = bit.bit_length() - 1
                c = row[x] + self.path(x, mask ^ bit, end)
                if c < v:
                    v = c
            self.paths[key] = v
        return v

    def split(self, pos: tuple[int, ...], j: int, mask: int, need_end: bool, shared: int) -> float:
        """Best split of ``mask`` among robots ``j..``, one of them ending (if ``need_end``).

        Every robot also visits the sites of ``shared``.
        """
        p = pos[j]
        if j == len(pos) - 1:
            return self.path(p, mask | shared, need_end)
        best = INF
        sub = mask
        while True:
            self._spend()
            rest = mask ^ sub
            for e in (True, False) if need_end else (False,):
                a = self.path(p, sub | shared, e)
                if a >= best and self.combine_max:
                    continue
                b = self.split(pos, j + 1, rest, need_end and not e, shared)
                v = max(a, b) if self.combine_max else a + b
                if v < best:
                    best = v
            if sub == 0:
                break
            sub = (sub - 1) & mask
        return best

    def _walks(self, mask: int, shared: int, pos: tuple[int, ...]) -> float:
        """The exact bound with ``mask`` the sites to visit, ``shared`` those both robots visit."""
        if mask == 0:
            return 0.0
        return self.split(pos, 0, mask & ~shared, self.to_end is not None, shared)

    def value(self, mask: int, shared: int, pos: tuple[int, ...]) -> float:
        """``h_walk`` of the sites ``mask`` (exact or fallback, as decided)."""
        if self.exact is None:
            share = current().share(WALK_SHARE, WALK_SHARE_CAP).at
            self._budget = (WALK_MAX_SUBSETS, INF if share is None else share)
            try:
                v = self._walks(mask, shared, pos)
            except _OverBudget:
                self.exact = False
                self.paths.clear()
            else:
                self.exact = True
                return v
            finally:
                self._budget = None
        if self.exact:
            return self._walks(mask, shared, pos)
        best = 0.0
        for g in self.groups:
            v = self._walks(mask & g, shared & g, pos)
            if v > best:
                best = v
        return best

    def __call__(self, s: State) -> float:
        obj_site = s.obj_site
        mask = 0
        for o, sites in self.allowed.items():
            x = obj_site[o]
            if x not in sites:
                mask |= 1 << x
        if mask == 0:
            return 0.0
        shared = 0
        if self.both_heavy:
            load: dict[int, int] = {}
            for o, x in enumerate(obj_site):
                load[x] = load.get(x, 0) + self.masses[o]
            for x, w in load.items():
                if w > self.max_solo and mask >> x & 1:
                    shared |= 1 << x
        # the bound is symmetric in the robots: key on the sorted positions
        pos = tuple(sorted(s.robot_pos))
        key = (mask, shared, pos)
        v = self.memo.get(key)
        if v is None:
            if len(self.memo) >= _H_CACHE_SIZE:
                self.memo.clear()
            if len(self.paths) >= _H_CACHE_SIZE:
                self.paths.clear()
            v = self.memo[key] = self.value(mask, shared, pos)
        return v


def steps_lower_bound(inst: Instance) -> Callable[[State], int]:
    """A lower bound on the steps any plan from a state takes (module docstring).

    Parameters
    ----------
    inst
        The instance.

    Returns
    -------
    Callable
        ``need(state)``: at least this many steps remain before a goal state.
    """
    req = site_requirements(inst)
    d = inst.dist
    units = inst.n_robots if inst.mode.allows_solo else inst.n_robots // 2
    sep = 0.0
    if inst.mode.allows_pairs and inst.can_skim and inst.n_robots >= 2:
        sep = 2.0 * max(
            inst.reach(r, q) for r in range(inst.n_robots) for q in range(r + 1, inst.n_robots)
        )
        if not euclidean(inst):
            sep = INF  # reach and dist need not obey one triangle inequality
    allowed = req.allowed
    goal_test = inst.goal_test

    def need(s: State) -> int:
        if goal_test(s.obj_site):
            return 0
        sites = sorted({s.obj_site[o] for o, ok in allowed.items() if s.obj_site[o] not in ok})
        picked: list[int] = []
        for x in sites:
            if all(d[x][y] > sep and d[y][x] > sep for y in picked):
                picked.append(x)
        if units == 0:
            return 0 if not picked else inst.horizon + 1
        return max(1, -(-len(picked) // units))

    return need


def last_step_bound(inst: Instance) -> Callable[[State, int, int], float] | None:
    """The bound on intermediate nodes of a plan's last step (:meth:`CountBound.last_step`), if it applies."""
    counts = count_bound(inst)
    if counts is None or site_requirements(inst).impossible:
        return None
    return counts.last_step


def solve_astar(
    inst: Instance, limits: SearchLimits | None = None, decompose: bool = True, upper_bound: float | None = None
) -> SolveResult:
    """Solve ``inst`` optimally by A* with :func:`astar_heuristic`.

    Parameters
    ----------
    inst
        The instance (its horizon bounds the steps).
    limits
        Time, node and memory limits.
    decompose
        Build steps robot by robot (operator decomposition, with the
        intermediate-node f of :mod:`.search`); ``False``: the joint product
        of the units' options.

    Returns
    -------
    SolveResult
        ``optimal``, ``infeasible``, or at a limit ``feasible``/``unknown``
        (with the smallest open ``f`` as lower bound).
    """
    limits = limits or SearchLimits()
    start = time.perf_counter()
    # building the heuristic (a metric closure, count matrices) is under the deadline too
    with active(limits.guard()):
        try:
            succ = decomposed(inst, last_step=last_step_bound(inst)) if decompose else full_successors(
                inst, limits.deadline()
            )
            h = astar_heuristic(inst)
            need = steps_lower_bound(inst)
        except DeadlineReached as exc:
            return stopped_early(inst, "astar", exc.reason, start)
        except KeyboardInterrupt:
            return stopped_early(inst, "astar", "interrupted", start)
        return best_first(
            inst, succ, h, engine="astar", proves_optimality=True, limits=limits,
            key=canonical_key(inst), steps_needed=need, upper_bound=upper_bound,
        )


def run(inst: Instance, opts: EngineOptions) -> SolveResult:
    """Registry entry: :func:`solve_astar` with the common options (``decompose``, ``upper_bound``)."""
    ub = opts.extra.get("upper_bound")
    return solve_astar(
        inst, search_limits(opts), decompose=decompose_option(opts), upper_bound=None if ub is None else float(ub)
    )
