"""The threshold question of the step prices: which operations of a state are over a budget.

:class:`~mocct_smt.bounds.prices.StepPrices` prices every operation ``op``
of a state ``s`` by the cheapest step containing it,
``w(op) = min over steps σ ∋ op of c(σ) + V(s_σ, L − 1)``. The ``smt``
propagator only asks whether that price is over the budget left after the
path to ``s`` (``g``): every operation over it is cut, every other one is
ranked by its price. Enumerating every step (about a thousand per state
with two robots at n = 8, each with the heuristic of where it leads) answers
more than that question. :class:`UnitTable` answers it robot by robot, as
the step construction of :mod:`mocct_smt.engines.decompose` does:

1. every unit option ``u`` (one robot, or a pair) is applied *alone* to
   ``s``, giving ``s_u``, and bounded by ``f(u) = max(c(u), h(s_u))`` under
   ``combine: max``, ``c(u) + h(s_u)`` under ``sum``;
2. a unit whose bound is over the budget is dropped, and so is every step
   containing it (its robots' other choices are never combined with it);
3. the steps built of the remaining units only, in the order of
   :func:`mocct_smt.steps.successors`, are priced exactly as the
   enumeration prices them (the same cost, summed in the same order, and
   the same ``V``).

*Why a dropped unit's steps are over the budget.* Take a step ``σ ∋ u``
reaching ``s'``; the rest ``ρ = σ − u`` is a valid step from ``s_u`` (the
argument (iii) of :mod:`mocct_smt.engines.decompose`, which does not depend
on which units are committed first: the sources of ``ρ`` are neither sources
nor destinations of ``u``, its robots stand where they stood, and a robot
whose partner split away is solo, which only removes an overhead), of cost
``c' ≤ c(ρ)``, reaching ``s'``. The heuristic is consistent, so
``h(s_u) ≤ c' + h(s') ≤ c(ρ) + V(s', L − 1)``. Under ``max``,
``c(σ) = max(c(u), c(ρ))``, so ``c(σ) + V ≥ max(c(u), h(s_u))``; under
``sum``, ``c(σ) = c(u) + c(ρ)``, so ``c(σ) + V ≥ c(u) + h(s_u)``. So
``w(σ) ≥ f(u)``, and the budget tests (monotone in the price) that hold of
``f(u)`` hold of every step containing ``u``. A unit is dropped only when
the test holds of ``f(u)`` less a relative ``1e-9`` (the floats of ``h``),
so a unit at the border is kept and its steps are priced exactly.

*Under max, a step of several units* is also bounded before its next
state is built: for each of its units ``u`` the rest costs at most the
largest cost ``c(ρ)`` of the other units, so consistency gives
``h(s') ≥ h(s_u) − c(ρ)`` and the price is at least
``c(σ) + h(s_u) − c(ρ)`` (the dearest unit leaves ``h(s_u)`` to pay, and a
cheaper one beside it takes off at most its own cost); a step whose bound,
less the margin, fails the test is not priced.

*Why the answers are the enumeration's.* An operation's enumerated price
that passes the budget test comes from a step none of whose units is
dropped (each unit's bound is at most that price), so that step is priced
here, exactly: the operation's price here is the enumeration's. An
operation whose price fails the test has only steps that fail it: it is cut
by both. The heuristic of a step's next state is evaluated lazily
(:meth:`~mocct_smt.bounds.heuristic.AstarHeuristic.at_least`, stopped once
the step fails the operation test, which every larger value fails too), and
its steps needed only for a step that passes so far: a partial value only
ever decides a step that fails. The state's ``h1`` is the enumeration's whenever some step passes;
when none does, the state is refuted by both, and the bound returned (to be
learned) is the least of the priced steps and the dropped units' bounds: a
lower bound on ``h1``, so admissible, though it may be below the
enumeration's ``h1``. ``tests/bounds/test_threshold.py`` checks every
answer against the enumeration on random states of the fuzzed instances
(the goal grammar, every mode and shape).

The compiled twin, ``CUnitTable`` in :mod:`mocct_smt.core._threshold`, does
the same on C arrays; this class is its reference.
"""

