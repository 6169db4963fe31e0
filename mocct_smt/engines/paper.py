"""The paper's planners: ``basic`` (Algorithm 1) and ``ons`` (Section 5.2).

Both are best-first (A*-style) searches on the shared core
(:func:`.search.best_first`, canonical states collapsing interchangeable
robots) with the paper's heuristic and a pruned successor function; neither
proves optimality, so their plans come back ``feasible``.

Successors (Algorithm 1, lines 12-20)
-------------------------------------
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
* **Building a step unit by unit** (replaces line 12's enumeration of robot
  settings and every combination of motions, issue 11). The paper takes,
  for each setting (which pairs act, how many solo robots), every
  combination of motions and assigns robots to each by the Hungarian
  method; that product grows exponentially with the robots (20 objects and
  4 robots: 417 000 steps for 11 states; 6 or 10 robots: not one state
  expanded). Here a step is built one unit at a time:

  - every motion, with its cheapest unit (the solo robot, or the pair unit
    — docked, or two solo robots that dock — with the shortest path ℓ), is
    a one-unit step of its own (the *seeds*; ``basic`` and ``ons`` keep
    every single-unit step the paper's enumeration has);
  - a step is extended by one more motion at a time, each time choosing
    among the motions compatible with it (disjoint sources, no destination
    that is a source) with the cheapest still-free unit, ranked by how much
    they lower the paper's own measure ``g + h`` of the next state (the
    step's cost after adding it — under ``max`` only what exceeds the
    step's longest path so far — plus the change of the per-site
    heuristic). Only motions that lower it join. Each extension is a
    successor too;
  - how many extensions of a step are tried is set so that one expansion
    builds about ``step_budget`` (:data:`STEP_BUDGET`, 2000) steps: with few
    robots and objects (Figure 5: m = 2) every compatible pair of motions
    is tried, as the paper's enumeration does; with many, the single best
    one (a greedy chain from every seed). Each seed gets an equal share of
    the budget, at least one whole chain.

  No product over robots or motions is ever formed: the work per
  expansion is about ``step_budget`` times a vectorised scan of the
  motions (numpy).
* **Assignment** (line 15): for the motions of each step built, robots are
  matched to motions by the Hungarian method
  (:func:`scipy.optimize.linear_sum_assignment`), as in the paper: the pair
  units chosen to the pair motions, then the robots left to the solo
  motions (a rectangular matrix: the assignment also picks which solo
  robots act). The matrix entry is the unit's path length ℓ (for a pair,
  ``max`` of its two robots' paths under ``combine: max``, their sum under
  ``sum``); the Hungarian method minimises the sum of the entries, as in the
  paper. A robot that cannot tow a motion's mass gets an infinite entry; an
  assignment using one is dropped. Interchangeable robots need no special
  care: no setting is enumerated per robot.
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
  10 s, where two take 0.44 s (median of 4) (measured with the
  enumeration of every setting; see "Building a step unit by unit").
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
* **Idle robots** are allowed (a step need not use every robot: a motion joins only when it lowers g + h).
* **Exhaustion** of a pruned space proves nothing (``unknown``); exhaustion
  of the full step model proves infeasibility.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Hashable, Iterator
from dataclasses import dataclass
from typing import ClassVar, NamedTuple

import numpy as np

from ..bounds.requirements import goal_named_sites
from ..deadline import check
from ..model import Combine, Instance
from ..plan import SolveResult, Status
from ..stats import PaperStats, SearchStats, with_stats
from ..steps import (
    Operation,
    State,
    Step,
    apply_step,
    bundle_masses,
    pair_units,
)
from .base import EngineOptions
from .options import Options
from .search import Successors, best_first, canonical_key, full_successors

__all__ = [
    "paper_heuristic",
    "paper_successors",
    "run_basic",
    "run_ons",
]

INF = math.inf

#: How many merge destinations a motion has besides the goal sites (see the
#: module docstring, "Destinations").
MERGE_SITES = 2

#: About how many steps one expansion builds (see the module docstring).
STEP_BUDGET = 2000


class _Motion(NamedTuple):
    sources: tuple[int, ...]
    anchor: int
    dest: int
    mass: int  # exact integer mass units (Instance.mass_units)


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
        got = _assign_small(cost)
        pairs = got if got is not None else _assign_scipy(cost)
    if any(not math.isfinite(cost[r, c]) for r, c in pairs):
        return None
    return pairs


#: Matrices of at most this many entries are assigned in Python (:func:`_assign_small`), larger ones by scipy.
SMALL_ENTRIES = 64


def _assign_small(cost: np.ndarray) -> list[tuple[int, int]] | None:
    """scipy's ``linear_sum_assignment`` of a small matrix, without scipy (None: too large, ask scipy).

    A line-for-line port of scipy's ``rectangular_lsap.cpp`` (Crouse's
    shortest augmenting paths, the same scans in the same order, the same
    float operations), so its choice among equally cheap assignments is
    scipy's too: robots starting at one site tie on every assignment, and a
    different choice would change ons's plans. Infinite entries as
    :func:`_assign_scipy` treats them. What it saves is scipy.optimize's
    import, 0.3–0.7 CPU seconds paid by the first assignment of a process
    (under ``smt``'s warm start on Figure 5 n = 8, about half of ons's time).
    ``tests/engines/test_paper.py`` checks it against scipy on random
    matrices, ties and infinite entries among them.
    """
    n_rows, n_cols = cost.shape
    if n_rows * n_cols > SMALL_ENTRIES:
        return None
    finite = np.isfinite(cost)
    big = float(cost[finite].sum()) + 1.0 if finite.any() else 1.0
    if not math.isfinite(big):
        return None  # finite entries whose sum overflows: scipy's own checks decide
    c = np.where(finite, cost, big).tolist()
    transpose = n_cols < n_rows
    if transpose:  # scipy assigns the shorter side
        c = [list(col) for col in zip(*c, strict=True)]
    col4row = _lsap(c)
    if transpose:
        return sorted((j, i) for i, j in enumerate(col4row))
    return [(i, j) for i, j in enumerate(col4row)]


def _lsap(c: list[list[float]]) -> list[int]:
    """The column of each row (rows at most columns, every entry finite): scipy's ``solve`` of ``rectangular_lsap``."""
    nr, nc = len(c), len(c[0])
    u, v = [0.0] * nr, [0.0] * nc
    path, col4row, row4col = [-1] * nc, [-1] * nr, [-1] * nc
    for cur in range(nr):
        sink, low, spc, sr, sc = _augmenting_path(c, u, v, path, row4col, cur)
        # the dual variables
        u[cur] += low
        for i in range(nr):
            if sr[i] and i != cur:
                u[i] += low - spc[col4row[i]]
        for j in range(nc):
            if sc[j]:
                v[j] -= low - spc[j]
        # the previous solution augmented along the path
        j = sink
        while True:
            i = path[j]
            row4col[j] = i
            col4row[i], j = j, col4row[i]
            if i == cur:
                break
    return col4row


