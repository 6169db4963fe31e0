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
"""

from __future__ import annotations

import heapq
import time
from collections.abc import Callable, Hashable, Iterable
from dataclasses import dataclass
from typing import Any

from ..errors import DeadlineReached
from ..model import Instance
from ..plan import SolveResult, Status
from ..steps import State, Step, initial_state, is_goal, successors
from .base import ProgressEvent

__all__ = ["DeadlineReached", "SearchLimits", "best_first", "canonical_key", "full_successors", "robot_classes"]

Successors = Callable[[State], Iterable[tuple[State, float, Step]]]
Heuristic = Callable[[State], float]
KeyFn = Callable[[State], Hashable]
INF = float("inf")


def robot_classes(inst: Instance) -> tuple[int, ...]:
    """Each robot's class: robots of one class (same tail length and solo capacity) are interchangeable."""
    classes: dict[tuple[float, float], int] = {}
    return tuple(classes.setdefault((r.tail_length, r.solo_capacity), len(classes)) for r in inst.robots)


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


@dataclass(frozen=True, slots=True)
class SearchLimits:
    """Limits of one search run: wall-clock seconds and expanded nodes.

    ``progress`` (not a limit, but carried with them to every search) is
    called with a :class:`~mocct_smt.engines.base.ProgressEvent` when the
    popped ``f`` rises or a better plan is met.
    """

    time_limit: float | None = None
    max_expanded: int | None = None
    progress: Callable[[ProgressEvent], None] | None = None

    def deadline(self) -> float | None:
        """The :func:`time.perf_counter` instant of the time limit, counted from now."""
        return None if self.time_limit is None else time.perf_counter() + self.time_limit


def full_successors(inst: Instance, deadline: float | None = None) -> Successors:
    """Every step of the step model (:func:`mocct_smt.steps.successors`) as a search successor function.

    Past ``deadline`` the enumeration raises :class:`DeadlineReached`, which
    :func:`best_first` turns into a stop at the time limit.
    """

    def succ(state: State) -> Iterable[tuple[State, float, Step]]:
        for nxt, (cost, step) in successors(inst, state, deadline).items():
            yield nxt, cost, step

    return succ


