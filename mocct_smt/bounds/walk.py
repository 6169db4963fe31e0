"""The robots' walks bound ``h_walk``: admissible and consistent.

*Robots' walks* (``h_walk``, :func:`walk_bound`). ``X(s)``: the sites
holding an object outside its ``A_o`` (the sites the goal allows it,
:mod:`.requirements`); each must be a source of some later
operation. A robot's path ℓ in a step is at least a walk, in the metric
closure ``D`` of ``dist`` (``D = dist``: below), from its position through every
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

*The metric.* ``D`` is ``inst.dist`` itself: the loader closes a distances
matrix under shortest paths (:mod:`mocct_smt.loader`, Dijkstra), and
Euclidean distances are a metric, so ``D`` obeys the triangle inequality
(to floating-point rounding, as every other term of the heuristic assumes of
``dist``; tests/bounds/test_metric.py checks it on every shipped instance).
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from typing import Any

from ..deadline import check, current
from ..model import Combine, Instance
from ..steps import State
from .premises import HULLS_METRIC, SKIMS_ON_HULL, Premise
from .requirements import site_requirements

__all__ = [
    "PREMISES",
    "WALK_GROUP",
    "WALK_MAX_GROUPS",
    "WALK_MAX_SUBSETS",
    "WALK_SHARE",
    "WALK_SHARE_CAP",
    "WalkBound",
    "walk_bound",
]

INF = math.inf

#: What the argument assumes (checked by :func:`~.catalog.applies`): a skim set
#: of at most three sites lies on its hull, so ``g(S)`` is a closed tour
#: through ``S`` (every mass > C2 / 4), measured in ``dist`` (hulls metric).
PREMISES: dict[str, tuple[Premise, ...]] = {"walk": (HULLS_METRIC, SKIMS_ON_HULL)}
#: Most values kept in each memo (about 200 bytes each); a memo starts over when full.
_H_CACHE_SIZE = 1_000_000


def walk_bound(inst: Instance, core: str = "python") -> Callable[[State], float] | None:
    """The robots' walks bound ``h_walk`` of the module docstring, or None where it does not apply.

    Parameters
    ----------
    inst
        The instance.
    core
        ``"compiled"``: the walks and splits by the compiled core
        (:mod:`mocct_smt.core`, equal values) once the exact bound's trial
        is decided, where it is built and applies; ``"python"``: all in Python.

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
    return WalkBound(inst, req.allowed, core=core)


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


def _compiled_walks(inst: Instance, to_end: tuple[float, ...] | None, combine_max: bool) -> Any:
    """The compiled walks (:class:`mocct_smt.core.CWalks`) where built and the sites fit its table, else None."""
    from ..core import COMPILED, WALK_MAX_SITES, CWalks

    if not COMPILED or inst.n_sites > WALK_MAX_SITES:
        return None
    return CWalks(inst.n_sites, inst.dist, to_end, combine_max, check)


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
    choosing it by state would break this. tests/bounds/test_walk.py
    checks ``h_fb ≤ h_walk`` exactly, ``h_fb ≤`` the optimum from ``exact``,
    and consistency on every step, on random small instances.
    """

    def __init__(
        self, inst: Instance, allowed: dict[int, frozenset[int]], *, exact: bool | None = None, core: str = "python"
    ) -> None:
        self.allowed = allowed
        m = inst.n_robots
        q = len(allowed)
        fits = q * 2**q <= WALK_MAX_SUBSETS and m**q <= WALK_MAX_SUBSETS
        #: None: undecided (exact, on trial at the first state); True: exact; False: the fallback
        self.exact: bool | None = (None if fits else False) if exact is None else exact
        # already a metric: the loader closes a matrix, Euclidean distances are one (module docstring)
        self.D = inst.dist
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
        # the compiled walks (same values), used once the trial is decided
        self._compiled: Any = _compiled_walks(inst, self.to_end, self.combine_max) if core == "compiled" else None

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
        if self._compiled is not None and self.exact is not None:
            return float(self._compiled.walks(mask, shared, pos))
        return self.split(pos, 0, mask & ~shared, self.to_end is not None, shared)

    def _trial(self, mask: int, shared: int, pos: tuple[int, ...]) -> float:
        """The exact bound on trial (budget ``_budget``): by the compiled walks where built (the same entries
        spent in the same order, so the same decision on the entry budget), else :meth:`_walks`."""
        if self._compiled is None or mask == 0 or self._budget is None:
            return self._walks(mask, shared, pos)
        n, until = self._budget
        return float(self._compiled.trial(mask, shared, pos, n, until, time.perf_counter, _OverBudget))

    def value(self, mask: int, shared: int, pos: tuple[int, ...]) -> float:
        """``h_walk`` of the sites ``mask`` (exact or fallback, as decided)."""
        if self.exact is None:
            share = current().share(WALK_SHARE, WALK_SHARE_CAP).at
            self._budget = (WALK_MAX_SUBSETS, INF if share is None else share)
            try:
                v = self._trial(mask, shared, pos)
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
        return self.cached(mask, shared, tuple(sorted(s.robot_pos)))

    def cached(self, mask: int, shared: int, pos: tuple[int, ...]) -> float:
        """``h_walk`` of the sites ``mask`` (``shared``: visited by both robots) from the sorted positions ``pos``, memoised.

        The compiled search (:mod:`mocct_smt.core`) computes ``mask`` and
        ``shared`` itself from its packed states and keeps a C table in front
        of this one (filled and emptied with it), so it calls this on a miss only.
        """
        key = (mask, shared, pos)
        v = self.memo.get(key)
        if v is None:
            if len(self.memo) >= _H_CACHE_SIZE:
                self.memo.clear()
            if len(self.paths) >= _H_CACHE_SIZE:
                self.paths.clear()
            v = self.memo[key] = self.value(mask, shared, pos)
        return v

    def walk_form(self) -> tuple[list[tuple[int, frozenset[int]]], bool, tuple[int, ...], int]:
        """What :meth:`__call__` reads to make its key: the constrained objects' allowed sites, whether a
        bundle heavier than ``max_solo`` is visited by both robots, the masses, ``max_solo``."""
        return sorted(self.allowed.items()), self.both_heavy, self.masses, self.max_solo