def _augmenting_path(
    c: list[list[float]], u: list[float], v: list[float], path: list[int], row4col: list[int], i: int
) -> tuple[int, float, list[float], list[bool], list[bool]]:
    """scipy's ``augmenting_path``: the sink, the path's cost, the shortest path costs and the rows and columns scanned."""
    nr, nc = len(c), len(c[0])
    min_val = 0.0
    remaining = [nc - k - 1 for k in range(nc)]  # in reverse: a constant matrix gives the identity, as scipy's
    n_left = nc
    sr, sc = [False] * nr, [False] * nc
    spc = [math.inf] * nc
    sink = -1
    while sink == -1:
        index, lowest = -1, math.inf
        sr[i] = True
        row = c[i]
        for k in range(n_left):
            j = remaining[k]
            r = min_val + row[j] - u[i] - v[j]
            if r < spc[j]:
                path[j] = i
                spc[j] = r
            # among equal costs, one that ends the path (a free column)
            if spc[j] < lowest or (spc[j] == lowest and row4col[j] == -1):
                lowest = spc[j]
                index = k
        min_val = lowest
        j = remaining[index]
        if row4col[j] == -1:
            sink = j
        else:
            i = row4col[j]
        sc[j] = True
        n_left -= 1
        remaining[index] = remaining[n_left]
    return sink, min_val, spc, sr, sc