def best_first(
    inst: Instance,
    successors: Successors,
    heuristic: Heuristic,
    *,
    engine: str,
    proves_optimality: bool,
    limits: SearchLimits | None = None,
    extra_stats: Callable[[], dict[str, Any]] | None = None,
    key: KeyFn | None = None,
    complete: bool = True,
    steps_needed: Callable[[State], int] | None = None,
) -> SolveResult:
    """Run best-first search on ``f = g + h`` within the instance's horizon.

    Parameters
    ----------
    inst
        The instance.
    successors
        ``successors(state)`` yields ``(next_state, step_cost, step)``.
    heuristic
        ``h(state)``; admissible and consistent when ``proves_optimality``.
    engine
        The engine name recorded in the result.
    proves_optimality
        Whether the first goal popped is proven optimal (``optimal``) or only
        a plan (``feasible``).
    limits
        Time and node limits; at a limit the best plan met so far is returned
        as ``feasible`` (or ``unknown`` if none), with the smallest open ``f``
        as lower bound when the heuristic is admissible.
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

    Returns
    -------
    SolveResult
    """
    limits = limits or SearchLimits()
    keyf: KeyFn = key if key is not None else (lambda s: s)
    start_time = time.perf_counter()
    deadline = None if limits.time_limit is None else start_time + limits.time_limit
    horizon = inst.horizon

    states: list[State] = []
    parents: list[int] = []
    steps_of: list[Step | None] = []
    depth: list[int] = []
    gs: list[float] = []

    def new_node(s: State, parent: int, step: Step | None, t: int, g: float) -> int:
        states.append(s)
        parents.append(parent)
        steps_of.append(step)
        depth.append(t)
        gs.append(g)
        return len(states) - 1

    def plan_of(node: int) -> tuple[Step, ...]:
        out: list[Step] = []
        while node > 0:
            step = steps_of[node]
            assert step is not None
            out.append(step)
            node = parents[node]
        return tuple(reversed(out))

    s0 = initial_state(inst)
    root = new_node(s0, -1, None, 0, 0.0)
    h0 = heuristic(s0)
    alive = h0 < INF and (steps_needed is None or steps_needed(s0) <= horizon)
    heap: list[tuple[float, int, int, int]] = [(h0, 0, 0, root)] if alive or is_goal(inst, s0) else []
    best_t: dict[Hashable, int] = {}
    best_g: dict[tuple[Hashable, int], float] = {(keyf(s0), 0): 0.0}
    incumbent: tuple[float, int] | None = (0.0, root) if is_goal(inst, s0) else None
    expanded = generated = 0
    stopped: str | None = None
    counter = 1

    def stats() -> dict[str, Any]:
        out: dict[str, Any] = {
            "time_s": round(time.perf_counter() - start_time, 6),
            "expanded": expanded,
            "generated": generated,
            "stored": len(states),
        }
        if stopped:
            out["stopped"] = stopped
        if extra_stats is not None:
            out.update(extra_stats())
        return out

    progress, shown = limits.progress, (-INF, INF)
    try:
        while heap:
            f, _, _, node = heapq.heappop(heap)
            s, t, g = states[node], depth[node], gs[node]
            inc = incumbent[0] if incumbent is not None else INF
            if progress is not None and (f > shown[0] or inc < shown[1]):
                shown = (f, inc)
                lb = min(f, inc) if proves_optimality else None
                progress(ProgressEvent(engine, inc if inc < INF else None, lb, "f", f, expanded))
            k = keyf(s)
            if best_g.get((k, t), INF) < g:
                continue
            prev_t = best_t.get(k)
            if prev_t is not None and prev_t <= t:
                continue
            best_t[k] = t
            if is_goal(inst, s):
                status = Status.OPTIMAL if proves_optimality else Status.FEASIBLE
                return SolveResult(
                    status, plan_of(node), g, g if proves_optimality else None, engine, horizon, stats()
                )
            if t >= horizon:
                continue
            expanded += 1
            # checked at every expansion: one expansion of a large state can take tens
            # of milliseconds, so checking every N would overrun --time-limit by seconds
            if deadline is not None and time.perf_counter() > deadline:
                stopped = "time limit"
                heapq.heappush(heap, (f, t, 0, node))
                break
            if limits.max_expanded is not None and expanded > limits.max_expanded:
                stopped = "node limit"
                heapq.heappush(heap, (f, t, 0, node))
                break
            try:
                children = list(successors(s))
            except DeadlineReached:
                stopped = "time limit"
                heapq.heappush(heap, (f, t, 0, node))
                break
            for nxt, cost, step in children:
                generated += 1
                g2 = g + cost
                k2 = keyf(nxt)
                bkey = (k2, t + 1)
                if best_g.get(bkey, INF) <= g2:
                    continue
                pt = best_t.get(k2)
                if pt is not None and pt <= t + 1:
                    continue
                h2 = heuristic(nxt)
                if h2 == INF:
                    continue
                if steps_needed is not None and t + 1 + steps_needed(nxt) > horizon:
                    continue
                best_g[bkey] = g2
                child = new_node(nxt, node, step, t + 1, g2)
                if (incumbent is None or g2 < incumbent[0]) and is_goal(inst, nxt):
                    incumbent = (g2, child)
                counter += 1
                heapq.heappush(heap, (g2 + h2, t + 1, counter, child))
    except KeyboardInterrupt:
        stopped = "interrupted"
    except MemoryError:
        stopped = "memory"

    if stopped is None:
        # the open list ran dry: every plan within the horizon was explored
        # (of the step model when 'complete', else only of the pruned space)
        if incumbent is None:
            status = Status.INFEASIBLE if complete else Status.UNKNOWN
            return SolveResult(status, None, None, None, engine, horizon, stats())
        return SolveResult(
            Status.FEASIBLE, plan_of(incumbent[1]), incumbent[0], None, engine, horizon, stats()
        )
    lower = heap[0][0] if (proves_optimality and heap) else None
    if incumbent is not None:
        if lower is not None:
            lower = min(lower, incumbent[0])
        return SolveResult(
            Status.FEASIBLE, plan_of(incumbent[1]), incumbent[0], lower, engine, horizon, stats()
        )
    return SolveResult(Status.UNKNOWN, None, None, lower, engine, horizon, stats())
