"""The independent plan validator.

:func:`validate_plan` replays a plan from the instance alone and checks every
rule of SPEC Sections 2–3 with its own code (it does not ask the step
generator of :mod:`mocct_smt.steps` what is allowed): robot use, mode, docking
and splitting, sources, reach, capacity, destinations, disjoint sources, no
chaining, the horizon and the goal. It shares with the engines only the cost
formula, and recomputes the plan's cost from it.

A broken rule raises :class:`~mocct_smt.errors.PlanError` with a message such
as ``"step 2, unit r1+r2: mass 4 exceeds pair capacity 3"``.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

from .errors import PlanError
from .model import Instance, SiteKind
from .plan import PlanFile, PlanOp, ops_from_ids
from .steps import State, Step, apply_step, combine_lengths, initial_state, unit_lengths

__all__ = ["Validation", "validate_plan", "validate_steps"]

REL_TOL = 1e-6
#: How far a declared lower bound may exceed the recomputed cost: what a plan
#: file's 9 decimals round, no more (solve never returns a bound above its cost).
LOWER_TOL = 1e-9


@dataclass(frozen=True)
class Validation:
    """A valid plan's replay.

    Attributes
    ----------
    cost
        The plan cost, recomputed from the instance.
    step_costs
        The cost of each step.
    steps
        The plan in index form.
    final
        The state after the last step.
    """

    cost: float
    step_costs: tuple[float, ...]
    steps: tuple[Step, ...]
    final: State


def shown_apart(a: float, b: float) -> tuple[str, str]:
    """``a`` and ``b`` for a message, with enough digits that two different numbers look different.

    Six decimals as a rule; 12 significant digits, then the shortest exact
    ``repr``, when six decimals print them alike (``961.386`` and ``961.3860001``).
    """
    for spec in (".6f", ".12g"):
        sa, sb = format(a, spec), format(b, spec)
        if sa != sb or a == b:
            return sa, sb
    return repr(a), repr(b)


def _fmt(x: float) -> str:
    return f"{x:g}" if abs(x - round(x)) > 1e-9 else str(int(round(x)))


def validate_plan(inst: Instance, plan: PlanFile | Sequence[Sequence[PlanOp]]) -> Validation:
    """Check a plan against the instance and recompute its cost.

    Parameters
    ----------
    inst
        The instance the plan is for.
    plan
        A plan file, or its steps as :class:`~mocct_smt.plan.PlanOp` lists.

    Returns
    -------
    Validation

    Raises
    ------
    PlanError
        At the first broken rule, naming the step, the unit and the rule.
    """
    steps = plan.steps if isinstance(plan, PlanFile) else tuple(tuple(s) for s in plan)
    declared = plan.declared_cost if isinstance(plan, PlanFile) else None
    if len(steps) > inst.horizon:
        raise PlanError(
            f"the plan has {len(steps)} steps, more than the horizon {inst.horizon}"
        )
    state = initial_state(inst)
    costs: list[float] = []
    index_steps: list[Step] = []
    # the mass at each site, in exact integer units, kept step by step (recounted per step, a plan of n steps
    # of n objects took seconds at 1 000 customers)
    masses = _site_masses(inst, state)
    for t, step in enumerate(steps, start=1):
        idx_step = _check_step(inst, state, step, t, masses)
        _check_lengths(inst, state, step, idx_step, t)
        lengths = [x for op in idx_step for x in unit_lengths(inst, state, op)]
        costs.append(combine_lengths(inst, lengths))
        index_steps.append(idx_step)
        state = apply_step(state, idx_step)
        _move_masses(masses, idx_step)
    if not inst.goal_test(state.obj_site):
        raise PlanError(f"the goal is not satisfied after the last step: {inst.goal_text}")
    total = sum(costs)
    if declared is not None and not math.isclose(declared, total, rel_tol=REL_TOL, abs_tol=1e-6):
        shown, real = shown_apart(declared, total)
        raise PlanError(f"the plan declares cost {shown}, but its steps cost {real}")
    lower = plan.declared_lower_bound if isinstance(plan, PlanFile) else None
    if lower is not None and lower > total * (1 + 1e-12) + LOWER_TOL:
        shown, real = shown_apart(lower, total)
        raise PlanError(f"the plan declares lower bound {shown}, above its cost {real}")
    return Validation(total, tuple(costs), tuple(index_steps), state)


def _check_lengths(inst: Instance, state: State, step: Sequence[PlanOp], idx_step: Step, t: int) -> None:
    """Each path length a plan writes down (``lengths``) must be the one the instance gives."""
    for op, iop in zip(step, idx_step, strict=True):
        if op.lengths is None:
            continue
        named = [rid for rid, _ in op.lengths]
        if sorted(named) != sorted(op.robots):
            raise PlanError(
                f"step {t}, unit {'+'.join(op.robots)}: 'lengths' must map each of the unit's robots to its "
                f"path length, got {', '.join(named) or 'none'}",
                t,
            )
        real = dict(zip((inst.robots[r].id for r in iop.robots), unit_lengths(inst, state, iop), strict=True))
        for rid, written in op.lengths:
            if not math.isclose(written, real[rid], rel_tol=REL_TOL, abs_tol=1e-6):
                raise PlanError(
                    f"step {t}, unit {'+'.join(op.robots)}: 'lengths' gives {rid} a path of {written:g}, "
                    f"but its path is {real[rid]:.6g}",
                    t,
                )


def validate_steps(inst: Instance, steps: Sequence[Step]) -> Validation:
    """Validate a plan given in index form (as engines return it)."""
    ops = [
        [
            PlanOp(
                tuple(inst.robots[r].id for r in op.robots),
                tuple(inst.site_ids[s] for s in op.sources),
                inst.site_ids[op.anchor],
                inst.site_ids[op.dest],
            )
            for op in step
        ]
        for step in steps
    ]
    return validate_plan(inst, ops)


def _site_masses(inst: Instance, state: State) -> dict[int, int]:
    """The mass at each site holding objects, in exact integer units of the instance's mass grid (SPEC Section 1:
    compared as written)."""
    masses: dict[int, int] = {}
    units = inst.mass_units
    for o, site in enumerate(state.obj_site):
        masses[site] = masses.get(site, 0) + units[o]
    return masses


def _move_masses(masses: dict[int, int], step: Step) -> None:
    """``masses`` after the (valid) ``step``: every source's bundle merged into its unit's destination."""
    for op in step:
        moved = sum(masses.pop(s, 0) for s in op.sources)
        if moved:
            masses[op.dest] = masses.get(op.dest, 0) + moved


def _check_step(inst: Instance, state: State, step: Sequence[PlanOp], t: int, masses: dict[int, int]) -> Step:
    """Every rule of one step of a plan, in ``state`` (``masses``: its :func:`_site_masses`): the step, or a
    :class:`PlanError` naming the rule."""
    if not step:
        raise PlanError(f"step {t}: no unit acts (a step needs at least one unit)", t)
    ri = inst.robot_index
    used_by: dict[str, str] = {}
    source_of: dict[str, str] = {}

    for op in step:
        unit = "+".join(op.robots) if op.robots else "?"
        where = f"step {t}, unit {unit}"
        _check_robots(inst, op, t, where, unit, used_by)
        mass = _check_sites(inst, op, t, where, masses)
        if len(op.robots) == 1:
            _check_solo(inst, state, op, t, where, mass)
        else:
            _check_pair(inst, state, op, t, where, mass)
        # -- travel
        a, dest = inst.site_index[op.anchor], inst.site_index[op.dest]
        for rid in op.robots:
            pos = state.robot_pos[ri[rid]]
            if inst.dist[pos][a] == math.inf:
                raise PlanError(
                    f"{where}: no path from {rid}'s position {inst.site_ids[pos]} to {op.anchor}", t
                )
        if inst.dist[a][dest] == math.inf:
            raise PlanError(f"{where}: no path from {op.anchor} to {op.dest}", t)
        for s in op.sources:
            if s in source_of:
                raise PlanError(
                    f"step {t}: source {s} is used by two units ({source_of[s]} and {unit})", t
                )
            source_of[s] = unit

    for op in step:
        if op.dest in source_of:
            unit = "+".join(op.robots)
            raise PlanError(
                f"step {t}, unit {unit}: destination {op.dest} is a source of unit "
                f"{source_of[op.dest]} in the same step (bundles do not chain)",
                t,
            )
    return ops_from_ids(inst, [step])[0]


def _check_robots(inst: Instance, op: PlanOp, t: int, where: str, unit: str, used_by: dict[str, str]) -> None:
    """A unit's robots: one or a pair of two known, different robots, none in two units; its flags fit it."""
    ri = inst.robot_index
    if len(op.robots) not in (1, 2):
        raise PlanError(f"{where}: a unit is one robot or a pair, got {len(op.robots)} robots", t)
    for rid in op.robots:
        if rid not in ri:
            raise PlanError(f"{where}: unknown robot '{rid}'", t)
    if len(op.robots) == 2 and op.robots[0] == op.robots[1]:
        raise PlanError(f"{where}: a pair needs two different robots", t)
    for rid in op.robots:
        if rid in used_by:
            raise PlanError(f"step {t}: robot {rid} is in two units ({used_by[rid]} and {unit})", t)
        used_by[rid] = unit
    for key, value, applies in (("dock", op.dock, 2), ("split", op.split, 1)):
        if value is not None and len(op.robots) != applies:
            raise PlanError(f"{where}: '{key}' is a flag of {'pair' if applies == 2 else 'solo'} units only", t)