from __future__ import annotations

from contextlib import suppress
from math import floor, inf
from typing import Any, NamedTuple

from ..core.answer import Answer
from ..deadline import Deadline
from ..model import Combine, Instance
from ..steps import Operation, State, Step, _apply_unit, _objects_at, _option_masks, unit_options

__all__ = ["Answer", "Budget", "UnitTable"]

#: A unit is dropped only when the budget test holds of its bound less this relative margin.
MARGIN = 1e-9
#: States whose full heuristic :meth:`UnitTable.query` keeps before it forgets them all.
MAX_EXACT = 200_000


class Budget(NamedTuple):
    """The budget a state's prices are tested against (the propagator's two tests).

    Attributes
    ----------
    g
        The path cost to the state.
    budget
        The scaled budget of the whole plan.
    scale
        Scaled units per distance unit.
    slack
        The rounding units allowed for.
    """

    g: float
    budget: int
    scale: int
    slack: int

    @property
    def limit(self) -> float:
        """A price at or above it may be cut (the prefilter of :meth:`cut`)."""
        return (self.budget + self.slack + 1) / self.scale - self.g

    def over(self, w: float) -> bool:
        """A plan through the state whose rest costs ``w`` is over the budget, rounding allowed for (the state test)."""
        return w == inf or floor((self.g + w) * self.scale) - self.slack > self.budget

    def cut(self, w: float) -> bool:
        """The operation test of :meth:`~mocct_smt.engines.smt_bounds.StateBoundPropagator._cut_actions`.

        ``w`` at or above the limit, and over. Both tests are monotone in ``w``.
        """
        return w >= self.limit and self.over(w)


class _Row(NamedTuple):
    op: Operation
    lengths: tuple[float, ...]
    cost: float
    src: int
    dst: int
    moved: tuple[int, ...]


def _max_step_bound(chosen: list[_Row], h_alone: dict[Operation, float]) -> float:
    """Under ``max``, a lower bound (less the margin) on the price of the step of ``chosen`` (two units or more).

    For each unit ``u`` of the step ``σ``: the rest ``ρ`` is a step from
    ``s_u`` of cost at most ``c(ρ)`` (the largest cost of the other units),
    so consistency gives ``h(s') ≥ h(s_u) − c(ρ)``, and the price is at least
    ``c(σ) + h(s_u) − c(ρ)``: doing the dearest unit leaves ``h(s_u)`` to pay,
    and a cheaper unit beside it can take off no more than its own cost.
    """
    costs = [row.cost for row in chosen]
    c = max(costs)
    gain = -inf
    for k, row in enumerate(chosen):
        rest = max(costs[:k] + costs[k + 1:])
        g = h_alone[row.op] - rest
        if g > gain:
            gain = g
    lb = c + gain if gain > 0 else c
    return lb - MARGIN * max(1.0, abs(lb))


class _Enough(Exception):
    """More steps than count_steps() was asked to count."""


