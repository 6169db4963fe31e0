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

Operator decomposition
----------------------
With a :class:`Decomposed` successor description (:func:`decomposed`), a
step is built robot by robot, as in Standley's operator decomposition (2010):
an *intermediate node* is a full state ``s`` (reached with cost ``g`` in
``t`` steps) plus a partial step ``p`` (:class:`mocct_smt.steps.PartialStep`:
the committed units, the step's source and destination masks, the step cost
so far ``c_p``, and the state ``s_p`` with the committed units applied).
Expanding it decides the next robot (:class:`mocct_smt.steps.StepDecomposition`);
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

*Duplicates.* Full states are keyed as above. An intermediate node is keyed
by its base node (one per canonical key and step count is expanded), the set
of decided robots, the twin groups' labels and ``s_p``: these determine the
remaining units' options (sources and destinations so far are the sites
whose objects moved and where they are now), hence the same completions and
successors; of two such nodes the one with the smaller ``c_p`` dominates.
"""

from __future__ import annotations

import contextlib
import heapq
import time
from collections.abc import Callable, Hashable, Iterable
from dataclasses import dataclass
from typing import Any

from ..deadline import Deadline, active
from ..errors import DeadlineReached
from ..model import Combine, Instance
from ..plan import SolveResult, Status
from ..steps import PartialStep, State, Step, StepDecomposition, initial_state, is_goal, successors
from .base import EngineOptions, ProgressEvent

__all__ = [
    "Decomposed",
    "DeadlineReached",
    "SearchLimits",
    "best_first",
    "canonical_key",
    "decomposed",
    "default_memory_limit",
    "full_successors",
    "partial_h",
    "robot_classes",
    "search_limits",
    "stopped_early",
]

Successors = Callable[[State], Iterable[tuple[State, float, Step]]]
Heuristic = Callable[[State], float]
KeyFn = Callable[[State], Hashable]
INF = float("inf")


def robot_classes(inst: Instance) -> tuple[int, ...]:
    """Each robot's class: robots of one class (same tail length and solo capacity) are interchangeable."""
    # the solo capacity on the exact mass grid: 0.1 and 0.1000000000000000001 differ
    classes: dict[tuple[float, int], int] = {}
    return tuple(
        classes.setdefault((r.tail_length, inst.solo_capacity_units[i]), len(classes))
        for i, r in enumerate(inst.robots)
    )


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
        class-preserving permutation of the robots.
    """
    cls = robot_classes(inst)
    if len(set(cls)) == inst.n_robots:
        return lambda s: s
    m = inst.n_robots

    def key(s: State) -> Hashable:
        pos, partner = s.robot_pos, s.partner
        units = []
        for r in range(m):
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

    return key


def default_memory_limit() -> float:
    """Half the machine's RAM, in MB: the memory limit when none is given."""
    import psutil

    return float(psutil.virtual_memory().total) / 2.0 / (1024 * 1024)


@dataclass(frozen=True, slots=True)
class SearchLimits:
    """Limits of one search run.

    Attributes
    ----------
    time_limit
        Wall-clock seconds.
    max_expanded
        Expanded nodes.
    memory_limit
        Resident memory of the process, in MB; ``None`` means
        :func:`default_memory_limit`, ``math.inf`` no limit.
    progress
        Not a limit, but carried with them to every search: called with a
        :class:`~mocct_smt.engines.base.ProgressEvent` when the popped ``f``
        rises or a better plan is met.
    stop
        Asked at every expansion: ``True`` stops the search as a time limit
        does (``stopped: "stop requested"``).
    """

    time_limit: float | None = None
    max_expanded: int | None = None
    memory_limit: float | None = None
    progress: Callable[[ProgressEvent], None] | None = None
    stop: Callable[[], bool] | None = None

    def deadline(self) -> float | None:
        """The :func:`time.perf_counter` instant of the time limit, counted from now."""
        return None if self.time_limit is None else time.perf_counter() + self.time_limit

    def memory_mb(self) -> float:
        """The memory limit in MB (the default when none was given)."""
        return default_memory_limit() if self.memory_limit is None else float(self.memory_limit)

    def guard(self) -> Deadline:
        """The :class:`~mocct_smt.deadline.Deadline` of these limits, counted from now (time, memory, stop)."""
        return Deadline.after(self.time_limit, memory_mb=self.memory_mb(), stop=self.stop)


