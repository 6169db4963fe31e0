"""Operator decomposition: the steps leaving a state, built robot by robot.

The search concern of the step model (:mod:`mocct_smt.steps` defines the
steps; this module only orders their construction): :class:`StepDecomposition`
generates exactly the steps of :func:`mocct_smt.steps.successors` one robot
at a time, :class:`Decomposed` (from :func:`decomposed`) hands that to the
shared search core (:func:`mocct_smt.engines.search.best_first`), and
:func:`partial_h` is the cost-to-go bound of an intermediate node.

With a :class:`Decomposed` successor description (:func:`decomposed`), a
step is built robot by robot, as in Standley's operator decomposition (2010):
an *intermediate node* is a full state ``s`` (reached with cost ``g`` in
``t`` steps) plus a partial step ``p`` (:class:`PartialStep`:
the committed units, the step's source and destination masks, the step cost
so far ``c_p``, and the state ``s_p`` with the committed units applied).
Expanding it decides the next robot (:class:`StepDecomposition`);
once every robot is decided the node is the full state ``s_p`` at ``t + 1``
steps and cost ``g + c_p``. Its f value is

* ``combine: max``: ``g + max(c_p, h(s_p), h(s))``;
* ``combine: sum``: ``g + max(c_p + h(s_p), h(s))``.

*Why it is admissible* (given an admissible, consistent ``h``). Take any
completion of ``p`` into a step ``σ`` reaching ``s'``, then a plan of cost
``C`` from ``s'``; the path costs ``g + c(σ) + C``. (i) ``c(σ) + C ≥ h(s)``
because ``h`` is admissible at ``s``. (ii) ``c(σ) ≥ c_p``: a maximum over
more units, or a sum of more non-negative terms. (iii) The units not yet
committed, ``ρ``, form a valid step from ``s_p`` (when any acts): their
sources are neither sources nor destinations of the committed units, so
their bundles, masses and skim sets are unchanged in ``s_p``; their robots
are undecided, so their positions are unchanged; their docking is unchanged
except that a robot whose partner split away is solo in ``s_p``, which only
removes a split overhead. So in ``s_p`` the step ``ρ`` costs
``c' ≤ c(ρ)`` and reaches ``s'``, and consistency gives
``h(s_p) ≤ c' + h(s') ≤ c(ρ) + C`` (with no unit left, ``s' = s_p`` and
``h(s_p) ≤ C``). Under ``max``, ``c(σ) = max(c_p, c(ρ)) ≥ c(ρ)``, so
``c(σ) + C ≥ max(c_p, h(s_p))``; under ``sum``, ``c(σ) = c_p + c(ρ)``, so
``c(σ) + C ≥ c_p + h(s_p)``. tests/engines/test_decomposition.py checks it by
brute force on random partial steps. f does not decrease from a node to its
children (the completions of a child are completions of its parent, and f
is monotone in the partial step: ``c_p`` and ``h(s_p)`` are argued above as
lower bounds of the same quantity), so the first goal popped is optimal.

*Duplicates.* Full states are keyed by the search's canonical key
(:func:`mocct_smt.engines.search.canonical_key`). An intermediate node is keyed
by its base node (one per canonical key and step count is expanded), the set
of decided robots, the twin groups' labels and ``s_p``: these determine the
remaining units' options (sources and destinations so far are the sites
whose objects moved and where they are now), hence the same completions and
successors; of two such nodes the one with the smaller ``c_p`` dominates.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass
from typing import NamedTuple

from ..core import PartialStep, step_builder
from ..deadline import current
from ..model import Combine, Instance
from ..steps import (
    Operation,
    State,
    Step,
    UnitOption,
    _apply_unit,
    _objects_at,
    _option_masks,
    unit_options,
)

__all__ = [
    "IDLE_LABEL",
    "Decomposed",
    "PartialStep",
    "StepDecomposition",
    "UnitRow",
    "decomposed",
    "decomposed_successors",
    "partial_h",
    "robot_classes",
]


def robot_classes(inst: Instance) -> tuple[int, ...]:
    """Each robot's class: robots of one class (same tail length and solo capacity) are interchangeable."""
    # the solo capacity on the exact mass grid: 0.1 and 0.1000000000000000001 differ
    classes: dict[tuple[float, int], int] = {}
    return tuple(
        classes.setdefault((r.tail_length, inst.solo_capacity_units[i]), len(classes))
        for i, r in enumerate(inst.robots)
    )


IDLE_LABEL: tuple[int, ...] = (0,)