def _assign_scipy(cost: np.ndarray) -> list[tuple[int, int]]:
    """scipy's ``linear_sum_assignment`` of ``cost`` (infinite entries allowed: then one is chosen, or none)."""
    # imported here: scipy.optimize takes 0.2-0.5 s to import, paid only by an assignment
    from scipy.optimize import linear_sum_assignment

    # scipy refuses a matrix with no all-finite assignment; an entry above
    # the sum of all finite ones is never chosen while one exists
    finite = np.isfinite(cost)
    big = float(cost[finite].sum()) + 1.0 if finite.any() else 1.0
    rows, cols = linear_sum_assignment(np.where(finite, cost, big))
    return [(int(r), int(c)) for r, c in zip(rows, cols, strict=True)]


def _branching(budget: int, n_seeds: int, levels: int) -> int:
    """Extensions per partial step so that about ``budget`` partial steps are built.

    ``n_seeds`` single-unit steps, each extended to ``w`` others per level over
    ``levels - 1`` more levels: ``n_seeds · w^(levels-1) ≈ budget``.
    """
    if levels <= 1 or n_seeds == 0:
        return 1
    ratio = budget / n_seeds
    if ratio <= 1:
        return 1
    return max(1, int(ratio ** (1.0 / (levels - 1)) + 1e-9))


def paper_successors(
    inst: Instance,
    *,
    largest_only: bool,
    all_dests: bool,
    merge_sites: int | None = MERGE_SITES,
    step_budget: int = STEP_BUDGET,
) -> Callable[[State], Iterator[tuple[State, float, Step]]]:
    """The successor function of Algorithm 1 (``largest_only`` for ONS), built unit by unit.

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
    step_budget
        About how many steps one expansion builds (see the module docstring,
        "Building a step unit by unit"); at least every single-unit step.

    Returns
    -------
    Callable
        ``succ(state)`` yielding ``(next_state, step_cost, step)``, the
        cheapest step built to each canonical next state.
    """
    if step_budget < 1:
        raise ValueError(f"step_budget must be a whole number >= 1, not {step_budget!r}")
    space = _SuccessorSpace(
        inst,
        largest_only=largest_only,
        all_dests=all_dests,
        merge_sites=merge_sites,
        step_budget=step_budget,
    )
    return space.successors


