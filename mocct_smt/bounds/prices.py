"""Step prices: every step out of a state, priced by its cost plus a bound of where it leads.

A one-step lookahead on an admissible heuristic (:mod:`.heuristic`), with
bounds learned along the way (Learning Real-Time A*): the ``smt`` engine's
dives walk it for incumbents, and its propagator
(:mod:`mocct_smt.engines.smt_bounds`) cuts z3's search with it like a branch
and bound. Nothing here knows z3. The admissibility argument is in
:class:`StepPrices`; :func:`lookahead_bound` is its ``h1`` alone.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from contextlib import contextmanager
from math import inf
from typing import Any

from ..deadline import Deadline, current
from ..model import Instance
from ..steps import Operation, State, Step
from .threshold import Answer, Budget, UnitTable

__all__ = ["PREMISES", "PRICINGS", "StepPrices", "lookahead_bound"]

#: How :meth:`StepPrices.threshold` answers: robot by robot (:mod:`.threshold`), or from
#: every step's price (:meth:`StepPrices.prices`, the reference).
PRICINGS = ("threshold", "enumerate")

#: Lookaheads assume nothing beyond the heuristic they are given (itself obtained with its premises checked).
PREMISES: dict[str, tuple[()]] = {"prices": (), "lookahead": ()}


class StepPrices:
    """Every step out of a state, priced: its cost plus a bound of where it leads.

    Parameters
    ----------
    inst
        The instance.
    h
        An admissible lower bound on the cost from a state to a goal state.
    steps_needed
        A lower bound on the steps still needed from a state, or None.

    Notes
    -----
    For a state ``s`` and a number of steps ``L`` still allowed,
    :meth:`prices` gives

    * ``h1(s, L)``: the minimum over the steps ``s → s'`` of
      ``cost(step) + V(s', L − 1)``; and
    * for every operation ``op`` (a unit's skim set, anchor and destination)
      that some step out of ``s`` contains, the same minimum over the steps
      that contain ``op``.

    ``V(s', L')`` (:meth:`value`) is ``inf`` when ``steps_needed(s') > L'``,
    else the larger of ``h(s')`` and the ``h1(s', L')`` learned when
    ``(s', L')`` was last priced. Learned bounds only grow; when one grows,
    the prices of the states that lead to it are recomputed on their next
    call, so a bound learned deep in z3's search backs up to the states before
    it (as a transposition table's values do), for every path that meets them.

    Admissible, by induction over the pricing calls: ``V(s', L')`` is at most
    the cost of every plan of at most ``L'`` steps from ``s'`` (true of ``h``
    and of ``steps_needed``, and of every learned value by this argument). A
    plan of at most ``L`` steps from a non-goal state ``s`` starts with an
    acting step (idle steps come last and cost 0) to some ``s'``, and the
    rest is a plan of at most ``L − 1`` steps from ``s'``, which costs at
    least ``V(s', L − 1)``. So the plan costs at least its first step's price,
    which is at least ``h1(s, L)`` and at least the price of every operation
    the first step contains. Every step of the step model is enumerated
    (:func:`mocct_smt.steps.successors` with ``every_step``), not only the
    cheapest one to each ``s'``: a step that contains ``op`` may not be the
    cheapest way to its ``s'``. Clearing the tables (past ``_MAX_MEMO``
    states or ``_MAX_ENTRIES`` entries) forgets learned bounds, which only
    weakens them.

    :meth:`step_cost` is the cheapest step from ``s`` to ``s'`` (0 when
    ``s' = s``, an idle step): every step between them costs at least that.

    A state with more than ``max_steps`` steps is not priced (:meth:`prices`
    returns None): with many robots one state has millions of steps, and the
    propagator then falls back to ``h`` alone.
    """

    def __init__(
        self,
        inst: Instance,
        h: Callable[[State], float],
        steps_needed: Callable[[State], int] | None,
        *,
        deadline: Deadline | None = None,
        max_steps: int = 50_000,
        per_operation: bool = True,
        pricing: str = "threshold",
        core: str = "python",
    ) -> None:
        if pricing not in PRICINGS:
            raise ValueError(f"pricing must be one of {', '.join(PRICINGS)}, not {pricing!r}")
        self.inst = inst
        self.per_operation = per_operation
        self.pricing = pricing
        # the unit tables of the threshold question: the compiled ones where built and applicable
        from ..core import unit_table

        self._table_class: Any = unit_table(core, inst.n_sites, inst.n_robots) or UnitTable
        # the compiled unit table walks the same steps as successors() in the same order, on C arrays
        self._tables_walk_steps = pricing == "threshold" and hasattr(self._table_class, "every_step")
        # the solve's deadline (time, memory, Ctrl-C), tightened by ``deadline``, held here
        # because the propagator's callbacks run in z3's thread, where no deadline is active
        self.guard = current() if deadline is None else current().tighter(deadline)
        self.max_steps = max_steps
        self.h = h
        self.steps_needed = steps_needed
        # per state: the cheapest step cost to each next state, every step's
        # (cost, next state, operations), and each next state's (h, steps needed)
        self._expanded: dict[State, _Expansion | None] = {}
        # (state, steps allowed) -> (h1, every operation's price or None until asked for,
        # the step that gives h1); dropped when a next state's learned bound grows
        self._prices: dict[tuple[State, int], _Priced] = {}
        self._linked: set[tuple[State, int]] = set()  # priced keys already in their next states' _parents
        self._needs: dict[State, int] = {}
        # learned bounds: (state, steps allowed) -> a bound above h (class docstring)
        self._learned: dict[tuple[State, int], float] = {}
        self._parents: dict[tuple[State, int], set[tuple[State, int]]] = {}
        self._entries = 0  # steps, next states, parent links and step counts held (_account)
        # per state: its unit options for the threshold question
        self._tables: dict[State, Any] = {}
        self._step_costs: dict[tuple[State, State], float | None] = {}  # step_cost() by the tables
        # the heuristic's lazy form, where it has one (AstarHeuristic.at_least)
        self._at_least: Any = getattr(h, "at_least", None)
        self._exact_h: dict[State, float] = {}  # the full heuristic of the states the tables met
        # the threshold question's answers since a bound was last learned (z3 reaches the same
        # state by the same path again after backtracking: 40 % of the questions on Figure 5 n = 8)
        self._answers: dict[tuple[State, int, float, int, int, int], Answer] = {}

    def expand(self, s: State) -> _Expansion | None:
        """Every step out of ``s`` (see ``_Expansion``); None when there are more than ``max_steps``."""
        if s in self._expanded:
            return self._expanded[s]
        from ..steps import successors

        steps: list[tuple[float, State, Step]] = []
        # one object per next state: successors() builds a new one for every step
        canon: dict[State, State] = {}

        def keep(nxt: State, cost: float, step: Step) -> None:
            steps.append((cost, canon.setdefault(nxt, nxt), step))
            if len(steps) > self.max_steps:
                raise _TooManySteps

        got: _Expansion | None
        try:
            if self._tables_walk_steps:
                walked = self._table(s).every_step(self.max_steps)
                if walked is None:
                    raise _TooManySteps
                best, steps = walked
                if not self.per_operation:
                    steps = [(c, nxt, step) for nxt, (c, step) in best.items()]
            elif self.per_operation:
                best = successors(self.inst, s, self.guard, every_step=keep)
            else:  # h1 alone: the cheapest step to each next state is enough
                best = successors(self.inst, s, self.guard)
                steps = [(c, nxt, step) for nxt, (c, step) in best.items()]
        except _TooManySteps:
            got = None
        else:
            # each next state's heuristic and steps needed, when first asked (_known, _price)
            got = (best, steps, {})
        self._account(1 + (0 if got is None else 2 * len(got[0]) + len(got[1])))
        self._expanded[s] = got
        return got

    @contextmanager
    def until(self, deadline: Deadline) -> Iterator[None]:
        """Within the block, expansions also end (:class:`~mocct_smt.errors.DeadlineReached`) at ``deadline``.

        The dives' own time (``dive_seconds``) is far shorter than the solve's:
        one expansion can take longer than all of it. An expansion cut short
        keeps nothing, so no bound is lost or weakened beyond forgetting it.
        """
        saved = self.guard
        self.guard = saved.tighter(deadline)
        try:
            yield
        finally:
            self.guard = saved

    def _account(self, entries: int) -> None:
        """Count memo entries about to be added; past the cap, forget everything (sound: bounds only weaken)."""
        self._entries += entries
        if len(self._expanded) >= _MAX_MEMO or self._entries > _MAX_ENTRIES:
            self._expanded.clear()
            self._tables.clear()
            self._step_costs.clear()
            self._prices.clear()
            self._needs.clear()
            self._learned.clear()
            self._answers.clear()
            self._parents.clear()
            self._linked.clear()
            self._entries = entries

    def _need(self, s: State) -> int:
        if self.steps_needed is None:
            return 0
        got = self._needs.get(s)
        if got is None:
            got = self.steps_needed(s)
            self._account(1)
            self._needs[s] = got
        return got

    def value(self, s: State, left: int) -> float:
        """A lower bound on every plan of at most ``left`` steps from ``s``: ``h`` or better, if learned."""
        return inf if left < 0 else self._value(s, left, self.h(s), self._need(s))

    def _value(self, s: State, left: int, h: float, need: int) -> float:
        """:meth:`value`, given ``h(s)`` and the steps ``s`` needs."""
        if need > left:
            return inf
        learned = self._learned.get((s, left))
        return h if learned is None or learned < h else learned

    def step_cost(self, s: State, nxt: State) -> float | None:
        """The cheapest step from ``s`` to ``nxt`` (0 for ``nxt == s``); None if there is none."""
        if nxt == s:
            return 0.0
        if s in self._expanded or self.pricing == "enumerate":
            got = self.expand(s)
            if got is None:
                return None
            cheapest = got[0].get(nxt)
            return None if cheapest is None else cheapest[0]
        key = (s, nxt)
        if key in self._step_costs:
            return self._step_costs[key]
        steps = self._steps_to(s, nxt)
        least = None if not steps else min(c for c, _ in steps)
        self._account(1)
        self._step_costs[key] = least  # the propagator asks it for every state of every path
        return least

    def steps_between(self, s: State, nxt: State) -> list[Step] | None:
        """Every step from ``s`` to ``nxt`` (None: there is none, or ``s`` has more than ``max_steps``)."""
        if s in self._expanded or self.pricing == "enumerate":
            got = self.expand(s)
            if got is None or nxt not in got[0]:
                return None
            return [step for _, to, step in got[1] if to == nxt]
        steps = self._steps_to(s, nxt)
        return [step for _, step in steps] if steps else None

    def _steps_to(self, s: State, nxt: State) -> list[tuple[float, Step]] | None:
        """The steps from ``s`` to ``nxt`` with their costs, by ``s``'s unit table (None: too many steps)."""
        table = self._table(s)
        if table.count_steps(self.max_steps) > self.max_steps:
            return None
        out: list[tuple[float, Step]] = table.steps_to(nxt)
        return out

    def _table(self, s: State) -> Any:
        """``s``'s unit table (:mod:`.threshold`), built once."""
        got = self._tables.get(s)
        if got is None:
            got = self._tables[s] = self._table_class(self.inst, s, self.guard)
            self._account(1 + 2 * len(got.rows))  # its rows, and the states of its units alone
        got.guard = self.guard  # the deadline in force now (a dive's is tighter than the solve's)
        return got

    def threshold(self, s: State, left: int, g: float, budget: int, scale: int, slack: int) -> Answer | None:
        """Which operations of ``s`` are over the budget, for plans of at most ``left`` steps from ``s``.

        ``g`` is the path cost to ``s``, ``budget`` the scaled budget of the
        whole plan, ``scale`` the scaled units per distance unit and ``slack``
        the rounding units allowed for (the tests of :class:`.threshold.Budget`).
        With ``pricing="threshold"`` the unit table answers robot by robot
        (:mod:`.threshold`); with ``"enumerate"`` every step's price
        (:meth:`prices`) does. Both give the same ``alive``, ``kept`` and
        ``cut``, and the same ``h1`` when ``alive``. The ``h1`` is learned as
        :meth:`prices` learns it. None when ``s`` has more than ``max_steps``
        steps (not priced, as :meth:`prices`).
        """
        tests = Budget(g, budget, scale, slack)
        if self.pricing == "enumerate":
            return self._enumerated(s, left, tests)
        from ..steps import is_goal

        if is_goal(self.inst, s):
            return Answer(not tests.over(0.0), 0.0, {}, [], 0)
        if left <= 0:
            return Answer(False, inf, {}, [], 0)
        key = (s, left, g, budget, scale, slack)
        known = self._answers.get(key)
        if known is not None:
            self.guard.check()  # the deadline in force ends a question answered before too
            return known._replace(priced=0)  # the same question, nothing learned since: the same answer
        table = self._table(s)
        if table.count_steps(self.max_steps) > self.max_steps:
            return None
        got: Answer = table.query(left - 1, tests, self._learned, self.h, self._at_least, self._need, self._exact_h)
        self._learn(s, left, got.h1)
        if len(self._answers) >= _MAX_MEMO:
            self._answers.clear()
        self._answers[key] = got
        return got

    def _enumerated(self, s: State, left: int, tests: Budget) -> Answer | None:
        """:meth:`threshold` from every step's price (the reference)."""
        priced = self.prices(s, left)
        if priced is None:
            return None
        h1, per_op = priced
        over, cut = tests.over, tests.cut
        kept = {op: w for op, w in per_op.items() if not cut(w)}
        rows = self._expanded.get(s)
        count = 0 if rows is None else len(rows[1])
        return Answer(not over(h1), h1, kept, [op for op in per_op if op not in kept], count)

    def prices(self, s: State, left: int) -> tuple[float, dict[Operation, float]] | None:
        """``(h1(s, left), {op: price})`` of the class docstring (``inf``: no plan).

        None when ``s`` has more than ``max_steps`` steps (not priced).
        """
        got = self._price(s, left, True)
        if got is None:
            return None
        assert got[1] is not None
        return got[0], got[1]

    def h1(self, s: State, left: int) -> float | None:
        """``h1(s, left)`` alone (learned as :meth:`prices` would); None when ``s`` is not priced."""
        got = self._price(s, left, False)
        return None if got is None else got[0]

    def _price(self, s: State, left: int, with_ops: bool) -> _Priced | None:
        """:meth:`prices` with the cheapest step (cost, next state, step) that gives ``h1``.

        With ``with_ops=False`` the operations' prices may be left out (None):
        the dives need ``h1`` and its step alone, and the operations' prices
        are made when the propagator first asks for them.
        """
        from ..steps import is_goal

        if is_goal(self.inst, s):
            return 0.0, {}, None
        if left <= 0:
            return inf, {}, None
        key = (s, left)
        got = self._prices.get(key)
        if got is not None and (got[1] is not None or not with_ops):
            return got
        expanded = self.expand(s)
        if expanded is None:
            return None
        cheapest, rows, known = expanded
        learned = self._learned
        below = left - 1
        values: dict[State, float] = {}
        h1 = inf
        arg: tuple[float, State, Step] | None = None
        # h1 alone (the dives): a next state whose step alone costs h1 so far, or whose
        # heuristic, lazily, takes it there, cannot give a smaller h1 (every value is >= 0)
        lazy = not with_ops and self._at_least is not None and self.pricing == "threshold"
        for nxt, (c, step) in cheapest.items():  # _value, inlined: the dives' hot loop
            got_h = known.get(nxt)
            if lazy and got_h is None:
                if c >= h1:
                    continue
                self.guard.check()
                if c + self._at_least(nxt, lambda v, c=c, h1=h1: c + v >= h1) >= h1:
                    continue
            h, need = got_h if got_h is not None else self._known(known, nxt)
            if need > below:
                v = inf
            else:
                bound = learned.get((nxt, below))
                v = h if bound is None or bound < h else bound
            values[nxt] = v
            if c + v < h1:
                h1 = c + v
                arg = (c, nxt, step)
        per_op: dict[Operation, float] | None = None
        if with_ops:
            per_op = {}
            if self.per_operation:
                for c, nxt, step in rows:
                    w = c + values[nxt]
                    for op in step:
                        old = per_op.get(op)
                        if old is None or w < old:
                            per_op[op] = w
        got = (h1, per_op, arg)
        self._prices[key] = got
        self._account(len(cheapest) + (0 if per_op is None else len(per_op)))
        if key not in self._linked:
            self._linked.add(key)
            for nxt in cheapest:
                self._parents.setdefault((nxt, below), set()).add(key)
        self._learn(s, left, h1)
        return got

    def _known(self, known: dict[State, tuple[float, int]], nxt: State) -> tuple[float, int]:
        """``(h(nxt), steps needed)``, kept in ``known`` (the state's expansion's)."""
        # with 15 objects and 2 robots, 40,000 next states' heuristics took 70 s, far
        # more than the steps, so the deadline is checked here too
        self.guard.check()
        got = known[nxt] = (self.h(nxt), self._need(nxt))
        return got

    def dive(
        self, s: State, left: int, cutoff: float = inf
    ) -> tuple[tuple[Step, ...], float] | None:
        """A plan of at most ``left`` steps from ``s``, greedy on the prices, and its cost.

        From each state it takes the step of the least price (its cost plus
        :meth:`value` of where it leads, the first such step on a tie) until a
        goal state; None at a dead end, at a state with more than
        ``max_steps`` steps, when no step is left, or once the cost so far
        plus the bound of the state reached is at least ``cutoff`` (a plan
        through there cannot beat an incumbent of that cost). Every state on
        the way is priced, and then priced again from the last back to ``s``,
        so what the dive learned (a dead end, a state dearer than its bound
        said) backs up to ``s`` at once: a trial of Korf's Learning Real-Time
        A*. Repeated dives raise ``h1(s, left)`` towards the optimum and their
        plans fall towards it; where the bound is exact along the way, the
        first dive is optimal. The plan is one of the step model (its steps
        come from :func:`~mocct_smt.steps.successors`).
        """
        from ..steps import is_goal

        plan: list[Step] = []
        path: list[tuple[State, int]] = []
        cost = 0.0
        found = True
        while not is_goal(self.inst, s):
            if left <= 0:
                self._learn(s, 0, inf)  # no step left and not a goal: a dead end, so the last choice was wrong
                found = False
                break
            priced = self._price(s, left, False)
            if priced is None:
                found = False
                break
            path.append((s, left))
            h1, _, best = priced
            if best is None or cost + h1 >= cutoff:
                found = False  # a dead end, or nothing cheaper than the incumbent through here
                break
            c, s, step = best
            plan.append(step)
            cost += c
            left -= 1
        for state, steps_left in reversed(path):
            self.h1(state, steps_left)  # back up what the later states learned
        return (tuple(plan), cost) if found else None

    def _learn(self, s: State, left: int, bound: float) -> None:
        """Keep ``bound`` for ``(s, left)`` if it beats what is known; the parents' prices are then stale."""
        key = (s, left)
        if bound <= self._learned.get(key, 0.0) or bound <= self.h(s):
            return
        self._learned[key] = bound
        self._answers.clear()  # asked again, a question may now be answered otherwise
        for parent in self._parents.get(key, ()):
            self._prices.pop(parent, None)


#: What :class:`StepPrices` keeps of one state: the cheapest step (cost, step) to each
#: next state, every step (cost, next state, operations), and each next
#: state's heuristic and steps needed.
_Expansion = tuple[
    dict[State, tuple[float, Step]], list[tuple[float, State, Step]], dict[State, tuple[float, int]]
]


#: What :meth:`StepPrices._price` keeps per (state, steps allowed): ``h1``, the
#: operations' prices (None until asked for), and the step (cost, next state, step) of ``h1``.
_Priced = tuple[float, dict[Operation, float] | None, tuple[float, State, Step] | None]


class _TooManySteps(Exception):
    """A state with more steps than :class:`StepPrices` prices."""


#: Memo entries (states) kept before the tables are cleared: the propagator asks for states without end.
_MAX_MEMO = 200_000
#: Memo entries (steps, next states, parent links, step counts; about 250 bytes each) kept before
#: the tables are cleared: with three robots a state has thousands of steps and successors, and
#: without a cap the memo grew by ~30 MB/s (a 77 s proof of 7 objects, 3 robots peaked at 2.3 GB;
#: with this cap 1.0 GB, same time; with 2M, 0.6 GB but the proof took over 90 s).
_MAX_ENTRIES = 4_000_000


def lookahead_bound(
    inst: Instance, h: Callable[[State], float], steps_needed: Callable[[State], int] | None
) -> Callable[[State, int], float]:
    """``h1(s, L)``: the cheapest first step from ``s`` plus ``h`` of where it leads.

    Parameters
    ----------
    inst
        The instance.
    h
        An admissible lower bound on the cost from a state to a goal state.
    steps_needed
        A lower bound on the steps still needed from a state, or None.

    Returns
    -------
    Callable
        ``h1(s, L)``, a lower bound on the cost of every plan of at most ``L``
        steps from ``s`` to a goal state (``inf``: none exists); the argument
        is :class:`StepPrices`'. It is at least ``h(s)`` when ``h`` is
        consistent, so it is never weaker than ``h``, and one conflict on
        ``s`` refutes every step out of ``s`` at once.
    """
    prices = StepPrices(inst, h, steps_needed, max_steps=10**12, per_operation=False)

    def h1(s: State, left: int) -> float:
        got = prices.prices(s, left)
        assert got is not None  # no cap on the steps
        return got[0]

    return h1
