"""The search core shared by every state-space engine (exact, astar, basic, ons).

Best-first search over nodes ``(state, steps used)``: a node is expanded at
most once per state unless it is reached again with fewer steps, which is the
only way a later visit can do better when the heuristic is consistent (a
state reached first with cost g and t steps dominates any later visit with
cost ≥ g and ≥ t steps). The goal is tested when a node is popped, so with an
admissible, consistent heuristic the first goal popped is optimal; goal states
met earlier, when generated, are kept as an incumbent for time limits.

States are :class:`mocct_smt.steps.State` tuples of small ints. Duplicate
detection goes through a *canonical key* (:func:`canonical_key`): robots with
the same tail length and solo capacity are interchangeable, so two states
that differ only by a permutation of such robots (with their positions and
partners) share one key and are expanded once. This is sound because every
cost of the step model depends on a robot only through its position, its
partner and those two attributes: a permutation within a class maps every
plan from one state to a plan of the same cost from the other. Nodes still
hold the concrete state, so the plan returned is a plan of the real robots.

A heuristic may return ``inf`` for a state from which the goal is provably
unreachable; such states are never queued.

Operator decomposition (steps built robot by robot, intermediate nodes, their f
and why it is admissible) is :mod:`.decompose`; this module searches with it.
"""

from __future__ import annotations

import contextlib
import gc
import heapq
import time
from collections.abc import Callable, Hashable, Iterable, Mapping
from typing import Any

from ..core import CBestFirst, step_builder
from ..deadline import STOPS, Deadline, active, stop_reason
from ..errors import DeadlineReached
from ..model import Combine, Instance
from ..plan import SolveResult, Status
from ..stats import SearchStats
from ..steps import State, Step, initial_state, is_goal, successors
from .base import EngineOptions, ProgressEvent, no_cyclic_gc
from .decompose import (
    Decomposed,
    PartialStep,
    StepDecomposition,
    partial_h,
    robot_classes,
)

__all__ = [
    "CanonicalKey",
    "best_first",
    "canonical_key",
    "default_memory_limit",
    "full_successors",
    "stopped_early",
]

Successors = Callable[[State], Iterable[tuple[State, float, Step]]]
Heuristic = Callable[[State], float]
KeyFn = Callable[[State], Hashable]
INF = float("inf")


def canonical_key(inst: Instance) -> KeyFn:
    """The canonical key of states of ``inst``, collapsing interchangeable robots.

    Robots are interchangeable when they have the same tail length and solo
    capacity. The key is the objects' sites plus the sorted multiset of units
    at rest: ``(class, position)`` for a solo robot, the sorted pair of those
    for a docked pair. When no two robots are interchangeable the state itself
    is its key.

    Parameters
    ----------
    inst
        The instance.

    Returns
    -------
    Callable
        ``key(state)``, hashable; equal keys mean states equivalent under a
        class-preserving permutation of the robots (a :class:`CanonicalKey`,
        which the compiled search reads as its own packed key).
    """
    cls = robot_classes(inst)
    return CanonicalKey(cls if len(set(cls)) < inst.n_robots else None)


class CanonicalKey:
    """The key of :func:`canonical_key`; ``classes`` is ``None`` when no two robots are interchangeable.

    The compiled search (:mod:`mocct_smt.core`) computes the same key as a
    packed ``bytes`` from ``classes``; this is the Python reference.
    """

    __slots__ = ("classes",)

    def __init__(self, classes: tuple[int, ...] | None) -> None:
        self.classes = classes

    def __call__(self, s: State) -> Hashable:
        cls = self.classes
        if cls is None:
            return s
        pos, partner = s.robot_pos, s.partner
        units = []
        for r in range(len(cls)):
            p = partner[r]
            if p == r:
                units.append((cls[r], pos[r], -1, -1))
            elif r < p:
                a, b = (cls[r], pos[r]), (cls[p], pos[p])
                if b < a:
                    a, b = b, a
                units.append((a[0], a[1], b[0], b[1]))
        units.sort()
        return (s.obj_site, tuple(units))


def default_memory_limit() -> float:
    """Half the machine's RAM, in MB: the memory limit when none is given."""
    import psutil

    return float(psutil.virtual_memory().total) / 2.0 / (1024 * 1024)


#: Expansions between two collections of the young generation during a search (a mask; base.no_cyclic_gc).
GC_EVERY = 4095

