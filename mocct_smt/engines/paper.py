"""The paper's planners: ``basic`` (Algorithm 1) and ``ons`` (Section 5.2).

Both are best-first (A*-style) searches on the shared core
(:func:`.search.best_first`, canonical states collapsing interchangeable
robots) with the paper's heuristic and a pruned successor function; neither
proves optimality, so their plans come back ``feasible``.

Successors (Algorithm 1, lines 12-20)
-------------------------------------
* **Robot settings** (line 12): which pair units act — a set of disjoint pair
  units (pairs already docked, or two solo robots that dock), each of which
  acts — and how many solo operations there are (from 0 to the number of the
  other robots; none in ``pair-only`` mode, no pairs in ``single-only``).
* **Motions** (line 13): a solo motion moves the bundle of one site (mass
  within the largest solo capacity) to a destination; a pair motion moves a
  skim set from an anchor to a destination (mass within C2).
* **Skim sets** (line 14, Figure 4): the in-reach non-empty sites of the
  anchor, in ascending order of distance (ties by site index), are added one
  by one to the basis set ``{anchor}`` *until the capacity C2 is exceeded*
  (the first neighbour that does not fit ends the list; we do not skip it to
  try farther ones — the paper's "until the maximum capacity is exceeded").
  ``basic`` keeps every such prefix; ``ons`` keeps, for each destination,
  only the largest one that can go there ("the maximum sized set of objects
  satisfying constraints": a skim set cannot hold its own destination, and a
  merge must leave a bundle some unit can tow).
* **Assignment** (line 15): for each combination of motions (disjoint
  sources, no destination that is a source), robots are matched to motions by
  the Hungarian method (:func:`scipy.optimize.linear_sum_assignment`): solo
  robots to solo motions (a rectangular matrix: the assignment also picks
  which solo robots act), pair units to pair motions. The matrix entry is the
  unit's path length ℓ (for a pair, ``max`` of its two robots' paths under
  ``combine: max``, their sum under ``sum``); the Hungarian method minimises
  the sum of the entries, as in the paper. A 1-row or 1-column matrix is
  solved by its minimum, which is what the Hungarian method returns. A
  robot that cannot tow a motion's mass gets an infinite entry; an assignment
  using one is dropped. Solo robots of one class at one site are
  interchangeable: settings that differ only by swapping them are enumerated
  once, and where all rows are equal the first k robots take the k motions
  (what any optimal assignment gives, up to the canonical key).
* **Step cost** (line 16): the SPEC's step cost (:func:`mocct_smt.steps.step_cost`:
  the maximum path under ``combine: max``, as in the paper, or the sum).

Heuristic (Section 5.1, end): "the total distance between X_i and goals",
``Σ_i min_j dist(pos(o_i), X_j^G)``; not admissible. Used here counting each
non-empty site once, and 0 where the goal holds (see below).

Choices where the paper is silent
---------------------------------
* **Destinations.** The paper's search trees (Figures 2 and 3) move bundles
  to goals. A motion's destination is a goal site or a site the goal formula
  names (``at(o, X)``, ``num(X)``, ``mass(X)``), or a **merge**: one of the
  two (:data:`MERGE_SITES`) non-empty sites nearest to the motion's anchor
  whose bundle, merged with the moved one, some unit can still tow. The
  paper's model allows merging (Section 3.2,
  ``b_Xj(t+1) = b_Xi(t) ∪ b_Xj(t)``; Algorithm 1's motions are between
  sites), and the optimal plans of the Figure 5 setting often have two solo
  robots gather single objects onto a third for the pair to carry in the
  next step. Measured on the Figure 5 setting (n = 4, 5, 6; 10 seeds each;
  mean ons cost over astar's optimum; ``bench/ons_choices.py``), with the
  per-site heuristic below: no merges 1.045 / 1.143 / 1.105; the nearest
  site 1.011 / 1.008 / 1.031; the two nearest 1.000 / 1.000 / 1.007; every
  non-empty site 1.000 / 1.000 / 1.002, but at n = 10, m = 4 no plan within
  10 s, where two take 0.44 s (median of 4).
  If that space is exhausted without a plan, the search runs again with every
  bundle site as a destination, and, if that fails too, on the full step
  model with the same heuristic (so that ``basic`` and ``ons`` find a plan
  whenever one exists within the horizon); ``stats.tier`` says which space
  produced the plan (1, 2 or 3).
* **The heuristic counts sites, not objects.** The paper's formula sums over
  objects, but on the paper's own search space (distinct initial positions,
  bundles moved only to goals) every non-goal site holds at most one object,
  so it equals the sum over the non-empty sites — the text's "total distance
  between X_i and goals". Once bundles merge off the goals the two differ:
  the per-object sum charges a bundle of k objects k times, so the search
  sees a merge as k times farther from done than it is and steers away from
  exactly the plans that merging is for (with merges and the per-object sum,
  mean cost over the optimum is 1.098 at n = 5 and 1.091 at n = 6, against
  1.000 and 1.007 per site). The per-object reading stays available:
  ``solve(inst, "ons", heuristic="objects")``.
* **The heuristic is 0 where F holds.** F need not ask for every object (F2:
  four of six at the goal), and the bare sum would rank goal nodes by the
  objects they leave behind: on S1 and S2 (``domains/paper/``) that returned
  plans 30% above the optimum; with h = 0 at goal nodes (and, for ons, the
  per-destination prefix) both planners return the paper's plans.
* **Idle robots** are allowed (a setting need not use every robot).
* **Exhaustion** of a pruned space proves nothing (``unknown``); exhaustion
  of the full step model proves infeasibility.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Hashable, Iterator
from typing import Any, NamedTuple

import numpy as np
from scipy.optimize import linear_sum_assignment

from ..goals import Node, Op, ground
from ..model import Combine, Instance
from ..plan import SolveResult, Status
from ..steps import (
    Operation,
    State,
    Step,
    apply_step,
    bundle_masses,
    pair_units,
)
from .base import EngineOptions
from .search import (
    DeadlineReached,
    SearchLimits,
    Successors,
    best_first,
    canonical_key,
    full_successors,
    robot_classes,
)

__all__ = [
    "goal_named_sites",
    "paper_heuristic",
    "paper_successors",
    "run_basic",
    "run_ons",
    "solve_paper",
]

INF = math.inf

#: How many merge destinations a motion has besides the goal sites (see the
#: module docstring, "Destinations").
MERGE_SITES = 2


class _Motion(NamedTuple):
    sources: tuple[int, ...]
    anchor: int
    dest: int
    mass: int  # exact integer mass units (Instance.mass_units)


def goal_named_sites(inst: Instance) -> frozenset[int]:
    """The sites the grounded goal names (in ``at``, ``num`` and ``mass``)."""
    grounded = ground(inst.goal, [o.id for o in inst.objects], {o.id: o.tags for o in inst.objects})
    out: set[int] = set()
    seen: set[int] = set()

    def walk(node: Node) -> None:
        if id(node) in seen:
            return
        seen.add(id(node))
        if node.op in (Op.AT, Op.NUM, Op.MASS):
            out.add(inst.site_index[node.name])
        for a in node.args:
            walk(a)

    walk(grounded)
    return frozenset(out)


def paper_heuristic(inst: Instance, count: str = "sites") -> Callable[[State], float]:
    """The paper's heuristic: the total distance of the bundles to their nearest goals.

    Parameters
    ----------
    inst
        The instance.
    count
        ``"sites"`` (the default): each non-empty site counts once,
        ``Σ_X min_j dist(X, X_j^G)`` over the sites that hold objects;
        ``"objects"``: each object counts, ``Σ_i min_j dist(pos(o_i), X_j^G)``
        (the formula of Section 5.1 read literally). The two agree on every
        state of the paper's own search space (objects on distinct sites,
        moved to goals only); they differ once bundles merge off the goals,
        where the per-object sum charges a merged bundle once per object
        (see the module docstring).

    Returns
    -------
    Callable
        ``h(state)``.
    """
    if count not in ("sites", "objects"):
        raise ValueError(f"heuristic count must be 'sites' or 'objects', not {count!r}")
    d = inst.dist
    nearest = tuple(min(d[x][g] for g in inst.goal_sites) for x in range(inst.n_sites))

    goal_test = inst.goal_test
    # zero at a configuration satisfying F, as an estimate of the cost still
    # to go must be: F need not ask for every object (F2: four of six), and
    # the bare sum would rank goal nodes by the objects they leave behind
    if count == "objects":

        def h_objects(s: State) -> float:
            if goal_test(s.obj_site):
                return 0.0
            return float(sum(nearest[x] for x in s.obj_site))

        return h_objects

    def h_sites(s: State) -> float:
        if goal_test(s.obj_site):
            return 0.0
        return float(sum(nearest[x] for x in set(s.obj_site)))

    return h_sites


def _prefixes(inst: Instance, anchor: int, nonempty: list[int], masses: dict[int, int], reach: float) -> list[tuple[int, ...]]:
    """Skim sets from ``anchor``: prefixes of its in-reach neighbours by distance (Figure 4).

    ``masses`` in exact integer units, compared with ``pair_capacity_units``.
    """
    cap = inst.pair_capacity_units
    total = masses[anchor]
    if total > cap:
        return []
    out: list[tuple[int, ...]] = [(anchor,)]
    if not inst.can_skim:
        return out
    row = inst.dist[anchor]
    near = sorted((row[s], s) for s in nonempty if s != anchor and row[s] <= reach)
    cur = [anchor]
    for _, s in near:
        total += masses[s]
        if total > cap:
            break
        cur.append(s)
        out.append(tuple(sorted(cur)))
    return out


def _matchings(units: list[tuple[int, int]]) -> Iterator[tuple[tuple[int, int], ...]]:
    """Every set of robot-disjoint pair units (including the empty set)."""

    def rec(i: int, used: int, chosen: list[tuple[int, int]]) -> Iterator[tuple[tuple[int, int], ...]]:
        if i == len(units):
            yield tuple(chosen)
            return
        yield from rec(i + 1, used, chosen)
        r, q = units[i]
        if not (used >> r & 1 or used >> q & 1):
            chosen.append(units[i])
            yield from rec(i + 1, used | 1 << r | 1 << q, chosen)
            chosen.pop()

    yield from rec(0, 0, [])


def _assign(cost: np.ndarray) -> list[tuple[int, int]] | None:
    """Hungarian assignment of rows to every column; None if it needs an infinite entry."""
    n_rows, n_cols = cost.shape
    if n_cols == 0:
        return []
    if n_cols == 1:
        r = int(np.argmin(cost[:, 0]))
        pairs = [(r, 0)]
    elif n_rows == 1:
        c = int(np.argmin(cost[0]))
        pairs = [(0, c)]
    else:
        # scipy refuses a matrix with no all-finite assignment; an entry above
        # the sum of all finite ones is never chosen while one exists
        finite = np.isfinite(cost)
        big = float(cost[finite].sum()) + 1.0 if finite.any() else 1.0
        rows, cols = linear_sum_assignment(np.where(finite, cost, big))
        pairs = [(int(r), int(c)) for r, c in zip(rows, cols, strict=True)]
    if any(not math.isfinite(cost[r, c]) for r, c in pairs):
        return None
    return pairs


def paper_successors(
    inst: Instance,
    *,
    largest_only: bool,
    all_dests: bool,
    merge_sites: int | None = MERGE_SITES,
    deadline: float | None = None,
    collapse_settings: bool = True,
) -> Callable[[State], Iterator[tuple[State, float, Step]]]:
    """The successor function of Algorithm 1 (``largest_only`` for ONS).

    Parameters
    ----------
    inst
        The instance.
    largest_only
        ONS: per destination, keep only the largest skim prefix that can go
        there.
    all_dests
        Every bundle site is a destination (else goal sites and the sites the
        goal names, plus merges).
    merge_sites
        How many of the nearest non-empty sites a motion may merge onto
        (``None``: every one; ``0``: no merges).
    deadline
        A :func:`time.perf_counter` instant; past it, ``succ`` raises
        :class:`.search.DeadlineReached` (one expansion can enumerate
        hundreds of thousands of steps).
    collapse_settings
        Enumerate robot settings that differ only by swapping interchangeable
        solo robots once (the successors are the same up to the canonical
        key; ``False`` is for the test that checks this).

    Returns
    -------
    Callable
        ``succ(state)`` yielding ``(next_state, step_cost, step)``, the
        cheapest step to each canonical next state.
    """
    d = inst.dist
    if all_dests:
        dest_sites = tuple(inst.bundle_sites)
    else:
        named = goal_named_sites(inst) | frozenset(inst.goal_sites)
        dest_sites = tuple(s for s in inst.bundle_sites if s in named)
    key = canonical_key(inst)
    robot_class = robot_classes(inst)
    combine_max = inst.combine is Combine.MAX
    costs = inst.costs
    # capacities in exact integer mass units, as bundle_masses gives masses
    solo_caps = inst.solo_capacity_units
    max_solo = max(solo_caps)
    dest_set = frozenset(dest_sites)
    unit_caps = [max_solo] if inst.mode.allows_solo else []
    if inst.mode.allows_pairs and inst.n_robots >= 2:
        unit_caps.append(inst.pair_capacity_units)
    max_unit = max(unit_caps, default=-1)

    def succ(state: State) -> Iterator[tuple[State, float, Step]]:
        masses = bundle_masses(inst, state.obj_site)
        nonempty = sorted(masses)
        pos, partner = state.robot_pos, state.partner
        # merges (Section 3.2: b_Xj(t+1) = b_Xi(t) ∪ b_Xj(t)): a bundle may
        # also go onto a nearby non-empty site, if some unit can still move
        # the merged bundle
        merge_cands = [] if all_dests else [y for y in nonempty if y not in dest_set]

        def dests(anchor: int, mass: int) -> list[int]:
            # the merge_sites nearest (to the anchor) bundles the merged mass
            # still fits a unit: more multiply the motion combinations
            # (every one: m = 4, n = 10 takes seconds per node)
            row = d[anchor]
            near = sorted(
                (row[y], y) for y in merge_cands if y != anchor and masses[y] + mass <= max_unit
            )
            return [*dest_sites, *(y for _, y in near[:merge_sites])]

        solo_motions: list[_Motion] = []
        if inst.mode.allows_solo:
            for x in nonempty:
                if masses[x] > max_solo:
                    continue
                for t in dests(x, masses[x]):
                    if t != x and d[x][t] < INF:
                        solo_motions.append(_Motion((x,), x, t, masses[x]))
        units = pair_units(inst, state)
        pair_motions: dict[float, list[_Motion]] = {}
        for r, q in units:
            reach = inst.reach(r, q)
            if reach in pair_motions:
                continue
            ms: list[_Motion] = []
            for a in nonempty:
                pres = _prefixes(inst, a, nonempty, masses, reach)
                # ons: per destination, the largest prefix that can go there
                # (one that holds the destination's bundle, or whose merge
                # would exceed every capacity, cannot)
                served: set[int] = set()
                for S in reversed(pres) if largest_only else pres:
                    m = sum(masses[s] for s in S)
                    for t in dests(a, m):
                        if t in S or d[a][t] == INF or t in served:
                            continue
                        if largest_only:
                            served.add(t)
                        ms.append(_Motion(S, a, t, m))
            pair_motions[reach] = ms

        best: dict[Hashable, tuple[float, Step, State]] = {}
        emitted = 0

        def solo_len(r: int, mo: _Motion) -> float:
            if mo.mass > solo_caps[r]:
                return INF
            over = costs.hook + (costs.split if partner[r] != r else 0.0)
            return d[pos[r]][mo.anchor] + d[mo.anchor][mo.dest] + over

        def pair_len(r: int, q: int, mo: _Motion) -> float:
            reach = inst.reach(r, q)
            if any(d[mo.anchor][s] > reach for s in mo.sources):
                return INF  # a motion of a longer-tailed pair
            g = inst.perimeter(mo.sources)
            over = costs.dock if partner[r] != q else 0.0
            lr = d[pos[r]][mo.anchor] + g + d[mo.anchor][mo.dest] + over
            lq = d[pos[q]][mo.anchor] + g + d[mo.anchor][mo.dest] + over
            return max(lr, lq) if combine_max else lr + lq

        def masks(mo: _Motion) -> tuple[int, int]:
            src = 0
            for x in mo.sources:
                src |= 1 << x
            return src, 1 << mo.dest

        def compatible(chosen: list[_Motion], mo: _Motion) -> bool:
            src, dst = masks(mo)
            for c in chosen:
                c_src, c_dst = masks(c)
                if src & c_src or src & c_dst or dst & c_src:
                    return False
            return True

        def combos(motions: list[_Motion], k: int) -> Iterator[list[int]]:
            """Index lists of k motions with disjoint sources, no destination a source."""
            mk = [masks(mo) for mo in motions]
            chosen: list[int] = []

            def rec(k: int, start: int, used_src: int, used_dst: int) -> Iterator[list[int]]:
                if k == 0:
                    yield list(chosen)
                    return
                for i in range(start, len(motions) - k + 1):
                    src, dst = mk[i]
                    if src & used_src or src & used_dst or dst & used_src:
                        continue
                    chosen.append(i)
                    yield from rec(k - 1, i + 1, used_src | src, used_dst | dst)
                    chosen.pop()

            yield from rec(k, 0, 0, 0)

        def emit(ops: list[Operation], lengths: list[float]) -> None:
            # the matrix entries are the units' lengths, so combining them is
            # step_cost(inst, state, step) without recomputing every path
            nonlocal emitted
            emitted += 1
            if deadline is not None and emitted % 256 == 0 and time.perf_counter() > deadline:
                raise DeadlineReached
            step = tuple(sorted(ops))
            cost = (max(lengths) if combine_max else sum(lengths)) if lengths else 0.0
            nxt = apply_step(inst, state, step)
            k = key(nxt)
            prev = best.get(k)
            if prev is None or cost < prev[0]:
                best[k] = (cost, step, nxt)

        solo_table = [[solo_len(r, mo) for mo in solo_motions] for r in range(inst.n_robots)]
        # solo robots of one class at one place are interchangeable: settings
        # equal up to swapping them give the same successors up to the
        # canonical key, so each is enumerated once (docked robots keep their
        # identity: which pair a leaving robot splits matters)
        sig = [(robot_class[r], pos[r]) if partner[r] == r else (-1, r) for r in range(inst.n_robots)]
        seen_settings: set[Hashable] = set()
        for matching in _matchings(units):
            in_pair = {r for u in matching for r in u}
            # in robot order, not sorted: ties (equal rows, equal Hungarian
            # costs) are broken by row order, so only settings whose robots
            # match one for one, in order, give the same successors
            setting = (
                tuple((sig[r], sig[q]) for r, q in matching),
                tuple(sig[r] for r in range(inst.n_robots) if r not in in_pair),
            )
            if collapse_settings and setting in seen_settings:
                continue
            seen_settings.add(setting)
            solos = [r for r in range(inst.n_robots) if r not in in_pair] if inst.mode.allows_solo else []
            p_lists = [pair_motions[inst.reach(r, q)] for r, q in matching]
            # pair motions: every pair of the setting acts
            if matching:
                reach_all = p_lists[0]
                same_reach = all(pl is reach_all for pl in p_lists)
                pool = reach_all if same_reach else sorted({m for pl in p_lists for m in pl})
                pair_choices = [[pool[i] for i in ix] for ix in combos(pool, len(matching))]
            else:
                pair_choices = [[]]
            for pc in pair_choices:
                if matching:
                    pm = np.array([[pair_len(r, q, mo) for mo in pc] for r, q in matching])
                    pa = _assign(pm)
                    if pa is None:
                        continue
                    pair_ops = [
                        Operation(matching[i], pc[j].sources, pc[j].anchor, pc[j].dest) for i, j in pa
                    ]
                    pair_lengths = [float(pm[i, j]) for i, j in pa]
                else:
                    pair_ops, pair_lengths = [], []
                free = [j for j, m in enumerate(solo_motions) if compatible(pc, m)]
                free_motions = [solo_motions[j] for j in free]
                # each solo robot's length for each motion, once per setting
                lengths = [[solo_table[r][j] for j in free] for r in solos]
                # robots with equal rows (same place, same partner state and
                # capacity) are interchangeable: the first k rows are optimal
                same_rows = all(row == lengths[0] for row in lengths)
                if pair_ops:
                    emit(pair_ops, pair_lengths)
                for k in range(1, len(solos) + 1):
                    for ix in combos(free_motions, k):
                        sm = np.array([[row[j] for j in ix] for row in lengths])
                        if same_rows:
                            sa = [(i, i) for i in range(k)]
                            if not all(math.isfinite(sm[0, j]) for j in range(k)):
                                continue
                        else:
                            found = _assign(sm)
                            if found is None:
                                continue
                            sa = found
                        ops = pair_ops.copy()
                        lens = pair_lengths.copy()
                        for i, j in sa:
                            mo = free_motions[ix[j]]
                            ops.append(Operation((solos[i],), mo.sources, mo.anchor, mo.dest))
                            lens.append(float(sm[i, j]))
                        emit(ops, lens)
        for cost, step, nxt in best.values():
            yield nxt, cost, step

    return succ


def solve_paper(
    inst: Instance,
    *,
    largest_only: bool,
    limits: SearchLimits | None = None,
    heuristic: str = "sites",
    merge_sites: int | None = MERGE_SITES,
) -> SolveResult:
    """Run ``basic`` (``largest_only=False``) or ``ons`` (``largest_only=True``).

    Parameters
    ----------
    inst
        The instance.
    largest_only
        ONS: per destination, only the largest skim prefix that can go there.
    limits
        Time and node limits, shared by the fallback tiers.
    heuristic
        How :func:`paper_heuristic` counts: ``"sites"`` or ``"objects"``.
    merge_sites
        Merge destinations per motion (see :func:`paper_successors`).

    Returns
    -------
    SolveResult
        ``feasible`` with a plan; ``infeasible`` only when the full step model
        was exhausted; ``unknown`` at a limit without a plan.
    """
    engine = "ons" if largest_only else "basic"
    if merge_sites is not None and (isinstance(merge_sites, bool) or not isinstance(merge_sites, int) or merge_sites < 0):
        raise ValueError(f"merge_sites must be a whole number >= 0 or None (every site), not {merge_sites!r}")
    limits = limits or SearchLimits()
    start = time.perf_counter()
    h = paper_heuristic(inst, heuristic)
    key = canonical_key(inst)
    deadline = limits.deadline()
    tiers: list[tuple[Successors, bool]] = [
        (
            paper_successors(
                inst, largest_only=largest_only, all_dests=False, merge_sites=merge_sites, deadline=deadline
            ),
            False,
        ),
        (paper_successors(inst, largest_only=largest_only, all_dests=True, deadline=deadline), False),
        (full_successors(inst, deadline), True),
    ]
    totals: dict[str, Any] = {"expanded": 0, "generated": 0, "stored": 0}
    result: SolveResult | None = None
    for tier, (succ, complete) in enumerate(tiers, start=1):
        remaining = None
        if limits.time_limit is not None:
            remaining = limits.time_limit - (time.perf_counter() - start)
            if remaining <= 0:
                break
        max_exp = None
        if limits.max_expanded is not None:
            max_exp = limits.max_expanded - totals["expanded"]
            if max_exp <= 0:
                break
        result = best_first(
            inst,
            succ,
            h,
            engine=engine,
            proves_optimality=False,
            limits=SearchLimits(remaining, max_exp),
            key=key,
            complete=complete,
        )
        for k in ("expanded", "generated", "stored"):
            totals[k] += int(result.stats.get(k, 0))
        totals["tier"] = tier
        if "stopped" in result.stats:
            totals["stopped"] = result.stats["stopped"]
        if result.status is not Status.UNKNOWN or "stopped" in result.stats:
            break
    totals["time_s"] = round(time.perf_counter() - start, 6)
    if result is None:
        return SolveResult(Status.UNKNOWN, None, None, None, engine, inst.horizon, totals)
    return SolveResult(result.status, result.steps, result.cost, None, engine, inst.horizon, totals)


def _run(inst: Instance, opts: EngineOptions, *, largest_only: bool) -> SolveResult:
    unknown = sorted(set(opts.extra) - {"heuristic", "merge_sites"})
    if unknown:
        raise ValueError(f"unknown option(s) of the paper engines: {', '.join(unknown)}")
    return solve_paper(
        inst,
        largest_only=largest_only,
        limits=SearchLimits(opts.time_limit, opts.max_expanded),
        heuristic=str(opts.extra.get("heuristic", "sites")),
        merge_sites=opts.extra.get("merge_sites", MERGE_SITES),
    )


def run_basic(inst: Instance, opts: EngineOptions) -> SolveResult:
    """Registry entry of ``basic`` (options ``heuristic``, ``merge_sites`` of :func:`solve_paper`)."""
    return _run(inst, opts, largest_only=False)


def run_ons(inst: Instance, opts: EngineOptions) -> SolveResult:
    """Registry entry of ``ons`` (options ``heuristic``, ``merge_sites`` of :func:`solve_paper`)."""
    return _run(inst, opts, largest_only=True)