class UnitRow(NamedTuple):
    """One valid operation of one unit, prepared for building steps incrementally.

    Attributes
    ----------
    op
        The operation.
    cost
        Its share of the step cost: the maximum of its robots' path lengths
        under ``combine: max``, their sum under ``sum``.
    src
        Bitmask of its source sites.
    dst
        Bitmask of its destination site.
    moved
        The objects it moves (those at its sources).
    label
        Its symmetry-breaking label (see :class:`StepDecomposition`).
    """

    op: Operation
    cost: float
    src: int
    dst: int
    moved: tuple[int, ...]
    label: tuple[int, ...]


#: Rows above which a unit's rows are ranked by numpy (Python's sort of a million rows by cost: a second that no
#: deadline interrupts, past a 10 s limit on a 1 000-city tour; numpy's stable argsort: a few hundredths).
_NUMPY_SORT_ROWS = 50_000


def _cheapest_first(costs: Sequence[float]) -> list[int]:
    """The indices of ``costs`` cheapest first, ties in their order (the order of Python's stable sort)."""
    if len(costs) < _NUMPY_SORT_ROWS:
        return sorted(range(len(costs)), key=costs.__getitem__)
    import numpy as np

    order: list[int] = np.argsort(np.asarray(costs, dtype=float), kind="stable").tolist()
    return order


