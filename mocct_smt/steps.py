"""States, unit operations, steps and their costs: SPEC Sections 2 and 3.

This module is the one definition of the step model that every engine shares:

* :class:`State` — where every object and robot is, and who is docked to whom;
* :class:`Operation` — what one unit (a solo robot or a pair) does in a step;
* :func:`unit_lengths` — each robot's path length ℓ(ρ) for an operation;
* :func:`step_cost` — the step's cost under ``combine: max`` or ``sum``;
* :func:`apply_step` — the next state;
* :func:`unit_options` / :func:`successors` — every valid operation and step.

The validator (:mod:`mocct_smt.validate`) checks the rules on its own, with its
own messages; it shares only the cost formula (:func:`unit_lengths`).
"""

from __future__ import annotations

from collections.abc import Callable, Iterator, Mapping, Sequence
from typing import NamedTuple

from .deadline import Deadline, current
from .model import Combine, Instance

__all__ = [
    "Operation",
    "State",
    "Step",
    "UnitOption",
    "apply_step",
    "bundle_masses",
    "initial_state",
    "is_goal",
    "step_cost",
    "step_lengths",
    "successors",
    "unit_lengths",
    "unit_options",
]


class State(NamedTuple):
    """A world configuration (SPEC Section 2).

    Attributes
    ----------
    obj_site
        ``obj_site[i]``: the site index of object ``i``.
    robot_pos
        ``robot_pos[r]``: the site index where robot ``r`` stands.
    partner
        ``partner[r]``: the robot docked to ``r`` (``r`` itself when solo).
    """

    obj_site: tuple[int, ...]
    robot_pos: tuple[int, ...]
    partner: tuple[int, ...]


class Operation(NamedTuple):
    """What one unit does in a step.

    Attributes
    ----------
    robots
        One robot index (solo unit) or two, ascending (pair unit).
    sources
        The sites whose bundles move, ascending; one site for a solo unit.
    anchor
        The site the unit goes to first (``sources[0]``-like for solo units).
    dest
        The destination site, where the moved bundles merge.
    """

    robots: tuple[int, ...]
    sources: tuple[int, ...]
    anchor: int
    dest: int


Step = tuple[Operation, ...]


def initial_state(inst: Instance) -> State:
    """The state before the first step."""
    return State(
        tuple(o.site for o in inst.objects),
        tuple(r.start for r in inst.robots),
        inst.initial_partner,
    )


def is_goal(inst: Instance, state: State) -> bool:
    """Whether the goal formula holds in ``state``."""
    return bool(inst.goal_test(state.obj_site))


def bundle_masses(inst: Instance, obj_site: Sequence[int]) -> dict[int, int]:
    """Mass of the bundle at every non-empty site, in the instance's exact integer units.

    Compare it only with :attr:`~mocct_smt.model.Instance.solo_capacity_units`
    and :attr:`~mocct_smt.model.Instance.pair_capacity_units` (SPEC Section 1:
    masses are compared exactly as written).
    """
    units = inst.mass_units
    masses: dict[int, int] = {}
    for o, s in enumerate(obj_site):
        masses[s] = masses.get(s, 0) + units[o]
    return masses


def unit_lengths(inst: Instance, state: State, op: Operation) -> tuple[float, ...]:
    """Path length ℓ(ρ) of every robot of the unit, in ``op.robots`` order.

    ``ℓ(ρ) = dist(pos(ρ), a) + g(S) + dist(a, d) + overheads`` (SPEC Section 3):
    ``hook`` (+ ``split`` if the robot was docked) for a solo unit, ``dock``
    for a pair that docks in this step.
    """
    d = inst.dist
    transfer = d[op.anchor][op.dest]
    if len(op.robots) == 1:
        (r,) = op.robots
        over = inst.costs.hook + (inst.costs.split if state.partner[r] != r else 0.0)
        return (d[state.robot_pos[r]][op.anchor] + transfer + over,)
    r, q = op.robots
    g = inst.perimeter(op.sources)
    over = inst.costs.dock if state.partner[r] != q else 0.0
    return (
        d[state.robot_pos[r]][op.anchor] + g + transfer + over,
        d[state.robot_pos[q]][op.anchor] + g + transfer + over,
    )