class UnitTable:
    """The unit options of one state, for the threshold question (module docstring).

    Parameters
    ----------
    inst
        The instance.
    state
        The state the steps leave.
    deadline
        Asked while the options are built and the steps priced.
    """

    def __init__(self, inst: Instance, state: State, deadline: Deadline) -> None:
        self.state = state
        self.n = inst.n_robots
        self.combine_max = inst.combine is Combine.MAX
        self.guard = deadline  # asked while it works; the caller may set the one in force
        options = unit_options(inst, state, deadline)
        objs_at = _objects_at(state)
        # per robot, the units it comes first in, in successors()' order, with their rows
        self.by_first: list[list[tuple[tuple[int, ...], list[_Row]]]] = [[] for _ in range(self.n)]
        for unit in sorted(options, key=lambda u: (u[0], len(u))):
            rows = []
            for opt in options[unit]:
                src, dst, moved = _option_masks(opt, objs_at)
                cost = max(opt.lengths) if self.combine_max else sum(opt.lengths)
                rows.append(_Row(opt.op, opt.lengths, cost, src, dst, moved))
            self.by_first[unit[0]].append((unit, rows))
        self.rows = [row for units in self.by_first for _, rows in units for row in rows]
        self._counts: dict[int, int] = {}  # count_steps() by its cap
        self._alone: dict[Operation, State] = {}

    # -------------------------------------------------- the steps
    def _walk(self, keep: Any, emit: Any) -> None:
        """Every step of units whose rows pass ``keep``, in successors()' order: ``emit(chosen rows)``."""
        n = self.n
        by_first = self.by_first
        chosen: list[_Row] = []

        def rec(r: int, used: int, sources: int, dests: int) -> None:
            while r < n and used >> r & 1:
                r += 1
            if r == n:
                if chosen:
                    emit(chosen)
                return
            rec(r + 1, used, sources, dests)  # r idles
            for unit, rows in by_first[r]:
                if len(unit) == 2 and used >> unit[1] & 1:
                    continue
                mask = used | (1 << r) | ((1 << unit[1]) if len(unit) == 2 else 0)
                blocked = sources | dests
                for row in rows:
                    if row.dst & sources or row.src & blocked or not keep(row):
                        continue
                    chosen.append(row)
                    rec(r + 1, mask, sources | row.src, dests | row.dst)
                    chosen.pop()

        rec(0, 0, 0, 0)

    def _price_of(self, chosen: list[_Row]) -> tuple[float, State, Step]:
        """A step's cost, next state and operations, computed as successors() computes them."""
        s = self.state
        obj, pos, partner = list(s.obj_site), list(s.robot_pos), list(s.partner)
        lengths: list[float] = []
        for row in chosen:
            lengths.extend(row.lengths)
            _apply_unit(row.op, row.moved, obj, pos, partner)
        cost = max(lengths) if self.combine_max else sum(lengths)
        return cost, State(tuple(obj), tuple(pos), tuple(partner)), tuple(row.op for row in chosen)

    def count_steps(self, cap: int) -> int:
        """The number of steps out of the state, or ``cap + 1`` if there are more than ``cap``."""
        got = self._counts.get(cap)
        if got is None:
            count = [0]

            def emit(_: list[_Row]) -> None:
                count[0] += 1
                if count[0] > cap:
                    raise _Enough

            with suppress(_Enough):
                self._walk(lambda row: True, emit)
            got = self._counts[cap] = count[0]
        return got

    def steps_to(self, target: State) -> list[tuple[float, Step]]:
        """Every step from the state to ``target``, with its cost (successors()' costs)."""
        obj, pos, partner = target.obj_site, target.robot_pos, target.partner

        def fits(row: _Row) -> bool:
            # a unit's robots and bundles end where the step leaves them (no other unit moves them)
            op = row.op
            d = op.dest
            rs = op.robots
            if any(pos[r] != d for r in rs) or any(obj[o] != d for o in row.moved):
                return False
            return partner[rs[0]] == (rs[1] if len(rs) == 2 else rs[0])

        out: list[tuple[float, Step]] = []

        def emit(chosen: list[_Row]) -> None:
            cost, nxt, step = self._price_of(chosen)
            if nxt == target:
                out.append((cost, step))

        self._walk(fits, emit)
        return out

    # -------------------------------------------------- the question
    def query(
        self,
        below: int,
        tests: Budget,
        learned: dict[tuple[State, int], float],
        h: Any,
        at_least: Any,
        need: Any,
        exact: dict[State, float],
    ) -> Answer:
        """Answer the threshold question for plans of at most ``below + 1`` steps.

        ``tests`` is the budget; ``learned`` holds the learned bounds of
        :class:`~mocct_smt.bounds.prices.StepPrices`; ``h`` and ``need`` give
        a state's heuristic and steps needed; ``at_least(s, stop)`` (or None)
        is the heuristic's lazy form
        (:meth:`~mocct_smt.bounds.heuristic.AstarHeuristic.at_least`);
        ``exact`` caches the full heuristic of the states met (filled here,
        at most :data:`MAX_EXACT` of them). A step
        is priced lazily, cheapest facts first: its learned bound, then its
        heuristic, stopped as soon as the step fails the operation test
        (``cut``), then the steps it needs. A failed step only lowers the
        bound returned with a refutation, and every partial value is a
        lower bound of the full one, so the answers are those of the full
        evaluation (``h1`` of a refuted state is a lower bound either way).
        """
        over, cut = tests.over, tests.cut
        guard = self.guard
        combine_max = self.combine_max

        def h_until(s: State, stop: Any) -> float:
            v = exact.get(s)
            if v is not None:
                return v
            v = h(s) if at_least is None else float(at_least(s, stop))
            if at_least is None or not stop(v):  # a value that did not stop the lazy form is the full one
                if len(exact) >= MAX_EXACT:
                    exact.clear()
                exact[s] = v
            return v

        floor_bound = inf  # the least bound of a dropped unit
        dropped: set[Operation] = set()
        h_alone: dict[Operation, float] = {}  # h(s_u) of every unit kept
        for k, row in enumerate(self.rows):
            if not k & 63:
                guard.check()
            c = row.cost
            low = c - MARGIN * max(1.0, c)
            if not cut(low):
                alone = self._alone.get(row.op)
                if alone is None:
                    alone = self._alone[row.op] = self._price_of([row])[1]

                def bound(v: float, c: float = c) -> float:
                    f = (c if c > v else v) if combine_max else c + v
                    return f - MARGIN * max(1.0, abs(f)) if f < inf else inf

                hu = h_until(alone, lambda v, b=bound: cut(b(v)))
                low = bound(hu)
                if not cut(low):
                    h_alone[row.op] = hu
                    continue
            dropped.add(row.op)
            floor_bound = min(floor_bound, low)
        kept: dict[Operation, float] = {}
        best = [inf, inf]  # h1 among the passing steps, least (bound of the) price of all priced steps
        priced = [0]

        def emit(chosen: list[_Row]) -> None:
            if combine_max and len(chosen) > 1:
                low = _max_step_bound(chosen, h_alone)
                if cut(low):
                    best[1] = min(best[1], low)
                    return
            priced[0] += 1
            if not priced[0] & 255:
                guard.check()
            cost, nxt, step = self._price_of(chosen)
            w = self._price(cost, nxt, below, learned, h_until, need, cut)
            if w < best[1]:
                best[1] = w
            if cut(w):
                return
            if not over(w) and w < best[0]:
                best[0] = w
            for op in step:
                old = kept.get(op)
                if old is None or w < old:
                    kept[op] = w

        self._walk(lambda row: row.op not in dropped, emit)
        alive = best[0] < inf
        h1 = best[0] if alive else min(best[1], floor_bound)
        return Answer(alive, h1, kept, [row.op for row in self.rows if row.op not in kept], priced[0])

    @staticmethod
    def _price(
        cost: float, nxt: State, below: int, learned: dict[tuple[State, int], float], h_until: Any, need: Any, cut: Any
    ) -> float:
        """The step's price ``cost + V(nxt, below)``, or a lower bound of it that already fails ``cut``."""
        bound = learned.get((nxt, below))
        if bound is not None and cut(cost + bound):
            return cost + bound
        hn = h_until(nxt, lambda v: cut(cost + v))
        v = hn if bound is None or bound < hn else bound
        if cut(cost + v):
            return cost + v
        if need(nxt) > below:
            return inf
        return cost + v