class _SuccessorSpace:
    """What :func:`paper_successors` fixes once per instance, and the motions of a state (Algorithm 1, lines 13-14)."""

    def __init__(
        self,
        inst: Instance,
        *,
        largest_only: bool,
        all_dests: bool,
        merge_sites: int | None,
        step_budget: int,
    ) -> None:
        """The destinations, capacities and distances of ``inst`` (arguments as :func:`paper_successors`'s)."""
        d = inst.dist
        self.inst, self.d = inst, d
        self.largest_only, self.all_dests, self.merge_sites = largest_only, all_dests, merge_sites
        self.step_budget = step_budget
        self.dist = np.array(d, dtype=float)
        self.n_sites = inst.n_sites
        if all_dests:
            self.dest_sites = tuple(inst.bundle_sites)
        else:
            named = goal_named_sites(inst) | frozenset(inst.goal_sites)
            self.dest_sites = tuple(s for s in inst.bundle_sites if s in named)
        self.key = canonical_key(inst)
        self.combine_max = inst.combine is Combine.MAX
        self.m = inst.n_robots
        # capacities in exact integer mass units, as bundle_masses gives masses
        self.max_solo = max(inst.solo_capacity_units)
        self.dest_set = frozenset(self.dest_sites)
        unit_caps = [self.max_solo] if inst.mode.allows_solo else []
        if inst.mode.allows_pairs and self.m >= 2:
            unit_caps.append(inst.pair_capacity_units)
        self.max_unit = max(unit_caps, default=-1)
        # the scoring weight of a site: its distance to the nearest goal (the
        # paper's heuristic, per site)
        nearest = np.array([min(d[x][g] for g in inst.goal_sites) for x in range(self.n_sites)])
        self.nearest = np.where(np.isfinite(nearest), nearest, 0.0)

    def successors(self, state: State) -> Iterator[tuple[State, float, Step]]:
        """``succ(state)`` of :func:`paper_successors`: the cheapest step built to each canonical next state."""
        masses = bundle_masses(self.inst, state.obj_site)
        nonempty = sorted(masses)
        merge_cands = [] if self.all_dests else [y for y in nonempty if y not in self.dest_set]
        motions = self._solo_motions(nonempty, masses, merge_cands)
        n_solo = len(motions)
        units = pair_units(self.inst, state)
        motions += self._pair_motions(nonempty, masses, merge_cands, units)
        if not motions:
            return
        yield from _StepBuilder(self, state, motions, n_solo, units, nonempty).steps()

    def _destinations(self, anchor: int, mass: int, masses: dict[int, int], merge_cands: list[int]) -> list[int]:
        """A motion's destinations: the goal (and goal-named) sites, then the nearest bundles it may merge onto."""
        # the merge_sites nearest (to the anchor) bundles the merged mass
        # still fits a unit: more multiply the motions
        row = self.d[anchor]
        near = sorted((row[y], y) for y in merge_cands if y != anchor and masses[y] + mass <= self.max_unit)
        return [*self.dest_sites, *(y for _, y in near[: self.merge_sites])]

    def _solo_motions(self, nonempty: list[int], masses: dict[int, int], merge_cands: list[int]) -> list[_Motion]:
        """Line 13's solo motions: one site's bundle (within the largest solo capacity) to a destination."""
        motions: list[_Motion] = []
        if not self.inst.mode.allows_solo:
            return motions
        d = self.d
        for x in nonempty:
            if masses[x] > self.max_solo:
                continue
            for t in self._destinations(x, masses[x], masses, merge_cands):
                if t != x and d[x][t] < INF:
                    motions.append(_Motion((x,), x, t, masses[x]))
        return motions

    def _pair_motions(
        self, nonempty: list[int], masses: dict[int, int], merge_cands: list[int], units: list[tuple[int, int]]
    ) -> list[_Motion]:
        """Line 13-14's pair motions: a skim prefix (ons: the largest per destination) to a destination, per distinct reach."""
        inst, d, largest_only = self.inst, self.d, self.largest_only
        motions: list[_Motion] = []
        seen_pm: set[_Motion] = set()
        for reach in sorted({inst.reach(r, q) for r, q in units}):
            for a in nonempty:
                pres = _prefixes(inst, a, nonempty, masses, reach)
                # ons: per destination, the largest prefix that can go there
                served: set[int] = set()
                for S in reversed(pres) if largest_only else pres:
                    mass = sum(masses[s] for s in S)
                    for t in self._destinations(a, mass, masses, merge_cands):
                        if t in S or d[a][t] == INF or t in served:
                            continue
                        if largest_only:
                            served.add(t)
                        mo = _Motion(S, a, t, mass)
                        if mo not in seen_pm:
                            seen_pm.add(mo)
                            motions.append(mo)
        return motions


