"""The goal-count bound ``h_count`` and its last-step form: admissible and consistent.

*Goal counts* (``h_count``, :class:`CountBound`). Goals such as F3
(``0 < num(G2) < num(G1) & ...``) give ``h_req`` (:mod:`.heuristic`) nothing. The goal is a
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
the partial step's cost as it does ``h(s_p)``
(:mod:`mocct_smt.engines.search`).
tests/engines/test_decomposition.py checks it by brute force.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

from ..deadline import check
from ..goals import Op
from ..model import Instance
from ..steps import State
from .premises import HULLS_METRIC, Premise
from .requirements import site_requirements

__all__ = ["PREMISES", "CountBound", "count_bound", "count_term", "last_step_bound"]

#: What the arguments above assume (checked by :func:`~.catalog.applies`): ``h_req``'s charges.
PREMISES: dict[str, tuple[Premise, ...]] = {"count": (HULLS_METRIC,), "last_step": (HULLS_METRIC,)}

INF = math.inf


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
        core: str = "python",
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
        # the compiled _cost (mocct_smt.core, the same values) where asked for, built and applicable
        self._compiled: Any = self._compile() if core == "compiled" else None

    def _compile(self) -> Any:
        """The compiled :meth:`_cost` (:class:`mocct_smt.core.CCountCost`), or None where it does not apply."""
        from ..core import COMPILED, CCountCost, compiled_applies

        inst = self.inst
        if not (COMPILED and compiled_applies(inst.n_sites, inst.n_robots)):
            return None
        ncol = self.n_classes * len(self.named)
        return CCountCost(
            inst.n_sites, inst.n_objects, len(self.named), ncol, len(self.V), self.d, self.cls, self.to_named,
            self.named_col, self.leave, self.V, check,
        )

    def _cost(self, s: State, robots: list[int], blocked: int) -> float:
        """``min_v cost(s, v)``, the approaching robots being ``robots``; objects at ``blocked`` sites cannot move."""
        if self._compiled is not None:
            return float(self._compiled.cost(s, robots, blocked))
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


def count_bound(
    inst: Instance, max_matrices: int = 20000, max_goal_matrices: int = 2000, core: str = "python"
) -> CountBound | None:
    """The :class:`CountBound` of ``inst``, or None where it does not apply.

    Its premise (as ``h_req``'s: hull perimeters and ``dist`` obey one
    triangle inequality) is checked by :func:`~.catalog.obtain`, through
    :func:`count_term` and :func:`last_step_bound`. It applies when the count matrices number at most
    ``max_matrices`` and those satisfying the goal at most
    ``max_goal_matrices`` (each state scans them). ``core="compiled"``: its
    per-state cost by the compiled core (:mod:`mocct_smt.core`, equal
    values) where it is built and applies.
    """
    from itertools import product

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
    return CountBound(inst, classes, named, matrices, core)


def count_term(inst: Instance, core: str = "python") -> Callable[[State], float] | None:
    """``h_count`` (:meth:`CountBound.h`), or None where the bound does not apply (``core``: :func:`count_bound`)."""
    counts = count_bound(inst, core=core)
    return None if counts is None else counts.h


def last_step_bound(inst: Instance, core: str = "python") -> Callable[[State, int, int], float] | None:
    """The bound on intermediate nodes of a plan's last step (:meth:`CountBound.last_step`), if it applies (``core``: :func:`count_bound`)."""
    counts = count_bound(inst, core=core)
    if counts is None or site_requirements(inst).impossible:
        return None
    return counts.last_step
