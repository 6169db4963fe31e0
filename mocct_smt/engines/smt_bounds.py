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

These consequences are engine-only: the SMT-LIB export
(:mod:`mocct_smt.encode.smtlib`) is the encoding without them, and a
consequence is implied by the encoding (it removes no model with the goal),
so the exported question — ``sat`` at the optimum, ``unsat`` one unit below —
has the same answer with or without them.
"""

from __future__ import annotations

from collections.abc import Callable
from math import floor, inf
from typing import Any

from ..model import Instance
from ..steps import State

__all__ = ["lookahead_bound", "make_propagator"]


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
        steps from ``s`` to a goal state (``inf``: none exists).

    Notes
    -----
    Admissible: a plan from a non-goal state ``s`` starts with an acting step
    (idle steps come last and cost 0) to some ``s'``; that step costs at least
    the cheapest step from ``s`` to ``s'`` (what :func:`mocct_smt.steps.successors`
    returns), and the rest of the plan, at most ``L − 1`` steps from ``s'``,
    costs at least ``h(s')``; it exists only if ``steps_needed(s') ≤ L − 1``.
    The minimum over all ``s'`` is therefore at most the plan's cost. It is at
    least ``h(s)`` when ``h`` is consistent, so it is never weaker than ``h``,
    and one conflict on ``s`` refutes every step out of ``s`` at once.
    """
    from ..steps import is_goal, successors

    # per state: its successors' (cost + h, steps they still need), cheapest first
    memo: dict[State, list[tuple[float, int]]] = {}

    def h1(s: State, left: int) -> float:
        if is_goal(inst, s):
            return 0.0
        if left <= 0:
            return inf
        options = memo.get(s)
        if options is None:
            options = []
            for nxt, (cost, _) in successors(inst, s).items():
                w = cost + h(nxt)
                if w < inf:
                    options.append((w, steps_needed(nxt) if steps_needed is not None else 0))
            options.sort()
            memo[s] = options
        for w, need in options:
            if need <= left - 1:
                return w
        return inf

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
    """
    import z3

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
            self.act_fixed: set[int] = set()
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

        def watch_actions(self, t: int, acts: list[Any]) -> None:
            """Steer z3's decisions to step ``t``'s actions (in this order) before later steps'."""
            if not steer:
                return
            while len(self.step_acts) <= t:
                self.step_acts.append([])
            for v in acts:
                if isinstance(v, bool):
                    continue
                key = v.as_ast().value
                self.step_acts[t].append(v)
                self.act_step[key] = t
                self.exprs[key] = v
                self.add(v)

        def _decide(self, e: Any, idx: int, phase: int) -> None:
            for t, acts in enumerate(self.step_acts):
                nxt = t + 1
                if nxt < len(self.states) and self.states[nxt].complete():
                    continue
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

        # -------------------------------------------------- z3 callbacks
        def push(self) -> None:
            self.limits.append(len(self.trail))

        def pop(self, num_scopes: int) -> None:
            target = self.limits[len(self.limits) - num_scopes]
            del self.limits[len(self.limits) - num_scopes :]
            while len(self.trail) > target:
                t, kind, a, b, _ = self.trail.pop()
                if t < 0:
                    self.act_fixed.discard(kind)
                else:
                    self.states[t].unset(kind, a, b)

        def fresh(self, new_ctx: Any) -> Any:
            # z3 clones the solver for some tactics; the clone searches the plain
            # encoding (the bounds only prune, so leaving them out stays sound)
            return InertPropagator(new_ctx)

        def _on_fixed(self, _ctx: Any, cb: Any, eid: int, value: int) -> None:
            old: Any = getattr(self, "cb")  # noqa: B009 (set by z3's base class)
            self.cb = cb
            try:
                self._fixed(eid, value == self._true_ptr)
            finally:
                self.cb = old

        def _fixed(self, eid: int, is_true: bool) -> None:
            info = self.watch.get(eid)
            if info is None:
                if eid in self.act_step and eid not in self.act_fixed:
                    self.act_fixed.add(eid)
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
            units = floor(h * scale) - left * slack_per_step - 1
            if units <= 0:
                return
            self.propagations += 1
            suffix = z3.Sum(self.costs[t:]) if left > 1 else self.costs[t]
            self.propagate(z3.Implies(self.goal, suffix >= units), ids)

    return StateBoundPropagator()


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

    def set(self, kind: int, a: int, b: int, value: bool, eid: int | None) -> bool:
        """Record a fixed literal; False when it adds nothing (already known)."""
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
        partner = list(range(self.n_rob))
        for (r, q), v in self.dock.items():
            if v:
                partner[r], partner[q] = q, r
        return State(tuple(self.obj), tuple(self.rob), tuple(partner))

    def reasons(self) -> list[int]:
        """The ast ids of the literals that fix this state."""
        return [e for e in self.why.values() if e is not None]