def step_lengths(inst: Instance, state: State, step: Step) -> list[tuple[float, ...]]:
    """:func:`unit_lengths` of every unit of a step."""
    return [unit_lengths(inst, state, op) for op in step]


def combine_lengths(inst: Instance, lengths: Sequence[float]) -> float:
    """The step cost from the path lengths of all acting robots."""
    if not lengths:
        return 0.0
    return max(lengths) if inst.combine is Combine.MAX else sum(lengths)


def step_cost(inst: Instance, state: State, step: Step) -> float:
    """The cost of ``step`` taken in ``state`` (SPEC Section 3)."""
    return combine_lengths(inst, [x for ls in step_lengths(inst, state, step) for x in ls])


def apply_step(state: State, step: Step) -> State:
    """The state after ``step``; the step is assumed valid."""
    moved: dict[int, int] = {}
    pos = list(state.robot_pos)
    partner = list(state.partner)
    for op in step:
        for s in op.sources:
            moved[s] = op.dest
        for r in op.robots:
            pos[r] = op.dest
        if len(op.robots) == 1:
            (r,) = op.robots
            p = partner[r]
            if p != r:
                # the pair splits; the partner stays where it is, solo
                partner[p] = p
                partner[r] = r
        else:
            r, q = op.robots
            partner[r], partner[q] = q, r
    # moved.get(s, s) per object, in C: this runs once per step of every plan replayed (n steps of n objects)
    obj_site = tuple(map(moved.get, state.obj_site, state.obj_site))
    return State(obj_site, tuple(pos), tuple(partner))


class UnitOption(NamedTuple):
    """A valid operation of one unit in a state, with its robots' path lengths."""

    op: Operation
    lengths: tuple[float, ...]


def pair_units(inst: Instance, state: State) -> list[tuple[int, int]]:
    """Robot pairs that may act as a unit: docked to each other, or both solo."""
    if not inst.mode.allows_pairs:
        return []
    out = []
    p = state.partner
    for r in range(inst.n_robots):
        if p[r] != r:
            if p[r] > r:
                out.append((r, p[r]))
            continue
        for q in range(r + 1, inst.n_robots):
            if p[q] == q:
                out.append((r, q))
    return out


def skim_sets(inst: Instance, r: int, q: int, masses: dict[int, int]) -> Iterator[tuple[int, tuple[int, ...]]]:
    """Every (anchor, skim set) the pair ``r``, ``q`` may gather from the bundles ``masses`` (site -> units), within capacity.

    The skim set holds the anchor and any subset of the non-empty sites within
    the pair's reach of the anchor; singletons only without coordinates.
    """
    reach = inst.reach(r, q)
    nonempty = sorted(masses)
    cap = inst.pair_capacity_units
    for a in nonempty:
        if masses[a] > cap:
            continue
        if not inst.can_skim:
            yield a, (a,)
            continue
        row = inst.dist[a]
        near = [s for s in nonempty if s != a and row[s] <= reach and masses[s] + masses[a] <= cap]
        smallest = sorted(masses[s] for s in near)
        for k in range(len(near) + 1):
            if masses[a] + sum(smallest[:k]) > cap:
                break  # no k sites fit, nor more
            for combo in _combinations_within(near, masses, k, cap - masses[a]):
                yield a, tuple(sorted((a, *combo)))


