"""Lower bounds inside the ``smt`` engine: a z3 user propagator over the encoding's states.

The encoding (:mod:`mocct_smt.encode`) states costs as one-way implications
(``act → rest ≥ k``, ``pos ∧ anchor → app ≥ d``): they say what a step costs
*once* its actions are decided, and nothing about steps not yet decided. So
without help z3 learns that a partial plan is too expensive only when the
whole plan is decided, and every proof is an enumeration.

:class:`StateBoundPropagator` tells it earlier. It watches the Booleans that
describe each encoded state ``t`` (where every object and every robot is, and
which robots are docked). As soon as the trail fixes all of them, the state
``s_t`` is known, and the propagator adds the consequence

    ``goal_T → c[t] + … + c[T−1] ≥ bound(s_t)``        (T: the horizon being solved)

justified by exactly the literals that fix ``s_t``. ``bound`` is the admissible
heuristic of the ``astar`` engine (:func:`mocct_smt.engines.astar.astar_heuristic`:
the requirement, pair and walk bounds, with their proofs in that module), in
scaled units, rounded down, less one unit for every rounded term of the
remaining steps. When the heuristic says no plan exists from ``s_t``, or
:func:`~mocct_smt.engines.astar.steps_lower_bound` says more than ``T − t``
steps are still needed, the consequence is ``¬goal_T``.

Why this is sound
-----------------
Take any model of the encoding at horizon ``T`` in which ``goal_T`` holds and
the state literals of step ``t`` are as in the explanation. Then the decoded
plan's state after ``t`` steps is ``s_t`` (the literals are the one-hot truth
of that state), and its steps ``t .. T−1`` are a plan from ``s_t`` to a goal
state of at most ``T − t`` steps (idle steps cost 0). Their true cost is at
least ``h(s_t)`` (admissibility), and each step's encoded cost is at least its
true cost times the scale, less one unit per rounded-down term (the
encoding's :meth:`~mocct_smt.encode.Encoding.rounding_slack`). So the
consequence holds in every such model: adding it removes no plan, and the
optimum of the encoding is unchanged. Every consequence names the goal
literal of its horizon, so it stays true when the horizon grows and the goal
moves to a later step. The steps bound is sound the same way: a plan from
``s_t`` needs at least that many more steps.

Cutting by the budget
---------------------
The engine minimises by asserting ``Σ c ≤ B`` for good (``B``: one unit
below the best plan found, or the caller's upper bound) and asking again, so
every later model costs at most ``B``. With :class:`StepPrices` the
propagator uses that budget as a branch and bound does:

* ``g``, the path cost of the fixed states ``s_0 … s_t``, is the sum of the
  cheapest steps between consecutive states (0 for an idle step). Every step
  of the step model between two states costs at least that, so every model
  with those states has a true prefix cost of at least ``g``;
* if ``g + h(s_t)``, or ``g + h1(s_t)`` (every step out of ``s_t`` priced:
  its cost plus the bound of where it leads), exceeds ``B`` once rounding is
  allowed for, the state is refuted: a conflict explained by the literals that
  fix ``s_1 … s_t`` and the goal literal;
* otherwise every action of step ``t`` whose operation's price (the cheapest
  step out of ``s_t`` that contains it, plus the bound of where that step
  leads) exceeds ``B − g`` is propagated false, with the same explanation;
* the prices also steer: step ``t``'s actions are decided cheapest price
  first, so the first plans z3 finds are the greedy ones.

Sound: in a model with those literals, the plan's true cost is at least ``g``
plus the true cost of the rest, which is at least the price (the proof of
:class:`StepPrices`); its encoded cost is at least the true cost times the
scale less ``T·u`` (one unit per rounded term) and one more unit for the float
evaluation; so the encoded cost exceeds ``B``, and no model of the solver
(which asserts ``Σ c ≤ B``) is lost. The cuts are implied by the encoding, the
goal and the budget: they remove no plan the budget allows. The bounds that
prices use are :class:`StepPrices`' learned ones, which are admissible by the
same induction. An action whose operation the step model does not know from
``s_t`` is left to the encoding (it refutes it itself), so any mismatch
between the two descriptions can only lose a cut, never a plan.

Two steps where one would do
----------------------------
With ``step_units`` (the encoding's least scaled cost of a step from a
state), the propagator refutes three consecutive fixed states
``s_{t−2} → s_{t−1} → s_t`` of two acting steps when one step of the step
model goes from ``s_{t−2}`` to ``s_t`` at a scaled cost no greater than the
two cheapest steps between them: the explanation is the literals that fix
the three states. Under ``combine: sum`` this removes every order of the
same independent actions (A then B, B then A) but the one where they share
a step, and under either combine a bundle carried twice where once would do.

Sound, though it removes plans: replacing the two steps of such a plan by
that one step (and an idle step at the end) gives a plan of the step model
with the same final state, one acting step fewer, and a scaled total no
greater (the model's step costs are at least the cheapest, the replacement
takes the cheapest). If the encoding's symmetry breaking excludes the new
plan, it holds its twin with the two interchangeable robots swapped, of the
same cost. Repeating on the fewer acting steps ends at a plan no such cut
removes, and the budget cuts only remove plans above the budget. So the
encoding's optimum in scaled units is unchanged — the ``K`` the exported
question is asked with — as is every bound the engine reports. The cut names
neither the goal nor the budget: it holds at every horizon.

These consequences are engine-only: the SMT-LIB export
(:mod:`mocct_smt.encode.smtlib`) is the encoding without them, and a
consequence is implied by the encoding (it removes no model with the goal),
or by the encoding and the budget, which the exported question states as its
bound, so the exported question — ``sat`` at the optimum, ``unsat`` one unit
below — has the same answer with or without them.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from math import floor, inf
from typing import Any

from ..deadline import current
from ..errors import DeadlineReached
from ..model import Instance
from ..steps import Operation, State, Step, initial_state

__all__ = ["StepPrices", "lookahead_bound", "make_propagator", "release_propagators"]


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
        deadline: float | None = None,
        max_steps: int = 50_000,
        per_operation: bool = True,
    ) -> None:
        self.inst = inst
        self.per_operation = per_operation
        self.deadline = deadline
        # the solve's deadline (time, memory, Ctrl-C), held here because the
        # propagator's callbacks run in z3's thread, where no deadline is active
        self.guard = current()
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
            if self.per_operation:
                best = successors(self.inst, s, self.deadline, every_step=keep)
            else:  # h1 alone: the cheapest step to each next state is enough
                best = successors(self.inst, s, self.deadline)
                steps = [(c, nxt, step) for nxt, (c, step) in best.items()]
        except _TooManySteps:
            got = None
        else:
            # the heuristic of every next state: with 15 objects and 2 robots, 40,000 of
            # them took 70 s, far more than the steps, so the deadline is checked here too
            deadline = self.deadline
            known: dict[State, tuple[float, int]] = {}
            for nxt in best:
                if deadline is not None and time.perf_counter() >= deadline:
                    raise DeadlineReached
                self.guard.check()
                known[nxt] = (self.h(nxt), self._need(nxt))
            got = (best, steps, known)
        self._account(1 + (0 if got is None else 2 * len(got[0]) + len(got[1])))
        self._expanded[s] = got
        return got

    @contextmanager
    def until(self, deadline: float | None) -> Iterator[None]:
        """Within the block, expansions also end (:class:`~mocct_smt.errors.DeadlineReached`) at ``deadline``.

        The dives' own time (``dive_seconds``) is far shorter than the solve's:
        one expansion can take longer than all of it. An expansion cut short
        keeps nothing, so no bound is lost or weakened beyond forgetting it.
        """
        saved = self.deadline
        if deadline is not None:
            self.deadline = deadline if saved is None else min(saved, deadline)
        try:
            yield
        finally:
            self.deadline = saved

    def _account(self, entries: int) -> None:
        """Count memo entries about to be added; past the cap, forget everything (sound: bounds only weaken)."""
        self._entries += entries
        if len(self._expanded) >= _MAX_MEMO or self._entries > _MAX_ENTRIES:
            self._expanded.clear()
            self._prices.clear()
            self._needs.clear()
            self._learned.clear()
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
        got = self.expand(s)
        if got is None:
            return None
        cheapest = got[0].get(nxt)
        return None if cheapest is None else cheapest[0]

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
        for nxt, (c, step) in cheapest.items():  # _value, inlined: the dives' hot loop
            h, need = known[nxt]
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


def make_propagator(
    solver: Any,
    inst: Instance,
    bound: Callable[[State], float],
    deep_bound: Callable[[State, int], float] | None,
    steps_needed: Callable[[State], int] | None,
    scale: int,
    slack_per_step: int,
    steer: bool = False,
    prices: StepPrices | None = None,
    step_units: Callable[[State, Step], int] | None = None,
) -> Any:
    """A :class:`StateBoundPropagator` on ``solver`` (built here so that z3 is imported lazily).

    Parameters
    ----------
    solver
        The z3 solver the encoding is asserted into.
    inst
        The instance.
    bound
        ``bound(s)``: an admissible lower bound on the cost from ``s`` to a goal state.
    deep_bound
        ``deep_bound(s, L)``: a stronger, dearer one for plans of at most ``L``
        steps (:func:`lookahead_bound`), used from the second time the trail
        fixes the same state: the first bound did not end that branch then.
    steps_needed
        A lower bound on the steps still needed from a state, or None.
    scale
        Scaled units per distance unit.
    slack_per_step
        Scaled units the encoding's rounding may undershoot one step's true cost by.
    steer
        Decide the action literals step by step, earliest step first.
    prices
        With it, and a budget (:meth:`StateBoundPropagator.set_budget`), the
        propagator also cuts like a branch and bound (the module docstring's
        "Cutting by the budget").
    step_units
        ``step_units(s, step)``: the least scaled cost the encoding allows
        ``step`` from ``s``. With it (and ``prices``), two acting steps that
        one step of no greater cost can replace are cut (the module
        docstring's "Two steps where one would do").
    """
    import ctypes

    import z3

    core = z3.z3core
    ref = solver.ctx.ref()
    _NO_ASTS = (z3.Ast * 0)()

    class InertPropagator(z3.UserPropagateBase):
        """What a clone of the solver gets: no bounds (they only prune, so the clone is still sound)."""

        def __init__(self, ctx: Any) -> None:
            super().__init__(None, ctx)

        def push(self) -> None:
            pass  # nothing to undo: this propagator watches no term

        def pop(self, num_scopes: int) -> None:
            pass

        def fresh(self, new_ctx: Any) -> Any:
            return InertPropagator(new_ctx)

    class StateBoundPropagator(z3.UserPropagateBase):
        """The propagator of the module docstring (z3's ``UserPropagateBase``)."""

        def __init__(self) -> None:
            super().__init__(solver)
            # z3's Python wrapper builds two expression objects per fixed literal; with
            # hundreds of thousands of them that overhead dominated. The raw callback
            # gets the literal's and the value's addresses, which identify them (z3
            # hash-conses terms, and every watched term is kept alive in ``exprs``).
            self._true = z3.BoolVal(True, solver.ctx)
            self._true_ptr = self._true.as_ast().value
            self._raw_fixed = z3.z3core.Z3_fixed_eh(self._on_fixed)
            z3.z3core.Z3_solver_propagate_fixed(self.ctx_ref(), solver.solver, self._raw_fixed)
            # ast id -> (step, kind, a, b): kind 0 object a at site b, 1 robot a at b, 2 dock a-b
            self.watch: dict[int, tuple[int, int, int, int]] = {}
            self.exprs: dict[int, Any] = {}
            self.states: list[_PartialState] = []
            self.trail: list[tuple[int, int, int, int, Any]] = []
            self.limits: list[int] = []
            self.costs: list[Any] = []  # step cost terms c[t]
            self.goal: Any = None
            self.horizon = 0
            self.memo: dict[State, tuple[float, int]] = {}
            self.propagations = 0
            self.pruned = 0
            # steering: each step's action literals, cheapest first, and which are fixed
            self.step_acts: list[list[Any]] = []
            self.act_step: dict[int, int] = {}
            self.act_fixed: dict[int, bool] = {}  # fixed action literals (ast id) and their values
            # branch and bound: each step's operation -> action literal, the budget
            # per step: operation -> (ast id, literal, its negation)
            self.step_ops: list[dict[Operation, tuple[int, Any, Any]]] = []
            self.budget: int | None = None
            self.s0 = initial_state(inst)
            self.goal_key: int | None = None
            self.goal_fixed = False
            self.cuts = 0
            self.error: BaseException | None = None  # raised inside a callback
            self.merges = 0
            self.scaled_memo: dict[tuple[State, State], int | None] = {}
            # per step: its action literals (ast id, literal) in price order, while its state is fixed
            self.order: list[list[tuple[int, Any]] | None] = []
            if steer:
                self.add_decide(self._decide)

        # -------------------------------------------------- registration
        def watch_state(self, t: int, x: dict[tuple[int, int], Any], pos: dict[tuple[int, int], Any],
                        dock: dict[tuple[int, int], Any]) -> None:
            """Watch the state literals of step ``t`` (Python booleans are decided already)."""
            while len(self.states) <= t:
                self.states.append(_PartialState(inst))
            st = self.states[t]
            for kind, table in ((0, x), (1, pos), (2, dock)):
                for (a, b), v in table.items():
                    if isinstance(v, bool):
                        if v or kind == 2:
                            st.set(kind, a, b, v, None)
                        continue
                    key = v.as_ast().value
                    if key in self.watch:
                        continue
                    self.watch[key] = (t, kind, a, b)
                    self.exprs[key] = v
                    self.add(v)

        def watch_actions(self, t: int, acts: list[tuple[Operation, Any]]) -> None:
            """Step ``t``'s action literals with their operations, in the order to steer z3 in.

            With ``steer``, z3 decides them before later steps'; with ``prices``,
            they are the literals the budget cuts.
            """
            while len(self.step_ops) <= t:
                self.step_ops.append({})
            if prices is not None:
                self.step_ops[t] = {
                    op: (v.as_ast().value, v, z3.BoolRef(core.Z3_mk_not(ref, v.ast), solver.ctx))
                    for op, v in acts
                    if not isinstance(v, bool)
                }
            if not steer and prices is None:
                return
            while len(self.step_acts) <= t:
                self.step_acts.append([])
            for _, v in acts:
                if isinstance(v, bool):
                    continue
                key = v.as_ast().value
                self.step_acts[t].append(v)
                self.act_step[key] = t
                self.exprs[key] = v
                self.add(v)

        def _decide(self, e: Any, idx: int, phase: int) -> None:
            try:
                self._steer(e)
            except BaseException as exc:  # as in _on_fixed
                if self.error is None:
                    self.error = exc
                z3.z3core.Z3_interrupt(self.ctx_ref())

        def _steer(self, e: Any) -> None:
            for t, acts in enumerate(self.step_acts):
                nxt = t + 1
                if nxt < len(self.states) and self.states[nxt].complete():
                    continue
                order = self.order[t] if t < len(self.order) else None
                if order is not None:
                    for key, v in order:
                        if key not in self.act_fixed:
                            if not v.eq(e):
                                self.next_split(v, 0, 1)
                            return
                for v in acts:
                    if v.as_ast().value not in self.act_fixed:
                        if not v.eq(e):
                            self.next_split(v, 0, 1)
                        return
                return

        def set_horizon(self, costs: list[Any], goal: Any) -> None:
            """The step costs and the goal literal of the horizon about to be solved."""
            self.costs = list(costs)
            self.goal = goal
            self.horizon = len(costs)
            self.suffix = [z3.Sum(self.costs[t:]) if t < len(costs) - 1 else self.costs[t]
                           for t in range(len(costs))]
            if prices is not None and not isinstance(goal, bool):
                key = goal.as_ast().value
                if key not in self.exprs:
                    self.exprs[key] = goal
                    self.add(goal)
                self.goal_key = key
                self.goal_fixed = False
                root = prices.prices(self.s0, self.horizon)
                if root is not None:
                    self._rank(0, root[1])

        def set_budget(self, units: int | None) -> list[Any]:
            """Every model from now on has a scaled total cost of at most ``units`` (asserted).

            Returns the cuts of the first step's actions (the initial state is
            decided, so they are plain constraints for the caller to assert).
            """
            self.budget = units
            if prices is None or units is None or not self.step_ops or self.goal is None:
                return []
            root = prices.prices(self.s0, self.horizon)
            if root is None:
                return []
            h1, per_op = root
            slack = self.horizon * slack_per_step + 1
            if h1 == inf or floor(h1 * scale) - slack > units:
                return [z3.Not(self.goal)]
            out = []
            for op, (_, v, _) in self.step_ops[0].items():
                w = per_op.get(op)
                if w is not None and (w == inf or floor(w * scale) - slack > units):
                    out.append(z3.Implies(self.goal, z3.Not(v)))
            self.cuts += len(out)
            return out

        # -------------------------------------------------- z3 callbacks
        def push(self) -> None:
            self.limits.append(len(self.trail))

        def pop(self, num_scopes: int) -> None:
            target = self.limits[len(self.limits) - num_scopes]
            del self.limits[len(self.limits) - num_scopes :]
            while len(self.trail) > target:
                t, kind, a, b, _ = self.trail.pop()
                if t == -2:
                    self.goal_fixed = False
                elif t < 0:
                    self.act_fixed.pop(kind, None)
                else:
                    self.states[t].unset(kind, a, b)
                    if t < len(self.order):
                        self.order[t] = None

        def fresh(self, new_ctx: Any) -> Any:
            # z3 clones the solver for some tactics; the clone searches the plain
            # encoding (the bounds only prune, so leaving them out stays sound)
            return InertPropagator(new_ctx)

        def _on_fixed(self, _ctx: Any, cb: Any, eid: int, value: int) -> None:
            old: Any = getattr(self, "cb")  # noqa: B009 (set by z3's base class)
            self.cb = cb
            try:
                self._fixed(eid, value == self._true_ptr)
            except BaseException as exc:
                # ctypes would print and drop it: keep it, stop the check, re-raise after it
                if self.error is None:
                    self.error = exc
                z3.z3core.Z3_interrupt(self.ctx_ref())
            finally:
                self.cb = old

        def _fixed(self, eid: int, is_true: bool) -> None:
            info = self.watch.get(eid)
            if info is None:
                if eid == self.goal_key:
                    if is_true and not self.goal_fixed:
                        self.goal_fixed = True
                        self.trail.append((-2, 0, 0, 0, None))
                    return
                if eid in self.act_step and eid not in self.act_fixed:
                    self.act_fixed[eid] = is_true
                    self.trail.append((-1, eid, 0, 0, None))
                return
            t, kind, a, b = info
            if kind != 2 and not is_true:
                return  # one-hot: the true literal decides
            st = self.states[t]
            if not st.set(kind, a, b, is_true, eid):
                return
            self.trail.append((t, kind, a, b, None))
            if st.complete() and 0 < t < self.horizon:
                self._bound(t, st)

        # -------------------------------------------------- the bound
        def _bound(self, t: int, st: _PartialState) -> None:
            state = st.state()
            left = self.horizon - t
            got = self.memo.get(state)
            if got is None:
                h = bound(state)
                need = steps_needed(state) if steps_needed is not None else 0
                self.memo[state] = (h, need)
            else:
                h, need = got
                if deep_bound is not None and h < inf:
                    h = max(h, deep_bound(state, left))
            ids = [self.exprs[eid] for eid in st.reasons()]
            if h == inf or t + need > self.horizon:
                self.pruned += 1
                self.propagate(z3.Not(self.goal), ids)
                return
            if step_units is not None and prices is not None and self._merge_cut(t, state):
                return
            if prices is not None:
                h1 = self._cut(t, state, h)
                if h1 is None:
                    return
                if h1 == inf:  # no step out of here can still finish: a dead end
                    self.pruned += 1
                    self.propagate(z3.Not(self.goal), ids)
                    return
                h = max(h, h1)
            units = floor(h * scale) - left * slack_per_step - 1
            if units <= 0:
                return
            self.propagations += 1
            self.propagate(z3.Implies(self.goal, self.suffix[t] >= units), ids)

        def _rank(self, t: int, per_op: dict[Operation, float]) -> None:
            """Steer step ``t`` by the prices: its cheapest actions first (best-first children)."""
            if not steer or t >= len(self.step_ops):
                return
            ranked = sorted(
                (w, key, v) for op, (key, v, _) in self.step_ops[t].items()
                if (w := per_op.get(op)) is not None and w < inf
            )
            while len(self.order) <= t:
                self.order.append(None)
            self.order[t] = [(key, v) for _, key, v in ranked]

        def _cut(self, t: int, state: State, h: float) -> float | None:
            """Branch and bound on the budget (module docstring, "Cutting by the budget").

            ``h`` is the heuristic of ``state``. Returns None when ``state`` is
            refuted, else ``h1(state)`` (the state is expanded only when
            ``h`` does not refute it, as a forward search would).
            """
            assert prices is not None
            g = self._path_cost(t, state) if self.budget is not None and self.goal_fixed else None
            if g is not None and self.budget is not None:
                slack = self.horizon * slack_per_step + 1
                if floor((g + h) * scale) - slack > self.budget:
                    self._refute(t)
                    return None
            priced = prices.prices(state, self.horizon - t)
            if priced is None:
                return h  # too many steps to price: the heuristic alone
            h1, per_op = priced
            self._rank(t, per_op)
            if g is None or self.budget is None:
                return h1
            if h1 == inf or floor((g + h1) * scale) - slack > self.budget:
                self._refute(t)
                return None
            if t >= len(self.step_ops):
                return h1
            fixed = self.act_fixed
            limit = (self.budget + slack + 1) / scale - g  # a price at or above it is cut
            arr: Any = None
            cb = None
            for op, (key, _, neg) in self.step_ops[t].items():
                w = per_op.get(op)
                if w is None or fixed.get(key) is False:
                    continue  # no step from here contains it (the encoding refutes it), or refuted
                if w >= limit and (w == inf or floor((g + w) * scale) - slack > self.budget):
                    if arr is None:
                        ids = self._path_reasons(t)
                        arr = (z3.Ast * len(ids))(*[x.ast for x in ids])
                        cb = ctypes.c_void_p(self.cb)
                    self.cuts += 1
                    # self.propagate(neg, ids) without its per-call conversions
                    core.Z3_solver_propagate_consequence(ref, cb, len(ids), arr, 0, _NO_ASTS, _NO_ASTS, neg.ast)
            return h1

        def _merge_cut(self, t: int, state: State) -> bool:
            """Refute states ``t−2, t−1, t`` when one step from ``t−2`` to ``t`` costs no more than the two."""
            if t < 2:
                return False
            a = self._fixed_state(t - 2)
            b = self._fixed_state(t - 1)
            if a is None or b is None or a == b or b == state:
                return False  # not known yet, or an idle step (nothing to merge)
            direct = self._scaled_min(a, state)
            if direct is None:
                return False
            first = self._scaled_min(a, b)
            second = self._scaled_min(b, state)
            if first is None or second is None or direct > first + second:
                return False
            ids: list[Any] = []
            for k in range(max(1, t - 2), t + 1):
                ids.extend(self.exprs[eid] for eid in self.states[k].reasons())
            self.merges += 1
            self.conflict(ids)
            return True

        def _fixed_state(self, k: int) -> State | None:
            if k == 0:
                return self.s0
            st = self.states[k]
            return st.state() if st.complete() else None

        def _scaled_min(self, a: State, c: State) -> int | None:
            """The least scaled cost of a step from ``a`` to ``c`` (None: there is none, or not known)."""
            key = (a, c)
            if key in self.scaled_memo:
                return self.scaled_memo[key]
            assert prices is not None and step_units is not None
            expanded = prices.expand(a)
            got: int | None = None
            if expanded is not None and c in expanded[0]:
                got = min(step_units(a, step) for _, nxt, step in expanded[1] if nxt == c)
            if len(self.scaled_memo) >= _MAX_MEMO:
                self.scaled_memo.clear()
            self.scaled_memo[key] = got
            return got

        def _path_cost(self, t: int, state: State) -> float | None:
            """The cheapest cost of steps through the fixed states ``0 .. t`` (None: not all fixed)."""
            assert prices is not None
            g = 0.0
            prev = self.s0
            for k in range(1, t + 1):
                cur = self._fixed_state(k) if k < t else state
                if cur is None:
                    return None
                c = prices.step_cost(prev, cur)
                if c is None:
                    return None  # not a step: the encoding refutes it itself
                g += c
                prev = cur
            return g

        def _path_reasons(self, t: int) -> list[Any]:
            """The literals that fix states ``1 .. t``, and the goal literal."""
            assert self.goal_key is not None  # cuts only run once the goal literal is fixed
            ids = [self.exprs[self.goal_key]]
            for k in range(1, t + 1):
                ids.extend(self.exprs[eid] for eid in self.states[k].reasons())
            return ids

        def _refute(self, t: int) -> None:
            self.cuts += 1
            self.conflict(self._path_reasons(t))

    return StateBoundPropagator()


def release_propagators(solver: Any) -> None:
    """Let go of the user propagators z3's Python API holds for ``solver``, once it is done.

    ``z3.UserPropagateBase`` registers every propagator in a module-global
    table (``z3.z3._prop_closures``) that nothing ever empties, so each
    propagator, and through it the solver, its context and every term and
    memo table of a solve, stayed alive for the life of the process: about
    25 MB per small solve, gigabytes over a test session or a long-lived
    caller.

    The solver is reset first, while its propagator still answers z3's
    ``pop`` callbacks (z3 pops the search's scopes then, or when the solver
    is freed, possibly after an interrupted check); the table entry is then
    replaced by :class:`_Released`, which answers any late ``push``/``pop``.
    Entries are replaced rather than deleted: z3 numbers a new entry
    ``len(table) + 3``, so a deletion would hand a live propagator's number
    to the next one.

    Parameters
    ----------
    solver
        The z3 solver the propagators were made for; no check on it may be
        running (the caller joins the check's thread first). It is empty
        afterwards (read its statistics before).
    """
    import z3

    table = getattr(z3.z3, "_prop_closures", None)
    if table is None:
        return
    keys = [k for k, p in list(table.bases.items()) if getattr(p, "solver", None) is solver]
    if not keys:
        return
    solver.reset()
    for key in keys:
        table.bases[key] = _Released()


class _Released:
    """What z3's table of propagators holds for a finished solve: late ``push``/``pop`` do nothing."""

    solver = None
    cb: Any = None

    def push(self) -> None:
        pass

    def pop(self, num_scopes: int) -> None:
        pass


class _PartialState:
    """The part of one encoded state that the trail has fixed so far."""

    def __init__(self, inst: Instance) -> None:
        self.n_rob = inst.n_robots
        self.obj: list[int] = [-1] * inst.n_objects
        self.rob: list[int] = [-1] * self.n_rob
        pairs = [(r, q) for r in range(self.n_rob) for q in range(r + 1, self.n_rob)]
        self.dock: dict[tuple[int, int], bool | None] = {p: None for p in pairs}
        # the literal (ast id; None when decided) behind each known part
        self.why: dict[tuple[int, int, int], int | None] = {}
        self.total = inst.n_objects + self.n_rob + len(pairs)
        self._built: State | None = None  # state(), kept until a literal changes

    def set(self, kind: int, a: int, b: int, value: bool, eid: int | None) -> bool:
        """Record a fixed literal; False when it adds nothing (already known)."""
        self._built = None
        if kind == 0:
            if self.obj[a] != -1:
                return False
            self.obj[a] = b
            self.why[0, a, 0] = eid
        elif kind == 1:
            if self.rob[a] != -1:
                return False
            self.rob[a] = b
            self.why[1, a, 0] = eid
        else:
            if self.dock[a, b] is not None:
                return False
            self.dock[a, b] = value
            self.why[2, a, b] = eid
        return True

    def unset(self, kind: int, a: int, b: int) -> None:
        self._built = None
        if kind == 0:
            self.obj[a] = -1
            del self.why[0, a, 0]
        elif kind == 1:
            self.rob[a] = -1
            del self.why[1, a, 0]
        else:
            self.dock[a, b] = None
            del self.why[2, a, b]

    def complete(self) -> bool:
        return len(self.why) == self.total

    def state(self) -> State:
        if self._built is None:
            partner = list(range(self.n_rob))
            for (r, q), v in self.dock.items():
                if v:
                    partner[r], partner[q] = q, r
            self._built = State(tuple(self.obj), tuple(self.rob), tuple(partner))
        return self._built

    def reasons(self) -> list[int]:
        """The ast ids of the literals that fix this state."""
        return [e for e in self.why.values() if e is not None]