#: Children of one expansion between two checks of the deadline (a mask: every 16th). A child costs its
#: heuristic (milliseconds at 75 customers); a check costs a clock read.
_CHILD_CHECK = 15


def stopped_early(inst: Instance, engine: str, reason: str, start_time: float) -> SolveResult:
    """The result of a search stopped before its first expansion (in the root heuristic, or building it).

    No plan and no lower bound are known yet: ``unknown``, with
    ``stats["stopped"]`` giving the reason (time limit, Ctrl-C, memory).
    """
    stats = SearchStats(time_s=round(time.perf_counter() - start_time, 6), expanded=0, stopped=reason)
    return SolveResult(Status.UNKNOWN, None, None, None, engine, inst.horizon, stats)


def full_successors(inst: Instance) -> Successors:
    """Every step of the step model (:func:`mocct_smt.steps.successors`) as a search successor function.

    The enumeration asks the active deadline (:func:`best_first` makes the
    search's deadline active), which :func:`best_first` turns into a stop at
    the limit.
    """

    def succ(state: State) -> Iterable[tuple[State, float, Step]]:
        for nxt, (cost, step) in successors(inst, state).items():
            yield nxt, cost, step

    return succ


# nodes generated by the dive for an early incumbent (decomposed search)
_DIVE_BUDGET = 20000
# children tried per node of the dive
_DIVE_WIDTH = 3


def best_first(
    inst: Instance,
    successors: Successors | Decomposed,
    heuristic: Heuristic,
    *,
    engine: str,
    proves_optimality: bool,
    limits: EngineOptions | None = None,
    extra_stats: Callable[[], Mapping[str, Any]] | None = None,
    key: KeyFn | None = None,
    complete: bool = True,
    steps_needed: Callable[[State], int] | None = None,
    start: State | None = None,
    goal: Callable[[State], bool] | None = None,
    upper_bound: float | None = None,
) -> SolveResult:
    """Run best-first search on ``f = g + h`` within the instance's horizon, under the solve's deadline.

    Every computation of the search, the root heuristic ``h(s0)`` included,
    runs with the limits' :class:`~mocct_smt.deadline.Deadline` active
    (tightened by any deadline already active, :func:`mocct_smt.deadline.active`):
    at the time or memory limit, a stop request or Ctrl-C, wherever it falls,
    the best plan so far comes back (``feasible``, or ``unknown``), never an
    exception. The search itself is :class:`_BestFirst`.

    Parameters
    ----------
    inst
        The instance.
    successors
        ``successors(state)`` yields ``(next_state, step_cost, step)``; or a
        :class:`Decomposed` (from :func:`decomposed`): every step of the step
        model, built robot by robot on intermediate nodes.
    heuristic
        ``h(state)``; admissible and consistent when ``proves_optimality``.
    engine
        The engine name recorded in the result.
    proves_optimality
        Whether the first goal popped is proven optimal (``optimal``) or only
        a plan (``feasible``).
    limits
        The engine's argument object: its deadline (time, memory, stop
        request, Ctrl-C), node limit and progress callback (``None``: no
        limit). At a limit the best plan met so far is returned as
        ``feasible`` (or ``unknown`` if none), with the smallest open ``f``
        as lower bound when the heuristic is admissible.
    extra_stats
        Called at the end; its entries are set in the result's stats (each
        must be a field of :class:`~mocct_smt.stats.SearchStats`).
    key
        The duplicate-detection key of a state (default: the state itself;
        see :func:`canonical_key`).
    complete
        Whether ``successors`` yields every step of the step model, so that an
        exhausted open list proves infeasibility. Engines that prune steps
        (basic, ons) pass ``False`` and report ``unknown`` instead.
    steps_needed
        A lower bound on the number of steps any plan from a state still
        takes; nodes that cannot reach the goal within the horizon are
        dropped (sound for every engine).
    start
        Search from this state instead of the instance's initial state.
    goal
        The goal test instead of the instance's goal.
    upper_bound
        An incumbent cost known from elsewhere: nodes with ``f >= upper_bound``
        are dropped. An exhausted open list then proves only that no plan
        cheaper than ``upper_bound`` exists (``unknown``, lower bound
        ``upper_bound``).

    Returns
    -------
    SolveResult
        Its ``stats`` are a :class:`~mocct_smt.stats.SearchStats`.
    """
    limits = limits or EngineOptions()
    start_time = time.perf_counter()
    with active(limits.deadline) as guard, no_cyclic_gc():
        try:
            if _compiled_loop_applies(inst, successors, key):
                assert isinstance(successors, Decomposed)
                loop: Any = CBestFirst(
                    inst, successors.classes, key.classes if isinstance(key, CanonicalKey) else None,
                    successors.last_step, heuristic, guard, engine=engine, proves_optimality=proves_optimality,
                    limits=limits, extra_stats=extra_stats, complete=complete, steps_needed=steps_needed,
                    start=start if start is not None else initial_state(inst), goal=goal,
                    upper_bound=upper_bound, event=ProgressEvent,
                )
            else:
                loop = _BestFirst(
                    inst, successors, heuristic, guard, engine=engine, proves_optimality=proves_optimality,
                    limits=limits, extra_stats=extra_stats, key=key, complete=complete,
                    steps_needed=steps_needed, start=start, goal=goal, upper_bound=upper_bound,
                )
            result: SolveResult = loop.run()
            # freed here, with the collector still off: the first collection after it would walk the whole table
            del loop
            return result
        except DeadlineReached as exc:
            return stopped_early(inst, engine, exc.reason, start_time)
        except KeyboardInterrupt:
            return stopped_early(inst, engine, "interrupted", start_time)