def _combinations_within(
    sites: Sequence[int], masses: dict[int, int], k: int, room: int
) -> Iterator[tuple[int, ...]]:
    """The ``k``-subsets of ``sites`` whose masses sum to at most ``room``, in :func:`itertools.combinations` order.

    Masses are positive, so a prefix already over ``room`` is cut with all its
    extensions: the work is proportional to the subsets that fit (with tens of
    sites in reach, plain ``combinations`` visits millions that do not).
    """
    n = len(sites)
    chosen: list[int] = []

    def rec(start: int, left: int) -> Iterator[tuple[int, ...]]:
        if len(chosen) == k:
            yield tuple(chosen)
            return
        for i in range(start, n - (k - len(chosen)) + 1):
            m = masses[sites[i]]
            if m > left:
                continue
            chosen.append(sites[i])
            yield from rec(i + 1, left - m)
            chosen.pop()

    yield from rec(0, room)


def _guard(deadline: Deadline | None) -> Deadline:
    """The active deadline (:mod:`mocct_smt.deadline`), tightened by ``deadline`` if one is given."""
    active = current()
    return active if deadline is None else active.tighter(deadline)


def unit_options(
    inst: Instance, state: State, deadline: Deadline | None = None
) -> dict[tuple[int, ...], list[UnitOption]]:
    """Every valid operation of every unit that may act in ``state``.

    When the active deadline (:mod:`mocct_smt.deadline`), or ``deadline``
    (for code run in a thread where none is active), says stop, raise
    :class:`~mocct_smt.errors.DeadlineReached`. With tens of objects within a
    pair's reach the skim sets alone number millions, and with hundreds of
    sites the solo moves alone take seconds, so a time limit must reach
    inside this enumeration too.

    Returns
    -------
    dict
        Maps the unit (robot tuple) to its options; units with no option are
        left out. The step constraints between units (disjoint sources, no
        chaining) are not applied here.
    """
    masses = bundle_masses(inst, state.obj_site)
    dests = inst.bundle_sites
    d = inst.dist
    out: dict[tuple[int, ...], list[UnitOption]] = {}
    guard = _guard(deadline)
    if inst.mode.allows_solo:
        for r in range(inst.n_robots):
            cap = inst.solo_capacity_units[r]
            opts: list[UnitOption] = []
            for s, m in sorted(masses.items()):
                if m > cap:
                    continue
                guard.check()
                for t in dests:
                    if t == s or d[s][t] == float("inf"):
                        continue
                    op = Operation((r,), (s,), s, t)
                    ls = unit_lengths(inst, state, op)
                    if ls[0] != float("inf"):
                        opts.append(UnitOption(op, ls))
            if opts:
                out[(r,)] = opts
    seen = 0
    for r, q in pair_units(inst, state):
        opts = []
        for a, S in skim_sets(inst, r, q, masses):
            # one skim set has a move to every destination: about 100 per check
            seen += len(dests)
            if seen > 100:
                seen = 0
                guard.check()
            for t in dests:
                if t in S or d[a][t] == float("inf"):
                    continue
                op = Operation((r, q), S, a, t)
                ls = unit_lengths(inst, state, op)
                if max(ls) != float("inf"):
                    opts.append(UnitOption(op, ls))
        if opts:
            out[(r, q)] = opts
    return out


def _objects_at(state: State) -> dict[int, list[int]]:
    """The objects standing at each site (sites without objects are absent)."""
    objs_at: dict[int, list[int]] = {}
    for o, site in enumerate(state.obj_site):
        objs_at.setdefault(site, []).append(o)
    return objs_at


def _option_masks(opt: UnitOption, objs_at: Mapping[int, list[int]]) -> tuple[int, int, tuple[int, ...]]:
    """An option's source and destination site bitmasks (for the rules between
    the units of a step) and the objects it moves."""
    src = 0
    moved: list[int] = []
    for x in opt.op.sources:
        src |= 1 << x
        moved.extend(objs_at[x])
    return src, 1 << opt.op.dest, tuple(moved)


def _apply_unit(op: Operation, moved: Sequence[int], obj: list[int], pos: list[int], partner: list[int]) -> None:
    """Apply one unit's operation, in place, to the lists of a state being built.

    The fast path of :func:`successors` and of
    :class:`mocct_smt.engines.decompose.StepDecomposition`;
    :func:`apply_step` is the independent reference they are tested against.
    """
    dest = op.dest
    for o in moved:
        obj[o] = dest
    rs = op.robots
    if len(rs) == 1:
        r = rs[0]
        pos[r] = dest
        q = partner[r]
        if q != r:
            # the pair splits; the partner stays where it is, solo
            partner[q] = q
            partner[r] = r
    else:
        r, q = rs
        pos[r] = pos[q] = dest
        partner[r], partner[q] = q, r