def stopped_early(inst: Instance, engine: str, reason: str, start_time: float) -> SolveResult:
    """The result of a search stopped before its first expansion (in the root heuristic, or building it).

    No plan and no lower bound are known yet: ``unknown``, with
    ``stats["stopped"]`` giving the reason (time limit, Ctrl-C, memory).
    """
    stats = {"time_s": round(time.perf_counter() - start_time, 6), "expanded": 0, "stopped": reason}
    return SolveResult(Status.UNKNOWN, None, None, None, engine, inst.horizon, stats)


def full_successors(inst: Instance, deadline: float | None = None) -> Successors:
    """Every step of the step model (:func:`mocct_smt.steps.successors`) as a search successor function.

    Past ``deadline`` the enumeration raises :class:`DeadlineReached`, which
    :func:`best_first` turns into a stop at the time limit.
    """

    def succ(state: State) -> Iterable[tuple[State, float, Step]]:
        for nxt, (cost, step) in successors(inst, state, deadline).items():
            yield nxt, cost, step

    return succ


@dataclass(frozen=True)
class Decomposed:
    """Successors by operator decomposition (see the module docstring): every step of the step model.

    Attributes
    ----------
    classes
        Each robot's interchangeability class, for the twin rule of
        :class:`mocct_smt.steps.StepDecomposition`; ``None`` turns it off.
    """

    classes: tuple[int, ...] | None
    last_step: Callable[[State, int, int], float] | None = None


def decomposed(
    inst: Instance,
    symmetry: bool = True,
    last_step: Callable[[State, int, int], float] | None = None,
) -> Decomposed:
    """The operator-decomposition successors of ``inst`` for :func:`best_first`.

    Parameters
    ----------
    inst
        The instance.
    symmetry
        Generate one order of interchangeable robots' roles (sound with the
        canonical key of :func:`canonical_key`).
    last_step
        ``last_step(s_p, undecided, blocked)``: for an intermediate node of
        the plan's last step (its base at depth ``horizon - 1``, so the step
        must reach the instance's goal), a lower bound on the largest path of
        the units still to commit (their sum under ``combine: sum``), ``inf``
        when no completion reaches the goal; ``undecided`` is the bitmask of
        undecided robots, ``blocked`` of the step's destinations so far. Not
        used with a ``goal`` other than the instance's.
    """
    cls = robot_classes(inst)
    return Decomposed(cls if symmetry and len(set(cls)) < inst.n_robots else None, last_step)


