"""The direct plan: every loose object towed straight to a goal site.

It exists whenever the goal is met by sending each object that must move to
a goal site its requirements allow (every other object staying put), and each
such object fits a robot alone or a pair together. It is rarely cheap, but it
needs no search: an engine that has no plan yet can always start from it.

Each step, the heaviest objects still at their start are handed out first:
to the nearest idle robot that tows them alone, else to an idle docked pair
(or, where pairs are allowed, two idle solo robots that dock). Sources are
objects' own start sites, holding the one object each; destinations are goal
sites, which are never sources, so every step's units are independent.
"""

from __future__ import annotations

from ..bounds.requirements import site_requirements
from ..deadline import exempt
from ..errors import PlanError
from ..model import Instance, SiteKind
from ..steps import Operation, State, Step, apply_step, initial_state
from ..validate import validate_steps

__all__ = ["trivial_plan"]


def trivial_plan(inst: Instance) -> tuple[tuple[Step, ...], float] | None:
    """The direct plan and its validated cost, or ``None`` when there is none within the horizon.

    Parameters
    ----------
    inst
        The instance.

    Returns
    -------
    tuple or None
        ``(steps, cost)``.
    """
    with exempt():  # the safety net of every engine at its limit: polynomial, and needed then
        return _trivial_plan(inst)


def _trivial_plan(inst: Instance) -> tuple[tuple[Step, ...], float] | None:
    targets = _targets(inst)
    if targets is None:
        return None
    state = initial_state(inst)
    todo = sorted(targets, key=lambda o: (-inst.mass_units[o], o))
    steps: list[Step] = []
    while todo:
        step, todo = _one_step(inst, state, todo, targets)
        if not step or len(steps) == inst.horizon:
            return None
        steps.append(step)
        state = apply_step(state, step)
    try:
        return tuple(steps), validate_steps(inst, steps).cost
    except PlanError:
        return None


def _targets(inst: Instance) -> dict[int, int] | None:
    """For every object that must move, the goal site it goes to; ``None`` if that does not meet the goal."""
    req = site_requirements(inst)
    if req.impossible:
        return None
    start = [o.site for o in inst.objects]
    goals = [g for g in inst.goal_sites if inst.site_kinds[g] is SiteKind.GOAL]
    targets: dict[int, int] = {}
    for o, allowed in req.allowed.items():
        if start[o] in allowed:
            continue
        ok = [g for g in goals if g in allowed]
        if not ok:
            return None
        targets[o] = min(ok, key=lambda g: inst.dist[start[o]][g])
    final = list(start)
    for o, g in targets.items():
        final[o] = g
    return targets if inst.goal_test(tuple(final)) else None


def _one_step(inst: Instance, state: State, todo: list[int], targets: dict[int, int]) -> tuple[Step, list[int]]:
    """One step of direct moves, and the objects left for later steps."""
    busy: set[int] = set()
    ops: list[Operation] = []
    later: list[int] = []
    for i, o in enumerate(todo):
        if len(busy) == inst.n_robots:
            later.extend(todo[i:])  # no robot left for this step: else one robot and n objects made n² tries
            break
        robots = _unit_for(inst, state, inst.objects[o].site, inst.mass_units[o], busy)
        if robots is None:
            later.append(o)
            continue
        busy.update(robots)
        s = inst.objects[o].site
        ops.append(Operation(robots, (s,), s, targets[o]))
    return tuple(ops), later


def _unit_for(inst: Instance, state: State, site: int, mass: int, busy: set[int]) -> tuple[int, ...] | None:
    """The idle unit nearest to ``site`` that can tow ``mass``: a solo robot, else a pair."""
    d = inst.dist
    idle = [r for r in range(inst.n_robots) if r not in busy]
    if inst.mode.allows_solo:
        solo = [r for r in idle if inst.solo_capacity_units[r] >= mass]
        if solo:
            return (min(solo, key=lambda r: (d[state.robot_pos[r]][site], r)),)
    if not inst.mode.allows_pairs or inst.pair_capacity_units < mass:
        return None
    pairs = [(r, q) for r in idle for q in idle if r < q and state.partner[r] == q]
    if not pairs and inst.mode.allows_solo:
        free = [r for r in idle if state.partner[r] == r]
        free.sort(key=lambda r: (d[state.robot_pos[r]][site], r))
        pairs = [tuple(sorted(free[:2]))] if len(free) >= 2 else []  # type: ignore[list-item]
    if not pairs:
        return None
    return min(pairs, key=lambda p: (d[state.robot_pos[p[0]]][site] + d[state.robot_pos[p[1]]][site], p))