class StepDecomposition:
    """The steps leaving one state, generated robot by robot (operator decomposition).

    Robots are decided in index order. Deciding the smallest undecided robot
    ``r``: it idles, takes a solo operation, or forms a pair with a later
    undecided robot ``q`` (deciding both). The rules between units of one step
    (SPEC Section 3) are checked as each unit joins, exactly as in
    :func:`mocct_smt.steps.successors`: sources disjoint from the step's
    sources and destinations so far, destination not a source so far. The
    rules of one unit (capacity through :func:`mocct_smt.steps.bundle_masses`
    and the capacity fields, docking, split, skim sets) are those of
    :func:`mocct_smt.steps.unit_options`, which provides the units'
    operations. So the complete partial steps are exactly the steps of
    :func:`mocct_smt.steps.successors` (with ``symmetry=False``;
    tests/engines/test_decomposition.py checks it), and a robot may stay idle
    while later robots act, so every step is reached once, in one order.

    *Twin robots* (``symmetry=True``). Solo robots of one class
    (:func:`robot_classes`) standing at one site form
    a twin group: permuting their roles in a step gives a successor equal up
    to the canonical key, at the same cost. Only one order of their roles is
    generated: each operation has a label (``(0,)`` idle, ``(1, i)`` the i-th
    solo operation, ``(2, g, i)`` the i-th operation of a pair with group
    ``g``; twins have identical option lists, so labels mean the same for all
    members), the labels of a group's *own* decisions (taken when the member
    is the smallest undecided robot) never decrease, and a robot picked as a
    partner from a twin group is the group's smallest undecided member.
    Completeness: take any step and simulate; when a member of group G is the
    smallest undecided robot, give it the role of least label among G's roles
    not yet assigned (all its partners are later robots, so it can take any);
    a partner picked from a group takes one of that group's roles. The labels
    of G's own decisions are then successive minima of a shrinking multiset:
    non-decreasing. The simulated step permutes roles within twin groups only,
    so it reaches a successor with the same canonical key at the same cost.

    Parameters
    ----------
    inst
        The instance.
    state
        The state the steps leave.
    classes
        Each robot's interchangeability class (``None``: no two robots are
        twins).
    symmetry
        Generate one order of twin robots' roles only (see above).
    """

    def __init__(
        self,
        inst: Instance,
        state: State,
        classes: Sequence[int] | None = None,
        symmetry: bool = True,
    ) -> None:
        self.inst = inst
        self.state = state
        self.combine_max = inst.combine is Combine.MAX
        n = inst.n_robots
        self.n = n
        objs_at = _objects_at(state)
        # twin groups: solo robots of one class at one site
        slot = [-1] * n
        if symmetry and classes is not None:
            members: dict[tuple[int, int], list[int]] = {}
            for r in range(n):
                if state.partner[r] == r:
                    members.setdefault((classes[r], state.robot_pos[r]), []).append(r)
            groups = [g for g in members.values() if len(g) > 1]
            for i, g in enumerate(groups):
                for r in g:
                    slot[r] = i
            self.n_groups = len(groups)
        else:
            self.n_groups = 0
        self.slot = tuple(slot)
        combine_max = self.combine_max

        guard = current()  # the search's deadline (best_first makes it active)

        def rows(opts: list[UnitOption], kind: tuple[int, ...]) -> list[UnitRow]:
            out = []
            costs = []  # beside the rows: ranked in numpy without a pass over the rows that asks no deadline
            for i, opt in enumerate(opts):
                if not i & 1023:
                    guard.check()
                src, dst, moved = _option_masks(opt, objs_at)
                cost = max(opt.lengths) if combine_max else sum(opt.lengths)
                out.append(UnitRow(opt.op, cost, src, dst, moved, kind))
                costs.append(cost)
            # cheapest first, so that children() stops at its cost limit; the
            # label is the rank (twins have the same list in the same order)
            guard.check()
            labelled = []
            for i, k in enumerate(_cheapest_first(costs)):
                if not i & 1023:  # a unit of 1 000 customers has a million rows: seconds to label
                    guard.check()
                row = out[k]
                labelled.append(UnitRow(row.op, row.cost, row.src, row.dst, row.moved, (*kind, i)))
            return labelled

        options = unit_options(inst, state)
        self.solo: list[list[UnitRow]] = [rows(options.get((r,), []), (1,)) for r in range(n)]
        # pairs[r]: (q, rows) for every pair unit (r, q), q > r
        self.pairs: list[list[tuple[int, list[UnitRow]]]] = [[] for _ in range(n)]
        for unit, opts in sorted(options.items()):
            if len(unit) == 2:
                r, q = unit
                self.pairs[r].append((q, rows(opts, (2, slot[q]))))

    def root(self) -> PartialStep:
        """The empty partial step: nobody decided yet."""
        return PartialStep(0, 0, 0, 0.0, (), (IDLE_LABEL,) * self.n_groups, self.state)

    def _join(self, p: PartialStep, decided: int, row: UnitRow, labels: tuple[tuple[int, ...], ...]) -> PartialStep:
        """``p`` with the unit of ``row`` committed (its robots now decided)."""
        s = p.state
        op = row.op
        obj = list(s.obj_site)
        pos = list(s.robot_pos)
        partner = list(s.partner)
        _apply_unit(op, row.moved, obj, pos, partner)
        cost = (row.cost if row.cost > p.cost else p.cost) if self.combine_max else p.cost + row.cost
        return PartialStep(
            decided,
            p.src | row.src,
            p.dst | row.dst,
            cost,
            (*p.ops, op),
            labels,
            State(tuple(obj), tuple(pos), tuple(partner)),
        )

    def children(self, p: PartialStep, max_unit_cost: float = float("inf")) -> Iterator[PartialStep]:
        """The partial steps one decision after ``p``.

        The next undecided robot takes a solo operation or joins a pair; runs
        of robots staying idle are decided inline (an idle decision changes
        neither the state nor the cost). A child may have every robot decided
        (test with :meth:`complete`); the partial step where every remaining
        robot idles is yielded too when ``p`` already has an operation.
        Units whose own cost is ``max_unit_cost`` or more are left out (a
        search passes the cost beyond which no child can beat its cutoff).
        """
        n = self.n
        full = (1 << n) - 1
        decided = p.decided
        slot = self.slot
        src, dst = p.src, p.dst
        blocked = src | dst
        r = 0
        while r < n:
            if decided >> r & 1:
                r += 1
                continue
            g = slot[r]
            last = p.labels[g] if g >= 0 else IDLE_LABEL
            mine = decided | (1 << r)
            for row in self.solo[r]:
                if row.cost >= max_unit_cost:
                    break
                if row.dst & src or row.src & blocked:
                    continue
                if g >= 0 and row.label < last:
                    continue
                labels = p.labels if g < 0 else (*p.labels[:g], row.label, *p.labels[g + 1:])
                yield self._join(p, mine, row, labels)
            picked: set[int] = set()
            for q, prow in self.pairs[r]:
                if decided >> q & 1:
                    continue
                gq = slot[q]
                if gq >= 0:
                    # a partner from a twin group: its smallest undecided member
                    if gq in picked:
                        continue
                    picked.add(gq)
                both = mine | (1 << q)
                for row in prow:
                    if row.cost >= max_unit_cost:
                        break
                    if row.dst & src or row.src & blocked:
                        continue
                    if g >= 0 and row.label < last:
                        continue
                    labels = p.labels if g < 0 else (*p.labels[:g], row.label, *p.labels[g + 1:])
                    yield self._join(p, both, row, labels)
            if last != IDLE_LABEL:
                return  # a twin idles only before its group's first operation
            decided = mine  # r idles
            r += 1
        if decided == full and p.ops:
            yield PartialStep(decided, src, dst, p.cost, p.ops, p.labels, p.state)

    def complete(self, p: PartialStep) -> bool:
        """Whether every robot of ``p`` is decided (its state is a successor)."""
        return p.decided == (1 << self.n) - 1