def _compiled_loop_applies(inst: Instance, successors: Successors | Decomposed, key: KeyFn | None) -> bool:
    """Whether the compiled search loop (:mod:`mocct_smt.core`, ``CBestFirst``) runs this search.

    It does for operator decomposition with the compiled core where its step
    builder applies (at most 64 sites and 64 robots), with the default key
    or :func:`canonical_key`'s (which it computes itself, packed).
    """
    return (
        CBestFirst is not None
        and isinstance(successors, Decomposed)
        and step_builder(successors.core, inst.n_sites, inst.n_robots) is not None
        and (key is None or isinstance(key, CanonicalKey))
    )


def _same(s: State) -> Hashable:
    """The default duplicate-detection key: the state itself."""
    return s


# an open-list entry: (f, steps used, insertion counter, node); a node put back
# after a limit gets counter 0, so it comes out first among its equals
_Entry = tuple[float, int, int, int]


class _BestFirst:
    """One run of :func:`best_first`: the open list, the node table, the duplicate tables, the incumbent, the limits.

    Nodes are indices into parallel lists (state, parent, step, steps used,
    g, partial step, h). A *full node* has no partial step; an *intermediate
    node* (operator decomposition, :mod:`.decompose`) holds a partial step,
    its state is its base's state and its parent is its base node.

    What may be dropped is decided by the rules below, one method each, each
    stating why dropping is sound: at generation (:meth:`_push_full`,
    :meth:`_push_partial`) and when popped (:meth:`_loop`). They keep two
    tables: ``best_g[(key, t)]``, the least g queued per canonical key and
    steps used, and ``best_t[key]``, the fewest steps a key was expanded
    with. The cutoff is the upper bound, lowered to the incumbent's cost when
    the search proves optimality over the whole step model.
    """

    def __init__(
        self,
        inst: Instance,
        successors: Successors | Decomposed,
        heuristic: Heuristic,
        guard: Deadline,
        *,
        engine: str,
        proves_optimality: bool,
        limits: EngineOptions,
        extra_stats: Callable[[], Mapping[str, Any]] | None,
        key: KeyFn | None,
        complete: bool,
        steps_needed: Callable[[State], int] | None,
        start: State | None,
        goal: Callable[[State], bool] | None,
        upper_bound: float | None,
    ) -> None:
        self.inst, self.heuristic, self.guard, self.engine = inst, heuristic, guard, engine
        self.proves_optimality, self.limits, self.extra_stats = proves_optimality, limits, extra_stats
        self.complete, self.steps_needed, self.upper_bound = complete, steps_needed, upper_bound
        self.keyf: KeyFn = key if key is not None else _same
        self.is_goal_state: Callable[[State], bool] = goal if goal is not None else (lambda s: is_goal(inst, s))
        self.start_time = time.perf_counter()
        self.horizon = inst.horizon
        self.od = successors if isinstance(successors, Decomposed) else None
        self.succ_fn: Successors | None = None if isinstance(successors, Decomposed) else successors
        self.combine_max = inst.combine is Combine.MAX
        self.last_step = self.od.last_step if (self.od is not None and goal is None) else None
        self.full_mask = (1 << inst.n_robots) - 1
        # the node table
        self.states: list[State] = []
        self.parents: list[int] = []
        self.steps_of: list[Step | None] = []
        self.depth: list[int] = []
        self.gs: list[float] = []
        self.partials: list[PartialStep | None] = []
        self.hs: list[float] = []
        self.hcache: dict[State, float] = {}
        # the compiled core's lazy heuristic (AstarHeuristic.at_least): only the terms a pruning test needs
        lazy = self.od is not None and self.od.core == "compiled"
        self.at_least: Callable[[State, Callable[[float], bool]], float] | None = (
            getattr(heuristic, "at_least", None) if lazy else None
        )
        # the duplicate tables (class docstring) and, per intermediate node's
        # (base, decided robots, twin labels, state), the least partial cost
        self.best_t: dict[Hashable, int] = {}
        self.best_g: dict[tuple[Hashable, int], float] = {}
        self.best_partial: dict[Hashable, float] = {}
        # per base node, its StepDecomposition (the options of every unit, the
        # bulk of the memory) and its intermediate nodes still queued: freed at zero
        self.decomps: dict[int, StepDecomposition] = {}
        self.live: dict[int, int] = {}
        self.heap: list[_Entry] = []
        self.incumbent: tuple[float, int] | None = None
        self.prune_incumbent = proves_optimality and complete
        # nodes with f >= cutoff are dropped: the upper bound, and (when proving
        # optimality) the incumbent's cost
        self.cutoff = INF if upper_bound is None else upper_bound
        self.expanded = self.generated = self.intermediate = self.dive_expanded = 0
        self.stopped: str | None = None
        self.counter = 1
        # the entry being expanded: put back on the heap if a limit stops its expansion
        self.expanding: _Entry | None = None
        self.shown = (-INF, INF)
        self._dive_left = 0
        self._dive_path: list[tuple[State, Step, float]] = []
        self._push_root(start if start is not None else initial_state(inst))

    # --- the node table ---------------------------------------------------------

    def _new_node(self, s: State, parent: int, step: Step | None, t: int, g: float, h: float) -> int:
        """A new full node (its partial step unset), by index."""
        self.states.append(s)
        self.parents.append(parent)
        self.steps_of.append(step)
        self.depth.append(t)
        self.gs.append(g)
        self.partials.append(None)
        self.hs.append(h)
        return len(self.states) - 1

    def _plan_of(self, node: int) -> tuple[Step, ...]:
        """The steps from the root to full node ``node``."""
        out: list[Step] = []
        while node > 0:
            step = self.steps_of[node]
            assert step is not None
            out.append(step)
            node = self.parents[node]
        return tuple(reversed(out))

    def _h(self, s: State) -> float:
        """``h(s)``, cached (the cache is emptied past two million states)."""
        v = self.hcache.get(s)
        if v is None:
            if len(self.hcache) > 2_000_000:
                self.hcache.clear()
            v = self.hcache[s] = self.heuristic(s)
        return v

    def _h_unless(self, s: State, pruned: Callable[[float], bool]) -> float:
        """``h(s)``; with the lazy heuristic, possibly a lower bound ``v`` of it with ``pruned(v)``.

        ``pruned`` is the caller's own test of the node (``f`` computed from
        ``v``, against the cutoff), and ``f`` is monotone in ``h``: so a value
        it accepts prunes the node exactly as ``h(s)`` would, and any other
        value returned is ``h(s)`` itself (the same search either way).
        """
        v = self.hcache.get(s)
        if v is not None:
            return v
        if self.at_least is None:
            return self._h(s)
        v = self.at_least(s, pruned)
        if not pruned(v):
            if len(self.hcache) > 2_000_000:
                self.hcache.clear()
            self.hcache[s] = v
        return v

    def _release(self, base: int) -> None:
        """One intermediate node of ``base`` left the open list: free its decomposition after the last."""
        n = self.live.get(base, 0) - 1
        if n > 0:
            self.live[base] = n
        else:
            self.live.pop(base, None)
            self.decomps.pop(base, None)

    def _push_root(self, s0: State) -> None:
        """The root node; queued unless it is hopeless (and not a goal) or above the upper bound."""
        h0 = self.heuristic(s0)
        root = self._new_node(s0, -1, None, 0, 0.0, h0)
        goal0 = self.is_goal_state(s0)
        alive = h0 < INF and (self.steps_needed is None or self.steps_needed(s0) <= self.horizon)
        if (alive or goal0) and h0 < self.cutoff:
            self.heap.append((h0, 0, 0, root))
        self.best_g[(self.keyf(s0), 0)] = 0.0
        if goal0:
            self._set_incumbent(0.0, root)

    def _set_incumbent(self, cost: float, node: int) -> None:
        """A plan of ``cost`` ends at ``node``: keep it, and lower the cutoff when proving optimality."""
        self.incumbent = (cost, node)
        if self.prune_incumbent and cost < self.cutoff:
            # no node with f >= the incumbent's cost can lead to a cheaper plan
            self.cutoff = cost

    # --- the rules: what is dropped, and why that is sound --------------------

    def _hopeless(self, f: float) -> bool:
        """Drop a node whose ``f`` (or ``g``, a smaller bound) reaches the cutoff.

        ``f`` is at most the cost of every plan through the node (``h`` is
        admissible), and the cutoff is a plan's cost (the incumbent's, when
        proving optimality) or the upper bound the caller asks to beat; so no
        plan through it is cheaper. ``h = inf`` (goal provably unreachable)
        gives ``f = inf``, always dropped.
        """
        return f >= self.cutoff

    def _no_step_left(self, t: int, s: State) -> bool:
        """Drop a node at the horizon (``t`` steps used) that is not a goal: no plan can extend it."""
        return t >= self.horizon and not self.is_goal_state(s)

    def _cannot_finish(self, t: int, s: State) -> bool:
        """Drop a node from which every plan takes more steps than the horizon leaves (``steps_needed``, a lower bound)."""
        return self.steps_needed is not None and t + self.steps_needed(s) > self.horizon

    def _queued_no_worse(self, k: Hashable, t: int, g: float) -> bool:
        """At generation, drop a node when one of its key and step count was queued with ``g`` at most its own.

        The same key means a class-preserving permutation of the robots
        (:func:`canonical_key`) maps every plan from one to a plan of the same
        cost from the other, and the same step count leaves the same steps;
        so the queued node reaches every completion at most as cheaply.
        """
        return self.best_g.get((k, t), INF) <= g

    def _superseded(self, k: Hashable, t: int, g: float) -> bool:
        """When popped, drop a full node whose key and step count were queued later with a smaller ``g``.

        The cheaper copy (:meth:`_queued_no_worse`'s argument) covers every
        plan this one has; it is expanded instead.
        """
        return self.best_g.get((k, t), INF) < g

    def _expanded_within(self, k: Hashable, t: int) -> bool:
        """Drop a full node (generated, or popped) whose key was already expanded with at most ``t`` steps.

        Nodes are expanded in order of non-decreasing ``f``, and with a
        consistent heuristic (equal on states of one key) ``f`` does not
        decrease along a path; so the earlier expansion had ``g`` at most this
        node's, with at least as many steps left: it dominates. (A key
        reached again with *fewer* steps is expanded again: more steps left
        may allow a cheaper plan.)
        """
        prev = self.best_t.get(k)
        return prev is not None and prev <= t

    def _dominated_partial(self, ikey: Hashable, cost: float) -> bool:
        """Drop an intermediate node when an equal one was queued with a partial cost at most its own.

        Equal: the same base node, decided robots, twin labels and state
        (``ikey``). These determine the remaining units' options and hence the same
        completions (the :mod:`.decompose` docstring, *Duplicates*), each
        completing to the same successor for at most the same step cost.
        """
        return self.best_partial.get(ikey, INF) <= cost

    def _above_cutoff(self, f: float, node: int) -> bool:
        """When popped, drop a node whose ``f`` reached the cutoff since it was queued (:meth:`_hopeless`).

        The incumbent's own node is kept: popping it returns its plan (proven
        optimal when proving, as every node of smaller ``f`` was expanded).
        """
        return f >= self.cutoff and (self.incumbent is None or node != self.incumbent[1])

    # --- generating children ------------------------------------------------------

    def _push_full(self, nxt: State, cost: float, step: Step, node: int, t: int, g: float) -> None:
        """Queue the successor ``nxt`` of full node ``node`` (at ``t`` steps, cost ``g``), reached by ``step``, unless a rule drops it."""
        g2 = g + cost
        t2 = t + 1
        k2 = self.keyf(nxt)
        if (
            self._queued_no_worse(k2, t2, g2)
            or self._expanded_within(k2, t2)
            or self._hopeless(g2)
            or self._no_step_left(t2, nxt)  # only a goal state is of use
        ):
            return
        cutoff = self.cutoff
        h2 = self._h(nxt) if self.at_least is None else self._h_unless(nxt, lambda v: g2 + v >= cutoff)
        if self._hopeless(g2 + h2) or self._cannot_finish(t2, nxt):
            return
        self.best_g[(k2, t2)] = g2
        child = self._new_node(nxt, node, step, t2, g2, h2)
        self.counter += 1
        heapq.heappush(self.heap, (g2 + h2, t2, self.counter, child))
        inc = self.incumbent
        if (inc is None or g2 < inc[0]) and self.is_goal_state(nxt):
            self._set_incumbent(g2, child)

    def _unit_limit(self, part: PartialStep, g: float) -> float:
        """The unit cost at which a child of ``part`` reaches the cutoff (its f is at least g + its step cost)."""
        return self.cutoff - g if self.combine_max else self.cutoff - g - part.cost

    def _intermediate_f(self, c: PartialStep, t: int, g: float, hb: float) -> float:
        """f of the intermediate node of partial step ``c`` on a base at depth ``t`` (``inf``: dropped)."""
        # the cheap part of f first: most children fall above the cutoff
        if self._hopeless(g + (c.cost if c.cost > hb else hb)):
            return INF
        if self.last_step is not None and t == self.horizon - 1:
            # the plan's last step: the goal must hold after it, and the bound
            # on the remaining units replaces h(s_p) (both bound their cost, as
            # the goal state at the end has h = 0)
            hp = self.last_step(c.state, self.full_mask & ~c.decided, c.dst)
        elif self.at_least is None:
            hp = self._h(c.state)
        else:
            cm, cp, cutoff = self.combine_max, c.cost, self.cutoff
            hp = self._h_unless(c.state, lambda v: g + partial_h(cm, cp, v, hb) >= cutoff)
        if hp == INF:
            return INF
        return g + partial_h(self.combine_max, c.cost, hp, hb)

    def _push_partial(self, c: PartialStep, base: int, t: int, g: float, f: float) -> None:
        """Queue the intermediate node of partial step ``c`` on full node ``base`` with ``f`` below the cutoff, unless dominated."""
        ikey = (base, c.decided, c.labels, c.state)
        if self._dominated_partial(ikey, c.cost):
            return
        self.best_partial[ikey] = c.cost
        self.intermediate += 1
        child = self._new_node(self.states[base], base, None, t, g, f - g)
        self.partials[child] = c
        self.live[base] = self.live.get(base, 0) + 1
        self.counter += 1
        heapq.heappush(self.heap, (f, t, self.counter, child))

    def _expand_joint(self, node: int, s: State, t: int, g: float) -> None:
        """Expand full node ``node``: every successor of the successor function."""
        assert self.succ_fn is not None
        push = self._push_full
        guard = self.guard
        for i, (nxt, cost, step) in enumerate(list(self.succ_fn(s))):
            if not i & _CHILD_CHECK:
                guard.check()  # tens of thousands of successors at 75 customers: seconds per expansion
            self.generated += 1
            push(nxt, cost, step, node, t, g)

    def _expand_decomposed(self, node: int, part: PartialStep | None, s: State, t: int, g: float) -> None:
        """Expand ``node`` by operator decomposition: decide its next robot (a full node: its first)."""
        if part is None:
            dec = self.decomps.get(node)
            if dec is None:
                od = self.od
                assert od is not None
                dec = od.build(self.inst, s)
                self.decomps[node] = dec
            base, part, hb = node, dec.root(), self.hs[node]
        else:
            base = self.parents[node]
            dec = self.decomps[base]
            hb = self.hs[base]
        guard = self.guard
        for i, c in enumerate(dec.children(part, self._unit_limit(part, g))):
            if not i & _CHILD_CHECK:
                guard.check()  # one decision of 12 robots among 150 objects: a million children, seconds
            self.generated += 1
            if dec.complete(c):
                self._push_full(c.state, c.cost, c.ops, base, t, g)
                continue
            f2 = self._intermediate_f(c, t, g, hb)
            if not self._hopeless(f2):
                self._push_partial(c, base, t, g, f2)
        if self.partials[node] is not None:
            self.partials[node] = None
            self._release(base)
        elif base not in self.live:
            self.decomps.pop(base, None)

    # --- the dive: an early incumbent --------------------------------------------

    def _dive(self, budget: int) -> None:
        """A depth-first dive along the smallest f (decomposed search only), for an early incumbent.

        Its plan only tightens the cutoff; the best-first search proves (or
        improves) it. At most ``budget`` nodes are generated; at its depth
        limit or the deadline (inside a large expansion) it simply ends.
        """
        self._dive_left = budget
        self._dive_path = []
        with contextlib.suppress(RecursionError, DeadlineReached):
            self._dive_full(self.states[0], 0, 0.0)

    def _dive_full(self, s: State, t: int, g: float) -> bool:
        """The dive at full state ``s``: a goal becomes the incumbent; else dive into its first robot's decisions."""
        if self.is_goal_state(s):
            if self.incumbent is None or g < self.incumbent[0]:
                node = 0
                for st, step, gg in self._dive_path:
                    node = self._new_node(st, node, step, self.depth[node] + 1, gg, 0.0)
                self._set_incumbent(g, node)
            return True
        if t >= self.horizon:
            return True
        od = self.od
        assert od is not None
        dec = od.build(self.inst, s)
        return self._dive_partial(s, t, g, dec, dec.root(), self._h(s))

    def _dive_partial(self, s: State, t: int, g: float, dec: StepDecomposition, part: PartialStep, hb: float) -> bool:
        """The dive at partial step ``part`` of ``s``: its best few children, greedy on h then f. False: stop the dive."""
        max_expanded = self.limits.max_expanded
        if max_expanded is not None and self.expanded >= max_expanded:
            return False
        self.expanded += 1
        kids = []
        for c in dec.children(part, self._unit_limit(part, g)):
            self.generated += 1
            self._dive_left -= 1
            left = self._dive_left
            if left < 0 or (not left & _CHILD_CHECK and self.guard.reason() is not None):
                return False
            done = dec.complete(c)
            if done:
                if self._no_step_left(t + 1, c.state):
                    continue
                f2 = g + c.cost + self._h(c.state)
            else:
                f2 = self._intermediate_f(c, t, g, hb)
            if not self._hopeless(f2):
                # greedy on the cost still to go (progress), then on f
                kids.append((self._h(c.state), f2, done, c))
        kids.sort(key=lambda x: (x[0], x[1]))
        for _, f2, done, c in kids[:_DIVE_WIDTH]:
            if self._hopeless(f2):
                continue
            if done:
                self._dive_path.append((c.state, c.ops, g + c.cost))
                ok = self._dive_full(c.state, t + 1, g + c.cost)
                self._dive_path.pop()
            else:
                ok = self._dive_partial(s, t, g, dec, c, hb)
            if not ok:
                return False
        return True

    # --- the main loop and the limits ---------------------------------------------

    def run(self) -> SolveResult:
        """Search until a goal is popped, the open list runs dry or a limit stops it; the result."""
        try:
            if self.od is not None and self.prune_incumbent and self.incumbent is None and self.heap:
                self._dive(_DIVE_BUDGET)
                self.dive_expanded = self.expanded
            found = self._loop()
            if found is not None:
                return found
        except STOPS as exc:
            self.stopped = stop_reason(exc)
        if self.stopped is not None and self.expanding is not None:
            # stopped inside an expansion: its children queued so far have f at least
            # the node's, so with the node back the smallest open f is still a lower bound
            self._put_back(self.expanding)
        return self._exhausted() if self.stopped is None else self._stopped()

    def _loop(self) -> SolveResult | None:
        """Pop and expand: the result when a goal is popped, ``None`` when the open list runs dry or a limit stops it."""
        heap, partials, states, depth, gs = self.heap, self.partials, self.states, self.depth, self.gs
        progress = self.limits.progress
        decompose = self.od is not None
        while heap:
            f, tie, _, node = heapq.heappop(heap)
            if progress is not None:
                self._report(f)
            part = partials[node]
            if self._above_cutoff(f, node):
                if part is not None:
                    self._release(self.parents[node])
                continue
            s, t, g = states[node], depth[node], gs[node]
            if part is None:
                k = self.keyf(s)
                if self._superseded(k, t, g) or self._expanded_within(k, t):
                    continue
                self.best_t[k] = t
                if self.is_goal_state(s):
                    return self._goal(node, g)
                if t >= self.horizon:
                    continue  # no step left (a goal would have been returned)
            self.expanded += 1
            if self._limit_reached():
                self._put_back((f, tie, 0, node))
                return None
            self.expanding = (f, tie, 0, node)
            if decompose:
                self._expand_decomposed(node, part, s, t, g)
            else:
                self._expand_joint(node, s, t, g)
            self.expanding = None
        return None

    def _limit_reached(self) -> bool:
        """Whether a limit stops the search now (``stopped`` set to why): the guard's, or the node limit.

        Checked at every expansion: one expansion of a large state can take
        tens of milliseconds, so checking every N would overrun
        ``--time-limit`` by seconds; inside an expansion the successors and
        the heuristic ask the guard too.
        """
        if not self.expanded & GC_EVERY:
            gc.collect(0)  # the young generation only (base.no_cyclic_gc)
        self.stopped = self.guard.reason()
        max_expanded = self.limits.max_expanded
        if self.stopped is None and max_expanded is not None and self.expanded > max_expanded:
            self.stopped = "node limit"
        return self.stopped is not None

    def _put_back(self, entry: _Entry) -> None:
        """Re-push the entry a limit stopped the expansion of, so the smallest open f stays a lower bound."""
        heapq.heappush(self.heap, entry)

    def _report(self, f: float) -> None:
        """A progress event when the popped ``f`` rises or the incumbent improves."""
        inc = self.incumbent[0] if self.incumbent is not None else INF
        if f > self.shown[0] or inc < self.shown[1]:
            # the plan itself only with a new incumbent (a batch run keeps it if it is killed)
            steps = self._plan_of(self.incumbent[1]) if self.incumbent is not None and inc < self.shown[1] else None
            self.shown = (f, inc)
            lb = min(f, inc) if self.proves_optimality else None
            assert self.limits.progress is not None
            self.limits.progress(
                ProgressEvent(self.engine, inc if inc < INF else None, lb, "f", f, self.expanded, steps)
            )

    # --- the result ---------------------------------------------------------------

    def _stats(self) -> SearchStats:
        """The statistics of the run so far."""
        out = SearchStats(
            time_s=round(time.perf_counter() - self.start_time, 6),
            expanded=self.expanded,
            generated=self.generated,
            stored=len(self.states),
        )
        if self.od is not None:
            out.intermediate = self.intermediate
            out.dive_expanded = self.dive_expanded
            built = step_builder(self.od.core, self.inst.n_sites, self.inst.n_robots)
            out.core = "python" if built is None else "compiled"
        if self.guard.peak_mb:
            out.peak_rss_mb = round(self.guard.peak_mb, 1)
        if self.stopped:
            out.stopped = self.stopped
        if self.extra_stats is not None:
            for name, value in self.extra_stats().items():
                out[name] = value
        return out

    def _result(self, status: Status, node: int | None, cost: float | None, lower: float | None) -> SolveResult:
        """A result with the plan to ``node`` (``None``: no plan) and the statistics."""
        steps = None if node is None else self._plan_of(node)
        return SolveResult(status, steps, cost, lower, self.engine, self.horizon, self._stats())

    def _goal(self, node: int, g: float) -> SolveResult:
        """A goal was popped: the first, so optimal when the heuristic is admissible and consistent."""
        if self.proves_optimality:
            return self._result(Status.OPTIMAL, node, g, g)
        return self._result(Status.FEASIBLE, node, g, None)

    def _exhausted(self) -> SolveResult:
        """The open list ran dry: every plan within the horizon was explored (of the step model when
        ``complete``, else only of the pruned space)."""
        if self.incumbent is not None and self.prune_incumbent:
            # every node with f below the incumbent's cost was expanded
            cost = self.incumbent[0]
            return self._result(Status.OPTIMAL, self.incumbent[1], cost, cost)
        if self.incumbent is None:
            if self.upper_bound is not None:
                lower = self.upper_bound if self.prune_incumbent else None
                return self._result(Status.UNKNOWN, None, None, lower)
            return self._result(Status.INFEASIBLE if self.complete else Status.UNKNOWN, None, None, None)
        return self._result(Status.FEASIBLE, self.incumbent[1], self.incumbent[0], None)

    def _stopped(self) -> SolveResult:
        """A limit stopped the search: the incumbent (``feasible``) or ``unknown``, with the smallest open f as lower bound."""
        heap = self.heap
        lower = heap[0][0] if (self.proves_optimality and heap) else None
        if self.proves_optimality and not heap and self.upper_bound is not None:
            lower = self.upper_bound
        if self.incumbent is not None:
            if lower is not None:
                lower = min(lower, self.incumbent[0])
            return self._result(Status.FEASIBLE, self.incumbent[1], self.incumbent[0], lower)
        return self._result(Status.UNKNOWN, None, None, lower)