class _StepBuilder:
    """The steps of one expansion, built one unit at a time (module docstring); the cheapest to each canonical next state."""

    def __init__(
        self,
        space: _SuccessorSpace,
        state: State,
        motions: list[_Motion],
        n_solo: int,
        units: list[tuple[int, int]],
        nonempty: list[int],
    ) -> None:
        """The motions' arrays and every unit's path length for each motion (the entries of line 15's assignment)."""
        self.space, self.inst, self.state = space, space.inst, state
        self.motions, self.n_solo, self.n_mo = motions, n_solo, len(motions)
        self.units, self.n_units, self.m = units, len(units), space.m
        self._motion_arrays(nonempty)
        self.solo_len = self._solo_lengths()
        self.pair_len = self._pair_lengths()
        self.unit_robots = np.zeros((self.n_units, self.m), dtype=bool)
        for i, (r, q) in enumerate(units):
            self.unit_robots[i, r] = self.unit_robots[i, q] = True
        self.best: dict[Hashable, tuple[float, Step, State]] = {}
        self.built = 0
        self.budget_left = 0
        self.width = 1

    def _motion_arrays(self, nonempty: list[int]) -> None:
        """Each motion's anchor, destination, transfer length, source sites and change of the per-site heuristic."""
        space, motions, n_mo = self.space, self.motions, self.n_mo
        self.anchor = np.array([mo.anchor for mo in motions], dtype=int)
        self.dest = np.array([mo.dest for mo in motions], dtype=int)
        self.transfer = space.dist[self.anchor, self.dest]
        self.src_mat = np.zeros((n_mo, space.n_sites), dtype=bool)
        for j, mo in enumerate(motions):
            self.src_mat[j, list(mo.sources)] = True
        # the score of a motion: its change of the paper's per-site heuristic
        empty = np.ones(space.n_sites, dtype=bool)
        empty[nonempty] = False
        nearest, dest = space.nearest, self.dest
        self.dh = -(self.src_mat * nearest).sum(axis=1) + np.where(empty[dest], nearest[dest], 0.0)

    def _solo_lengths(self) -> np.ndarray:
        """Each robot's path length for each solo motion (inf for a pair motion, or a mass it cannot tow)."""
        inst, m, n_solo = self.inst, self.m, self.n_solo
        costs, partner = inst.costs, self.state.partner
        solo_len = np.full((m, self.n_mo), INF)
        if n_solo:
            sm = slice(0, n_solo)
            rpos = np.array(self.state.robot_pos, dtype=int)
            split = np.array([costs.split if partner[r] != r else 0.0 for r in range(m)])
            solo_len[:, sm] = (
                self.space.dist[rpos][:, self.anchor[sm]] + self.transfer[sm] + costs.hook + split[:, None]
            )
            heavy = np.array(
                [[mo.mass > c for mo in self.motions[:n_solo]] for c in inst.solo_capacity_units], dtype=bool
            )
            solo_len[:, sm] = np.where(heavy, INF, solo_len[:, sm])
        return solo_len

    def _pair_lengths(self) -> np.ndarray:
        """Each pair unit's length ℓ for each pair motion (inf for a solo motion, or a skim set beyond its reach)."""
        inst, units, n_solo, n_mo = self.inst, self.units, self.n_solo, self.n_mo
        d, dist, costs, partner = self.space.d, self.space.dist, inst.costs, self.state.partner
        pair_len = np.full((self.n_units, n_mo), INF)
        if self.n_units and n_mo > n_solo:
            pm = slice(n_solo, n_mo)
            pmo = self.motions[n_solo:]
            rpos = np.array(self.state.robot_pos, dtype=int)
            g = np.array([inst.perimeter(mo.sources) for mo in pmo])
            spread = np.array([max(d[mo.anchor][s] for s in mo.sources) for mo in pmo])
            ur = np.array([u[0] for u in units], dtype=int)
            uq = np.array([u[1] for u in units], dtype=int)
            over = np.array([costs.dock if partner[r] != q else 0.0 for r, q in units])
            base = g + self.transfer[pm]
            lr = dist[rpos[ur]][:, self.anchor[pm]] + base + over[:, None]
            lq = dist[rpos[uq]][:, self.anchor[pm]] + base + over[:, None]
            ln = np.maximum(lr, lq) if self.space.combine_max else lr + lq
            unit_reach = np.array([inst.reach(r, q) for r, q in units])
            ln = np.where(spread[None, :] > unit_reach[:, None], INF, ln)  # a longer-tailed pair's motion
            pair_len[:, pm] = ln
        return pair_len

    def best_units(self, free: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Each motion's cheapest free unit and its length (solo robot index, or pair unit index)."""
        n_mo, n_solo = self.n_mo, self.n_solo
        sl = np.where(free[:, None], self.solo_len, INF)
        who = sl.argmin(axis=0)
        length = sl[who, np.arange(n_mo)]
        if self.n_units:
            ok = ~(self.unit_robots & ~free[None, :]).any(axis=1)
            pl = np.where(ok[:, None], self.pair_len, INF)
            pw = pl.argmin(axis=0)
            plen = pl[pw, np.arange(n_mo)]
            length = np.where(np.arange(n_mo) < n_solo, length, plen)
            who = np.where(np.arange(n_mo) < n_solo, who, pw)
        return who, length

    def emit(self, chosen: list[tuple[int, int]]) -> None:
        """Assign robots to the chosen motions (line 15) and keep the step if it is the cheapest to its next state."""
        # the assignment of line 15 on the motions chosen: pair units to
        # pair motions, then the robots left to the solo motions (a
        # rectangular matrix: it also picks which solo robots act); the
        # Hungarian method minimises the sum of the entries, as in the paper
        self.built += 1
        if self.built % 64 == 0:
            check()  # the search's deadline (best_first makes it active)
        n_solo, motions, units = self.n_solo, self.motions, self.units
        solo_js = [j for j, _ in chosen if j < n_solo]
        pair_js = [j for j, _ in chosen if j >= n_solo]
        pair_us = [u for j, u in chosen if j >= n_solo]
        ops: list[Operation] = []
        lengths: list[float] = []
        used = np.zeros(self.m, dtype=bool)
        if pair_js:
            sub = self.pair_len[np.ix_(pair_us, pair_js)]
            pa = _assign(sub) if len(pair_js) > 1 else [(0, 0)]
            assert pa is not None  # the greedy choice is a finite assignment
            for i, j in pa:
                r, q = units[pair_us[i]]
                mo = motions[pair_js[j]]
                ops.append(Operation((r, q), mo.sources, mo.anchor, mo.dest))
                lengths.append(float(sub[i, j]))
                used[r] = used[q] = True
        if solo_js:
            rows = [r for r in range(self.m) if not used[r]]
            sub = self.solo_len[np.ix_(rows, solo_js)]
            sa = _assign(sub)
            if sa is None:
                return
            for i, j in sa:
                mo = motions[solo_js[j]]
                ops.append(Operation((rows[i],), mo.sources, mo.anchor, mo.dest))
                lengths.append(float(sub[i, j]))
        step = tuple(sorted(ops))
        cost = max(lengths) if self.space.combine_max else sum(lengths)
        nxt = apply_step(self.state, step)
        k = self.space.key(nxt)
        prev = self.best.get(k)
        if prev is None or cost < prev[0]:
            self.best[k] = (cost, step, nxt)

    def steps(self) -> Iterator[tuple[State, float, Step]]:
        """Every single-unit step, then each seed's chains of joining units; the cheapest step to each next state."""
        free0 = np.ones(self.m, dtype=bool)
        who0, len0 = self.best_units(free0)
        seeds = [j for j in range(self.n_mo) if math.isfinite(len0[j])]
        # line 12's settings become the order of the units' decisions: each
        # step starts from one motion (every motion is a seed), and further
        # units join one by one
        dh = self.dh
        seeds.sort(key=lambda j: (len0[j] + dh[j], j))
        max_units = self.m if self.inst.mode.allows_solo else self.m // 2
        self.width = _branching(self.space.step_budget, len(seeds), max_units)
        for j in seeds:
            self.emit([(j, int(who0[j]))])
        if max_units > 1:
            self._chains(seeds, who0, len0, max_units)
        for cost, step, nxt in self.best.values():
            yield nxt, cost, step

    def _chains(self, seeds: list[int], who0: np.ndarray, len0: np.ndarray, max_units: int) -> None:
        """Extend every seed by joining units, within its equal share of the step budget."""
        # each seed's share of the budget, enough for one whole chain
        share = max(max_units - 1, (self.space.step_budget - len(seeds)) // max(1, len(seeds)))
        free0 = np.ones(self.m, dtype=bool)
        for j in seeds:
            self.budget_left = share
            u = int(who0[j])
            free = self._without(free0, j, u)
            blocked = self.src_mat[j].copy()
            blocked[self.motions[j].dest] = True
            self.extend([(j, u)], free, blocked, self.src_mat[j].copy(), float(len0[j]))

    def _without(self, free: np.ndarray, j: int, u: int) -> np.ndarray:
        """``free`` less the robots of unit ``u`` (a robot for a solo motion ``j``, else a pair unit)."""
        nfree = free.copy()
        if j < self.n_solo:
            nfree[u] = False
        else:
            nfree[self.units[u][0]] = nfree[self.units[u][1]] = False
        return nfree

    def extend(
        self, chosen: list[tuple[int, int]], free: np.ndarray, blocked: np.ndarray, used_src: np.ndarray, cur: float
    ) -> None:
        """Emit the step ``chosen`` plus each of the best compatible motions that lower ``g + h``, and extend those."""
        who, length = self.best_units(free)
        src_mat, dest = self.src_mat, self.dest
        ok = np.isfinite(length) & ~(src_mat & blocked[None, :]).any(axis=1) & ~used_src[dest]
        if not ok.any():
            return
        new_cost = np.maximum(cur, length) if self.space.combine_max else cur + length
        score = np.where(ok, new_cost - cur + self.dh, INF)
        # only units that make the step better by the paper's own measure
        # (g + h falls) join it
        cand = np.flatnonzero(score < 0)
        if cand.size == 0:
            return
        width = self.width
        if cand.size > width:
            cand = cand[np.argpartition(score[cand], width - 1)[:width]]
        cand = cand[np.argsort(score[cand], kind="stable")]
        for jj in cand:
            if self.budget_left <= 0:
                return
            j = int(jj)
            u = int(who[j])
            nchosen = [*chosen, (j, u)]
            self.budget_left -= 1
            self.emit(nchosen)
            nblocked = blocked | src_mat[j]
            nblocked[self.motions[j].dest] = True
            nsrc = used_src | src_mat[j]
            self.extend(nchosen, self._without(free, j, u), nblocked, nsrc, float(new_cost[j]))


def _search(inst: Instance, opts: EngineOptions, *, largest_only: bool) -> SolveResult:
    """Run ``basic`` (``largest_only=False``) or ``ons`` (``largest_only=True``): the tiers in turn, under ``opts``.

    ``opts`` carries the deadline and the node limit (shared by the fallback
    tiers), the progress callback and the :class:`BasicOptions` (checked once
    by :meth:`BasicOptions.check`).
    """
    engine = "ons" if largest_only else "basic"
    options = opts.of(OnsOptions if largest_only else BasicOptions)
    t0 = time.perf_counter()
    h = _weighted(paper_heuristic(inst, options.heuristic), options.weight)
    key = canonical_key(inst)
    tiers = _tiers(inst, largest_only, options.merge_sites, options.step_budget)
    return _search_tiers(inst, engine, tiers, h, key, opts, t0)


def _weighted(h: Callable[[State], float], weight: float) -> Callable[[State], float]:
    """``h``, or ``weight · h`` (``weight`` a positive number, :meth:`BasicOptions.check`)."""
    if weight == 1.0:
        return h

    def h_weighted(s: State) -> float:
        return weight * h(s)

    return h_weighted


def _tiers(inst: Instance, largest_only: bool, merge_sites: int | None, step_budget: int) -> list[tuple[Successors, bool]]:
    """The three search spaces in turn (module docstring, "Destinations"), each with whether its exhaustion is a proof."""
    return [
        (
            paper_successors(
                inst,
                largest_only=largest_only,
                all_dests=False,
                merge_sites=merge_sites,
                step_budget=step_budget,
            ),
            False,
        ),
        (paper_successors(inst, largest_only=largest_only, all_dests=True, step_budget=step_budget), False),
        (full_successors(inst), True),
    ]


def _search_tiers(
    inst: Instance,
    engine: str,
    tiers: list[tuple[Successors, bool]],
    h: Callable[[State], float],
    key: Callable[[State], Hashable],
    opts: EngineOptions,
    t0: float,
) -> SolveResult:
    """Best-first search on each tier in turn until one gives a plan or a proof, or a limit ends the run.

    ``t0`` is the run's start by :func:`time.perf_counter` (its reported
    time); every tier runs under ``opts.deadline`` (its time limit)."""
    expanded = generated = stored = 0
    tier_reached: int | None = None
    stopped: str | None = None
    result: SolveResult | None = None
    for tier, (succ, complete) in enumerate(tiers, start=1):
        remaining = opts.remaining()
        if remaining is not None and remaining <= 0:
            stopped = "time limit"
            break
        max_exp = None
        if opts.max_expanded is not None:
            max_exp = opts.max_expanded - expanded
            if max_exp <= 0:
                stopped = "node limit"
                break
        result = best_first(
            inst,
            succ,
            h,
            engine=engine,
            proves_optimality=False,
            limits=EngineOptions(opts.deadline, max_expanded=max_exp, progress=opts.progress),
            key=key,
            complete=complete,
        )
        counts = result.stats.of_family(SearchStats)
        expanded += counts.expanded or 0
        generated += counts.generated or 0
        stored += counts.stored or 0
        tier_reached = tier
        if counts.stopped is not None:
            stopped = counts.stopped
        if result.status is not Status.UNKNOWN or counts.stopped is not None:
            break
    stats = PaperStats(
        expanded=expanded,
        generated=generated,
        stored=stored,
        tier=tier_reached,
        stopped=stopped,
        time_s=round(time.perf_counter() - t0, 6),
    )
    if result is None:
        return SolveResult(Status.UNKNOWN, None, None, None, engine, inst.horizon, stats)
    return SolveResult(result.status, result.steps, result.cost, None, engine, inst.horizon, stats)


@dataclass(frozen=True)
class BasicOptions(Options):
    """The options of ``basic`` (and of ``ons``, :class:`OnsOptions`).

    Attributes
    ----------
    heuristic
        ``"sites"`` (the paper's count by site) or ``"objects"`` (by object).
    merge_sites
        How many of the nearest sites a merge may go to (``None``: every site).
    step_budget
        At most this many steps built per expansion.
    weight
        Search on ``g + weight · h`` (``lns``'s tail repairs vary it).
    """

    engine: ClassVar[str] = "basic"
    heuristic: str = "sites"
    merge_sites: int | None = MERGE_SITES
    step_budget: int = STEP_BUDGET
    weight: float = 1.0

    def check(self) -> None:
        """The rules of the searches and of :func:`paper_heuristic`, as usage errors (checked once, when parsed)."""
        if self.heuristic not in ("sites", "objects"):
            self.fail("heuristic", "'sites' or 'objects'", self.heuristic)
        if self.merge_sites is not None and self.merge_sites < 0:
            self.fail("merge_sites", "a whole number >= 0 or None (every site)", self.merge_sites)
        if self.step_budget < 1:
            self.fail("step_budget", "a whole number >= 1", self.step_budget)
        if not (self.weight > 0 and math.isfinite(self.weight)):
            self.fail("weight", "a positive number", self.weight)


@dataclass(frozen=True)
class OnsOptions(BasicOptions):
    """The options of ``ons``: those of ``basic`` (:class:`BasicOptions`)."""

    engine: ClassVar[str] = "ons"


def _run(inst: Instance, opts: EngineOptions, *, largest_only: bool) -> SolveResult:
    """``basic`` or ``ons`` (:func:`_search`), and the direct plan where the search found none.

    The direct plan is made first, within the time: made after a search that
    ran to its limit, it ran past it (at 1 000 objects, with its validation,
    up to a second on a loaded machine).
    """
    from ..routing import trivial_plan

    direct = trivial_plan(inst)
    return _with_direct_fallback(inst, _search(inst, opts, largest_only=largest_only), direct)


def _with_direct_fallback(
    inst: Instance, res: SolveResult, direct: tuple[tuple[Step, ...], float] | None
) -> SolveResult:
    """The search's result, or, when it ended at a limit without a plan, the direct plan ``direct`` (if one exists).

    The paper's searches can spend their whole limit without a plan where
    many robots multiply the steps; the direct plan (every loose object towed
    straight to a goal site) needs no search, so a user still gets a valid
    plan (``stats["fallback"] == "direct"``).
    """
    if res.steps is not None or res.status is not Status.UNKNOWN or direct is None:
        return res
    stats = with_stats(res.stats, fallback="direct")
    return SolveResult(Status.FEASIBLE, direct[0], direct[1], None, res.engine, inst.horizon, stats)


def run_basic(inst: Instance, opts: EngineOptions) -> SolveResult:
    """The ``basic`` engine (:class:`BasicOptions`): the paper's Algorithm 1, with the direct plan as a fallback."""
    return _run(inst, opts, largest_only=False)


def run_ons(inst: Instance, opts: EngineOptions) -> SolveResult:
    """The ``ons`` engine (:class:`OnsOptions`): Opportunistic Neighbourhood Search, with the direct plan as a fallback."""
    return _run(inst, opts, largest_only=True)