def _check_sites(inst: Instance, op: PlanOp, t: int, where: str, masses: dict[int, int]) -> int:
    """A unit's sites: known, its sources distinct and holding bundles, anchor among them, a fit destination; its mass."""
    si = inst.site_index
    for s in (*op.sources, op.anchor, op.dest):
        if s not in si:
            raise PlanError(f"{where}: unknown site '{s}'", t)
    if not op.sources:
        raise PlanError(f"{where}: 'from' names no source", t)
    if len(set(op.sources)) != len(op.sources):
        raise PlanError(f"{where}: a source is listed twice", t)
    if op.anchor not in op.sources:
        raise PlanError(f"{where}: anchor {op.anchor} is not among its sources", t)
    for s in op.sources:
        if masses.get(si[s], 0) == 0:
            raise PlanError(f"{where}: source {s} holds no bundle", t)
    if op.dest in op.sources:
        raise PlanError(f"{where}: destination {op.dest} is one of its own sources", t)
    if inst.site_kinds[si[op.dest]] is SiteKind.ROBOT_START:
        raise PlanError(
            f"{where}: destination {op.dest} is a robot start site; bundles go to object or goal sites",
            t,
        )
    return sum(masses[si[s]] for s in op.sources)


def _check_solo(inst: Instance, state: State, op: PlanOp, t: int, where: str, mass: int) -> None:
    """A solo unit: the mode allows it, one source, within the robot's capacity, its split flag true."""
    r = inst.robot_index[op.robots[0]]
    if not inst.mode.allows_solo:
        raise PlanError(f"{where}: solo units are not allowed in pair-only mode", t)
    if len(op.sources) != 1:
        raise PlanError(f"{where}: a solo unit moves one bundle, got {len(op.sources)} sources", t)
    cap = inst.solo_capacity_units[r]
    if mass > cap:
        raise PlanError(
            f"{where}: mass {inst.format_mass(mass)} exceeds solo capacity "
            f"{inst.format_mass(cap)} of {op.robots[0]}",
            t,
        )
    was_docked = state.partner[r] != r
    if op.split is not None and op.split != was_docked:
        raise PlanError(
            f"{where}: marked split: {str(op.split).lower()}, but {op.robots[0]} was "
            f"{'docked' if was_docked else 'solo'}",
            t,
        )