def decomposed_successors(
    inst: Instance, state: State, classes: Sequence[int] | None = None, symmetry: bool = False
) -> dict[State, tuple[float, Step]]:
    """Every state one step away, by :class:`StepDecomposition` (depth first).

    The same mapping as :func:`mocct_smt.steps.successors` when ``symmetry``
    is off; with it, one successor per canonical class (and cost) of twin
    roles.
    """
    dec = StepDecomposition(inst, state, classes, symmetry)
    best: dict[State, tuple[float, Step]] = {}
    stack = [dec.root()]
    while stack:
        p = stack.pop()
        for c in dec.children(p):
            if dec.complete(c):
                prev = best.get(c.state)
                if prev is None or c.cost < prev[0]:
                    best[c.state] = (c.cost, c.ops)
            else:
                stack.append(c)
    return best


@dataclass(frozen=True)
class Decomposed:
    """Successors by operator decomposition (see the module docstring): every step of the step model.

    Attributes
    ----------
    classes
        Each robot's interchangeability class, for the twin rule of
        :class:`StepDecomposition`; ``None`` turns it off.
    last_step
        The last step's bound (see :func:`decomposed`).
    core
        ``"compiled"``: build steps with the compiled builder of
        :mod:`mocct_smt.core` where it is built and applies; ``"python"``:
        with :class:`StepDecomposition` (the reference).
    """

    classes: tuple[int, ...] | None
    last_step: Callable[[State, int, int], float] | None = None
    core: str = "python"

    def build(self, inst: Instance, state: State) -> StepDecomposition:
        """The step builder of ``state``: the compiled one (:mod:`mocct_smt.core`) when ``core`` asks
        for it and it applies, else :class:`StepDecomposition`; both give the same children in the same order."""
        compiled = step_builder(self.core, inst.n_sites, inst.n_robots)
        cls = StepDecomposition if compiled is None else compiled
        out: StepDecomposition = cls(inst, state, self.classes, self.classes is not None)
        return out


def decomposed(
    inst: Instance,
    symmetry: bool = True,
    last_step: Callable[[State, int, int], float] | None = None,
    core: str = "python",
) -> Decomposed:
    """The operator-decomposition successors of ``inst`` for :func:`mocct_smt.engines.search.best_first`.

    Parameters
    ----------
    inst
        The instance.
    symmetry
        Generate one order of interchangeable robots' roles (sound with the
        canonical key of :func:`mocct_smt.engines.search.canonical_key`).
    last_step
        ``last_step(s_p, undecided, blocked)``: for an intermediate node of
        the plan's last step (its base at depth ``horizon - 1``, so the step
        must reach the instance's goal), a lower bound on the largest path of
        the units still to commit (their sum under ``combine: sum``), ``inf``
        when no completion reaches the goal; ``undecided`` is the bitmask of
        undecided robots, ``blocked`` of the step's destinations so far. Not
        used with a ``goal`` other than the instance's.
    core
        ``"compiled"`` or ``"python"``: which step builder (:class:`Decomposed`).
    """
    cls = robot_classes(inst)
    step_builder(core, inst.n_sites, inst.n_robots)  # an unknown core fails here, not mid-search
    return Decomposed(cls if symmetry and len(set(cls)) < inst.n_robots else None, last_step, core)


def partial_h(combine_max: bool, cost: float, h_applied: float, h_base: float) -> float:
    """The cost-to-go bound of an intermediate node, from its base's g (module docstring).

    Parameters
    ----------
    combine_max
        Whether the instance combines step costs by ``max``.
    cost
        The partial step's cost so far ``c_p``.
    h_applied
        ``h(s_p)``, the heuristic of the state with the committed units applied.
    h_base
        ``h(s)``, the heuristic of the base state.

    Returns
    -------
    float
        ``max(c_p, h(s_p), h(s))`` under ``max``, ``max(c_p + h(s_p), h(s))``
        under ``sum``: at most the cost of any completion of the step plus any
        plan after it.
    """
    v = (cost if cost > h_applied else h_applied) if combine_max else cost + h_applied
    return v if v > h_base else h_base