def successors(
    inst: Instance,
    state: State,
    deadline: Deadline | None = None,
    every_step: Callable[[State, float, Step], None] | None = None,
) -> dict[State, tuple[float, Step]]:
    """Every state one step away, with the cheapest step that reaches it.

    A step is a set of units with disjoint robots, each with one option, whose
    source sets are disjoint and none of whose destinations is a source of the
    step (SPEC Section 3). Steps where no unit acts are not steps.

    When the active deadline, or ``deadline`` (for code run in a thread where
    none is active: smt's propagator), says stop, raise
    :class:`~mocct_smt.errors.DeadlineReached` (with four robots one state
    can have millions of steps).

    ``every_step(next_state, cost, step)``, when given, is called with every
    step, not only the cheapest to each next state (the smt engine's bounds
    price each action by the cheapest step that contains it).
    """
    options = unit_options(inst, state, deadline)
    guard = _guard(deadline)
    units = sorted(options, key=lambda u: (u[0], len(u)))
    by_first: dict[int, list[tuple[int, ...]]] = {}
    for u in units:
        by_first.setdefault(u[0], []).append(u)
    n = inst.n_robots
    combine_max = inst.combine is Combine.MAX
    best: dict[State, tuple[float, Step]] = {}

    objs_at = _objects_at(state)

    # per option, precomputed once per state: source and destination bitmasks
    # (for the step constraints) and the objects it moves
    prepared: dict[tuple[int, ...], list[tuple[UnitOption, int, int, tuple[int, ...]]]] = {
        unit: [(opt, *_option_masks(opt, objs_at)) for opt in opts] for unit, opts in options.items()
    }
    chosen: list[tuple[UnitOption, int, int, tuple[int, ...]]] = []
    emitted = 0

    def emit() -> None:
        # the next state, built directly (the hot path of every search engine;
        # apply_step gives the same result, as tests/test_steps.py checks)
        nonlocal emitted
        emitted += 1
        if not emitted & 1023:
            guard.check()
        obj = list(state.obj_site)
        pos = list(state.robot_pos)
        partner = list(state.partner)
        lengths: list[float] = []
        for c, _, _, moved in chosen:
            lengths.extend(c.lengths)
            _apply_unit(c.op, moved, obj, pos, partner)
        cost = max(lengths) if combine_max else sum(lengths)
        nxt = State(tuple(obj), tuple(pos), tuple(partner))
        prev = best.get(nxt)
        if prev is None or cost < prev[0]:
            best[nxt] = (cost, tuple(c[0].op for c in chosen))
        if every_step is not None:
            every_step(nxt, cost, tuple(c[0].op for c in chosen))

    def rec(r: int, used: int, sources: int, dests: int) -> None:
        # robots are decided in index order; 'used' is a bitmask of robots in
        # a unit, 'sources' and 'dests' bitmasks of the step's sites so far
        while r < n and used >> r & 1:
            r += 1
        if r == n:
            if chosen:
                emit()
            return
        rec(r + 1, used, sources, dests)  # r idles
        for unit in by_first.get(r, ()):
            if len(unit) == 2 and used >> unit[1] & 1:
                continue
            mask = used | (1 << r) | ((1 << unit[1]) if len(unit) == 2 else 0)
            blocked = sources | dests
            for row in prepared[unit]:
                # no destination is a source, sources are disjoint and none
                # is a destination (SPEC Section 3)
                if row[2] & sources or row[1] & blocked:
                    continue
                chosen.append(row)
                rec(r + 1, mask, sources | row[1], dests | row[2])
                chosen.pop()

    rec(0, 0, 0, 0)
    return best
