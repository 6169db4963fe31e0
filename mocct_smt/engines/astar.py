"""The ``astar`` engine: A* over the full step model, with an admissible, consistent heuristic.

The search space and the successors are those of ``exact`` (every unit, skim
set and destination of :func:`mocct_smt.steps.successors`), on the shared core
(:func:`.search.best_first`, canonical keys collapsing interchangeable
robots). Only the order of expansion differs: ``f = g + h`` with the
heuristic below, so the first goal popped is optimal within the horizon.

The heuristic
-------------
``h(s) = max(h_req(s), h_step(s))``, or ``inf`` for a provable dead end.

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
from collections.abc import Callable, Iterator
from dataclasses import dataclass

from ..goals import Node, Op, ground
from ..model import Combine, Instance, Mode
from ..plan import SolveResult
from ..steps import State, Step, successors
from .base import EngineOptions
from .search import SearchLimits, best_first, canonical_key

__all__ = [
    "SiteRequirements",
    "astar_heuristic",
    "run",
    "site_requirements",
    "solve_astar",
    "steps_lower_bound",
]

INF = math.inf


@dataclass(frozen=True)
class SiteRequirements:
    """Necessary conditions of a goal on where objects end.

    Attributes
    ----------
    impossible
        The goal is unsatisfiable (its necessary conditions contradict).
    allowed
        ``allowed[o]``: the sites object ``o`` may end at in any goal state;
        objects not listed are unconstrained.
    """

    impossible: bool
    allowed: dict[int, frozenset[int]]


# A condition: None = impossible; else a mapping object -> allowed sites
# (objects absent are unconstrained).
_Cond = dict[int, frozenset[int]] | None


def _and(conds: list[_Cond]) -> _Cond:
    out: dict[int, frozenset[int]] = {}
    for c in conds:
        if c is None:
            return None
        for o, sites in c.items():
            out[o] = out[o] & sites if o in out else sites
    if any(not sites for sites in out.values()):
        return None
    return out


def _or(conds: list[_Cond]) -> _Cond:
    live = [c for c in conds if c is not None]
    if not live:
        return None
    out = dict(live[0])
    for c in live[1:]:
        out = {o: out[o] | c[o] for o in out if o in c}
    return out


def site_requirements(inst: Instance) -> SiteRequirements:
    """Read the grounded goal of ``inst`` for per-object site requirements.

    Parameters
    ----------
    inst
        The instance.

    Returns
    -------
    SiteRequirements
        Sound necessary conditions (see the module docstring).
    """
    grounded = ground(inst.goal, [o.id for o in inst.objects], {o.id: o.tags for o in inst.objects})
    universe = frozenset(inst.bundle_sites)
    obj_index = inst.object_index
    site_index = inst.site_index

    def pos(node: Node) -> _Cond:
        """Necessary conditions of ``node`` holding."""
        op = node.op
        if op is Op.TRUE:
            return {}
        if op is Op.FALSE:
            return None
        if op is Op.AT:
            return {obj_index[node.args[0].name]: frozenset({site_index[node.name]})}
        if op is Op.AND:
            return _and([pos(a) for a in node.args])
        if op is Op.OR:
            return _or([pos(a) for a in node.args])
        if op is Op.NOT:
            return neg(node.args[0])
        if op is Op.IMPLIES:
            return _or([neg(node.args[0]), pos(node.args[1])])
        return {}  # comparisons and the rest: no per-object information

    def neg(node: Node) -> _Cond:
        """Necessary conditions of ``node`` failing."""
        op = node.op
        if op is Op.TRUE:
            return None
        if op is Op.FALSE:
            return {}
        if op is Op.AT:
            return {obj_index[node.args[0].name]: universe - {site_index[node.name]}}
        if op is Op.AND:
            return _or([neg(a) for a in node.args])
        if op is Op.OR:
            return _and([neg(a) for a in node.args])
        if op is Op.NOT:
            return pos(node.args[0])
        if op is Op.IMPLIES:
            return _and([pos(node.args[0]), neg(node.args[1])])
        return {}

    cond = pos(grounded)
    if cond is None:
        return SiteRequirements(True, {})
    return SiteRequirements(False, {o: s for o, s in cond.items() if s != universe})


def _euclidean(inst: Instance) -> bool:
    """Whether hull perimeters and ``dist`` obey the triangle inequality together."""
    if inst.coords is None:
        return True  # no skim set has two sites
    c = inst.coords
    return all(
        math.isclose(inst.dist[a][b], math.dist(c[a], c[b]), rel_tol=1e-9, abs_tol=1e-9)
        for a in range(inst.n_sites)
        for b in range(inst.n_sites)
    )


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
    caps = []
    if inst.mode.allows_solo:
        caps += [r.solo_capacity for r in inst.robots]
    if inst.mode.allows_pairs and inst.n_robots >= 2:
        caps.append(inst.pair_capacity)
    max_cap = max(caps) if caps else -INF
    # cheapest way from each site to each object's allowed sites
    to_allowed: dict[int, tuple[float, ...]] = {
        o: tuple(min(d[x][a] for a in sites) for x in range(n_sites))
        for o, sites in req.allowed.items()
    }
    allowed = {o: req.allowed[o] for o in to_allowed}
    use_req = _euclidean(inst)
    # cheapest first move out of each site
    leave = tuple(
        min((d[a][b] for b in bundle_sites if b != a), default=INF) for a in range(n_sites)
    )
    goal_test = inst.goal_test
    masses = inst.masses

    def h(s: State) -> float:
        if req.impossible:
            return INF
        obj_site = s.obj_site
        if goal_test(obj_site):
            return 0.0
        load: dict[int, float] = {}
        for o, x in enumerate(obj_site):
            load[x] = load.get(x, 0.0) + masses[o]
        best = 0.0
        robot_pos = s.robot_pos
        for o, sites in allowed.items():
            x = obj_site[o]
            if x in sites:
                continue
            if load[x] > max_cap:
                return INF
            if use_req:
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
        return k * max(best, step)

    return h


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
        if not _euclidean(inst):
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


def solve_astar(inst: Instance, limits: SearchLimits | None = None) -> SolveResult:
    """Solve ``inst`` optimally by A* with :func:`astar_heuristic`.

    Parameters
    ----------
    inst
        The instance (its horizon bounds the steps).
    limits
        Time and node limits.

    Returns
    -------
    SolveResult
        ``optimal``, ``infeasible``, or at a limit ``feasible``/``unknown``
        (with the smallest open ``f`` as lower bound).
    """

    def succ(state: State) -> Iterator[tuple[State, float, Step]]:
        for nxt, (cost, step) in successors(inst, state).items():
            yield nxt, cost, step

    return best_first(
        inst,
        succ,
        astar_heuristic(inst),
        engine="astar",
        proves_optimality=True,
        limits=limits,
        key=canonical_key(inst),
        steps_needed=steps_lower_bound(inst),
    )


def run(inst: Instance, opts: EngineOptions) -> SolveResult:
    """Registry entry: :func:`solve_astar` with the common options."""
    return solve_astar(inst, SearchLimits(opts.time_limit, opts.max_expanded))