def search_limits(opts: EngineOptions) -> SearchLimits:
    """The search limits of an engine's common options."""
    return SearchLimits(opts.time_limit, opts.max_expanded, opts.memory_limit, opts.progress, opts.stop)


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
    limits: SearchLimits | None = None,
    extra_stats: Callable[[], dict[str, Any]] | None = None,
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
    exception. The parameters are those of :func:`_best_first`.
    """
    limits = limits or SearchLimits()
    start_time = time.perf_counter()
    with active(limits.guard()) as guard:
        try:
            return _best_first(
                inst, successors, heuristic, guard, engine=engine, proves_optimality=proves_optimality,
                limits=limits, extra_stats=extra_stats, key=key, complete=complete,
                steps_needed=steps_needed, start=start, goal=goal, upper_bound=upper_bound,
            )
        except DeadlineReached as exc:
            return stopped_early(inst, engine, exc.reason, start_time)
        except KeyboardInterrupt:
            return stopped_early(inst, engine, "interrupted", start_time)


def _best_first(
    inst: Instance,
    successors: Successors | Decomposed,
    heuristic: Heuristic,
    guard: Deadline,
    *,
    engine: str,
    proves_optimality: bool,
    limits: SearchLimits | None = None,
    extra_stats: Callable[[], dict[str, Any]] | None = None,
    key: KeyFn | None = None,
    complete: bool = True,
    steps_needed: Callable[[State], int] | None = None,
    start: State | None = None,
    goal: Callable[[State], bool] | None = None,
    upper_bound: float | None = None,
) -> SolveResult:
    """Run best-first search on ``f = g + h`` within the instance's horizon.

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
    guard
        The deadline in force (active while the search runs): asked at every
        expansion, and by every long computation inside one.
    engine
        The engine name recorded in the result.
    proves_optimality
        Whether the first goal popped is proven optimal (``optimal``) or only
        a plan (``feasible``).
    limits
        Time, node and memory limits; at a limit the best plan met so far is
        returned as ``feasible`` (or ``unknown`` if none), with the smallest
        open ``f`` as lower bound when the heuristic is admissible.
    extra_stats
        Called at the end; its entries are added to the result's stats.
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
    """
    limits = limits or SearchLimits()
    keyf: KeyFn = key if key is not None else (lambda s: s)
    is_goal_state: Callable[[State], bool] = goal if goal is not None else (lambda s: is_goal(inst, s))
    start_time = time.perf_counter()
    deadline = guard.at
    horizon = inst.horizon
    bound = INF if upper_bound is None else upper_bound
    od = successors if isinstance(successors, Decomposed) else None
    succ_fn: Successors | None = None if isinstance(successors, Decomposed) else successors
    combine_max = inst.combine is Combine.MAX
    last_step = od.last_step if (od is not None and goal is None) else None
    full_mask = (1 << inst.n_robots) - 1

    # nodes: full states (partial None) and intermediate nodes (partial set;
    # states[i] is then the base state, and base[i] the base node)
    states: list[State] = []
    parents: list[int] = []
    steps_of: list[Step | None] = []
    depth: list[int] = []
    gs: list[float] = []
    partials: list[PartialStep | None] = []
    hs: list[float] = []

    def new_node(s: State, parent: int, step: Step | None, t: int, g: float, h: float) -> int:
        states.append(s)
        parents.append(parent)
        steps_of.append(step)
        depth.append(t)
        gs.append(g)
        partials.append(None)
        hs.append(h)
        return len(states) - 1

    def plan_of(node: int) -> tuple[Step, ...]:
        out: list[Step] = []
        while node > 0:
            step = steps_of[node]
            assert step is not None
            out.append(step)
            node = parents[node]
        return tuple(reversed(out))

    hcache: dict[State, float] = {}

    def h_of(s: State) -> float:
        v = hcache.get(s)
        if v is None:
            if len(hcache) > 2_000_000:
                hcache.clear()
            v = hcache[s] = heuristic(s)
        return v

    s0 = start if start is not None else initial_state(inst)
    h0 = heuristic(s0)
    root = new_node(s0, -1, None, 0, 0.0, h0)
    goal0 = is_goal_state(s0)
    alive = h0 < INF and (steps_needed is None or steps_needed(s0) <= horizon)
    heap: list[tuple[float, int, int, int]] = [(h0, 0, 0, root)] if (alive or goal0) and h0 < bound else []
    best_t: dict[Hashable, int] = {}
    best_g: dict[tuple[Hashable, int], float] = {(keyf(s0), 0): 0.0}
    best_partial: dict[Hashable, float] = {}
    decomps: dict[int, StepDecomposition] = {}
    # intermediate nodes still queued per base node: its StepDecomposition
    # (the options of every unit, the bulk of the memory) is freed at zero
    live: dict[int, int] = {}

    def release(base: int) -> None:
        n = live.get(base, 0) - 1
        if n > 0:
            live[base] = n
        else:
            live.pop(base, None)
            decomps.pop(base, None)
    incumbent: tuple[float, int] | None = (0.0, root) if goal0 else None
    # nodes with f >= cutoff are dropped: the upper bound, and (when proving
    # optimality) the incumbent's cost
    prune_incumbent = proves_optimality and complete
    cutoff = bound
    if incumbent is not None and prune_incumbent:
        cutoff = min(cutoff, 0.0)
    expanded = generated = intermediate = dive_expanded = 0
    stopped: str | None = None
    counter = 1
    # the entry being expanded: put back on the heap if a limit stops its expansion
    expanding: tuple[float, int, int, int] | None = None

    def stats() -> dict[str, Any]:
        out: dict[str, Any] = {
            "time_s": round(time.perf_counter() - start_time, 6),
            "expanded": expanded,
            "generated": generated,
            "stored": len(states),
        }
        if od is not None:
            out["intermediate"] = intermediate
            out["dive_expanded"] = dive_expanded
        if guard.peak_mb:
            out["peak_rss_mb"] = round(guard.peak_mb, 1)
        if stopped:
            out["stopped"] = stopped
        if extra_stats is not None:
            out.update(extra_stats())
        return out

    def push_full(nxt: State, cost: float, step: Step, node: int, t: int, g: float) -> None:
        """Queue the successor ``nxt`` of full node ``node`` (reached by ``step``)."""
        nonlocal counter, incumbent
        g2 = g + cost
        k2 = keyf(nxt)
        bkey = (k2, t + 1)
        if best_g.get(bkey, INF) <= g2:
            return
        pt = best_t.get(k2)
        if pt is not None and pt <= t + 1:
            return
        if g2 >= cutoff:
            return
        if t + 1 >= horizon and not is_goal_state(nxt):
            return  # no step left: only a goal state is of use
        h2 = h_of(nxt)
        if h2 == INF or g2 + h2 >= cutoff:
            return
        if steps_needed is not None and t + 1 + steps_needed(nxt) > horizon:
            return
        best_g[bkey] = g2
        child = new_node(nxt, node, step, t + 1, g2, h2)
        counter += 1
        heapq.heappush(heap, (g2 + h2, t + 1, counter, child))
        if (incumbent is None or g2 < incumbent[0]) and is_goal_state(nxt):
            set_incumbent(g2, child)

    def unit_limit(part: PartialStep, g: float) -> float:
        """The unit cost at which a child of ``part`` reaches the cutoff (its f is at least g + its step cost)."""
        return cutoff - g if combine_max else cutoff - g - part.cost

    def intermediate_f(c: PartialStep, t: int, g: float, hb: float) -> float:
        """f of the intermediate node of partial step ``c`` on a base at depth ``t`` (``inf``: dropped)."""
        # the cheap part of f first: most children fall above the cutoff
        if g + (c.cost if c.cost > hb else hb) >= cutoff:
            return INF
        if last_step is not None and t == horizon - 1:
            # the plan's last step: the goal must hold after it, and the bound
            # on the remaining units replaces h(s_p) (both bound their cost, as
            # the goal state at the end has h = 0)
            hp = last_step(c.state, full_mask & ~c.decided, c.dst)
        else:
            hp = h_of(c.state)
        if hp == INF:
            return INF
        return g + partial_h(combine_max, c.cost, hp, hb)

    def set_incumbent(cost: float, node: int) -> None:
        nonlocal incumbent, cutoff
        incumbent = (cost, node)
        if prune_incumbent and cost < cutoff:
            # no node with f >= the incumbent's cost can lead to a cheaper plan
            cutoff = cost

    def dive(budget: int) -> None:
        """A depth-first dive along the smallest f (decomposed search only), for an early incumbent.

        Its plan only tightens the cutoff; the best-first search proves (or
        improves) it. At most ``budget`` nodes are generated.
        """
        assert od is not None
        left = budget
        path: list[tuple[State, Step, float]] = []

        def full(s: State, t: int, g: float) -> bool:
            if is_goal_state(s):
                if incumbent is None or g < incumbent[0]:
                    node = root
                    for st, step, gg in path:
                        node = new_node(st, node, step, depth[node] + 1, gg, 0.0)
                    set_incumbent(g, node)
                return True
            if t >= horizon:
                return True
            dec = StepDecomposition(inst, s, od.classes, od.classes is not None, deadline)
            return partial(s, t, g, dec, dec.root(), h_of(s))

        def partial(s: State, t: int, g: float, dec: StepDecomposition, part: PartialStep, hb: float) -> bool:
            nonlocal left, expanded, generated
            if limits.max_expanded is not None and expanded >= limits.max_expanded:
                return False
            expanded += 1
            kids = []
            for c in dec.children(part, unit_limit(part, g)):
                generated += 1
                left -= 1
                if left < 0 or (not left & 255 and guard.reason() is not None):
                    return False
                done = dec.complete(c)
                if done:
                    if t + 1 >= horizon and not is_goal_state(c.state):
                        continue
                    f2 = g + c.cost + h_of(c.state)
                else:
                    f2 = intermediate_f(c, t, g, hb)
                if f2 < cutoff:
                    # greedy on the cost still to go (progress), then on f
                    kids.append((h_of(c.state), f2, done, c))
            kids.sort(key=lambda x: (x[0], x[1]))
            for _, f2, done, c in kids[:_DIVE_WIDTH]:
                if f2 >= cutoff:
                    continue
                if done:
                    path.append((c.state, c.ops, g + c.cost))
                    ok = full(c.state, t + 1, g + c.cost)
                    path.pop()
                else:
                    ok = partial(s, t, g, dec, c, hb)
                if not ok:
                    return False
            return True

        # the dive only looks for an early incumbent: at its depth limit or the
        # deadline (inside a large expansion) it simply ends
        with contextlib.suppress(RecursionError, DeadlineReached):
            full(s0, 0, 0.0)

    progress, shown = limits.progress, (-INF, INF)
    try:
        if od is not None and prune_incumbent and incumbent is None and heap:
            dive(_DIVE_BUDGET)
            dive_expanded = expanded
        while heap:
            f, tie, _, node = heapq.heappop(heap)
            inc = incumbent[0] if incumbent is not None else INF
            if progress is not None and (f > shown[0] or inc < shown[1]):
                shown = (f, inc)
                lb = min(f, inc) if proves_optimality else None
                progress(ProgressEvent(engine, inc if inc < INF else None, lb, "f", f, expanded))
            part = partials[node]
            if f >= cutoff and (incumbent is None or node != incumbent[1]):
                if part is not None:
                    release(parents[node])
                continue
            s, t, g = states[node], depth[node], gs[node]
            if part is None:
                k = keyf(s)
                if best_g.get((k, t), INF) < g:
                    continue
                prev_t = best_t.get(k)
                if prev_t is not None and prev_t <= t:
                    continue
                best_t[k] = t
                if is_goal_state(s):
                    status = Status.OPTIMAL if proves_optimality else Status.FEASIBLE
                    return SolveResult(
                        status, plan_of(node), g, g if proves_optimality else None, engine, horizon, stats()
                    )
                if t >= horizon:
                    continue
            expanded += 1
            # checked at every expansion: one expansion of a large state can take tens
            # of milliseconds, so checking every N would overrun --time-limit by seconds;
            # inside an expansion the successors and the heuristic ask the guard too
            stopped = guard.reason()
            if stopped is None and limits.max_expanded is not None and expanded > limits.max_expanded:
                stopped = "node limit"
            if stopped is not None:
                heapq.heappush(heap, (f, tie, 0, node))
                break
            expanding = (f, tie, 0, node)
            if od is None:
                assert succ_fn is not None
                for nxt, cost, step in list(succ_fn(s)):
                    generated += 1
                    push_full(nxt, cost, step, node, t, g)
                expanding = None
                continue
            # operator decomposition: expand the partial step of the node
            if part is None:
                dec = decomps.get(node)
                if dec is None:
                    dec = StepDecomposition(inst, s, od.classes, od.classes is not None, deadline)
                    decomps[node] = dec
                base, part, hb = node, dec.root(), hs[node]
            else:
                base = parents[node]
                dec = decomps[base]
                hb = hs[base]
            for c in dec.children(part, unit_limit(part, g)):
                generated += 1
                if dec.complete(c):
                    push_full(c.state, c.cost, c.ops, base, t, g)
                    continue
                f2 = intermediate_f(c, t, g, hb)
                if f2 >= cutoff:
                    continue
                fp = f2 - g
                ikey = (base, c.decided, c.labels, c.state)
                if best_partial.get(ikey, INF) <= c.cost:
                    continue
                best_partial[ikey] = c.cost
                intermediate += 1
                child = new_node(s, base, None, t, g, fp)
                partials[child] = c
                live[base] = live.get(base, 0) + 1
                counter += 1
                heapq.heappush(heap, (f2, t, counter, child))
            if partials[node] is not None:
                partials[node] = None
                release(base)
            elif base not in live:
                decomps.pop(base, None)
            expanding = None
    except DeadlineReached as exc:
        stopped = exc.reason
    except KeyboardInterrupt:
        stopped = "interrupted"
    except MemoryError:
        stopped = "memory limit"
    if stopped is not None and expanding is not None:
        # stopped inside an expansion: its children queued so far have f at least
        # the node's, so with the node back the smallest open f is still a lower bound
        heapq.heappush(heap, expanding)

    if stopped is None:
        # the open list ran dry: every plan within the horizon was explored
        # (of the step model when 'complete', else only of the pruned space)
        if incumbent is not None and prune_incumbent:
            # every node with f below the incumbent's cost was expanded
            status = Status.OPTIMAL
            cost = incumbent[0]
            return SolveResult(status, plan_of(incumbent[1]), cost, cost, engine, horizon, stats())
        if incumbent is None:
            if upper_bound is not None:
                lower = upper_bound if proves_optimality and complete else None
                return SolveResult(Status.UNKNOWN, None, None, lower, engine, horizon, stats())
            status = Status.INFEASIBLE if complete else Status.UNKNOWN
            return SolveResult(status, None, None, None, engine, horizon, stats())
        return SolveResult(
            Status.FEASIBLE, plan_of(incumbent[1]), incumbent[0], None, engine, horizon, stats()
        )
    lower = heap[0][0] if (proves_optimality and heap) else None
    if proves_optimality and not heap and upper_bound is not None:
        lower = upper_bound
    if incumbent is not None:
        if lower is not None:
            lower = min(lower, incumbent[0])
        return SolveResult(
            Status.FEASIBLE, plan_of(incumbent[1]), incumbent[0], lower, engine, horizon, stats()
        )
    return SolveResult(Status.UNKNOWN, None, None, lower, engine, horizon, stats())