def _check_pair(inst: Instance, state: State, op: PlanOp, t: int, where: str, mass: int) -> None:
    """A pair unit: the mode allows it, docked (or both solo), its dock flag true, within capacity and reach."""
    ri, si = inst.robot_index, inst.site_index
    a = si[op.anchor]
    r, q = ri[op.robots[0]], ri[op.robots[1]]
    if not inst.mode.allows_pairs:
        raise PlanError(f"{where}: pair units are not allowed in single-only mode", t)
    pr, pq = state.partner[r], state.partner[q]
    docked = pr == q
    if not docked and not (pr == r and pq == q):
        busy = op.robots[0] if pr != r else op.robots[1]
        other = inst.robots[state.partner[ri[busy]]].id
        raise PlanError(
            f"{where}: {op.robots[0]} and {op.robots[1]} were never docked to each other, "
            f"and {busy} is docked to {other} (a pair unit needs robots docked to each "
            "other, or both solo to dock)",
            t,
        )
    if op.dock is not None and op.dock == docked:
        raise PlanError(
            f"{where}: marked dock: {str(op.dock).lower()}, but the robots were "
            f"{'already' if docked else 'not'} docked",
            t,
        )
    cap = inst.pair_capacity_units
    if mass > cap:
        raise PlanError(
            f"{where}: mass {inst.format_mass(mass)} exceeds pair capacity {inst.format_mass(cap)}", t
        )
    if len(op.sources) > 1 and not inst.can_skim:
        raise PlanError(
            f"{where}: skimming more than one site needs coordinates, and this instance has none",
            t,
        )
    reach = inst.reach(r, q)
    for s in op.sources:
        dd = inst.dist[a][si[s]]
        if dd > reach:
            raise PlanError(
                f"{where}: source {s} is {_fmt(dd)} from anchor {op.anchor}, beyond reach {_fmt(reach)}",
                t,
            )
