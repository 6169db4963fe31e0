"""Sequential plans back to step plans.

:func:`sequential_to_ops` replays the planner's actions: the drives
(``approach``, ``approachleft``, ``approachpair``, ``leave``) only commit
robots, the step boundaries (``next-k``) are skipped, and each transfer
becomes one :class:`~mocct_smt.steps.Operation`, taken with the robots at the
positions they drove from (a committed robot cannot act in between, so its
position in the step model has not changed). Each operation carries what the
planner paid for it (its drives plus its transfer). A drive never followed by
its transfer is dropped: that robot simply does not act. The replay is as
strict as the export: a robot that drives again before its transfer, or a step
boundary out of order (a repeated action), is refused, and so is a
``; cost = N`` comment that is not what the actions cost
(:func:`check_cost_comment`).

:func:`group_steps` then puts consecutive operations into one step while the
step rules allow it against the state at the start of the step, and the
step-model path lengths there equal what the planner paid: the robots are
disjoint and have not moved since the step began, no source is a source or
destination of the step so far, the destination is not one of its sources
(bundles do not chain inside a step), and a pair that docks was solo at the
step's start. The export's own step boundaries (``next-k``, at most
``horizon`` steps) follow the same rules, so they give a grouping too:
:func:`group_steps` returns the greedy grouping, or the planner's when that
has fewer steps (greedy is minimal except when a robot acts in the step in
which its partner left it, where a later block start changes its split
overhead).
"""

from __future__ import annotations

import re
from collections.abc import Iterable, Iterator, Sequence
from typing import TYPE_CHECKING

from ..errors import MocctError, PlanError
from ..model import Combine, Instance
from ..steps import Operation, State, Step, apply_step, initial_state, unit_lengths
from .problem import ActionInfo, PddlTask

if TYPE_CHECKING:
    from .lifted import LiftedTask

__all__ = [
    "PlanMappingError",
    "check_cost_comment",
    "group_steps",
    "looks_like_pddl_plan",
    "parse_plan_lines",
    "read_lifted_plan",
    "read_pddl_plan",
    "read_plan_for_instance",
    "sequential_to_ops",
]


class PlanMappingError(MocctError):
    """A sequential plan does not replay in the step model (an exporter bug)."""


def sequential_to_ops(inst: Instance, infos: Iterable[ActionInfo]) -> list[tuple[Operation, float, int]]:
    """The unit operations of a sequential plan, in plan order, with their charge.

    Parameters
    ----------
    inst
        The instance.
    infos
        The meaning of each plan action (:attr:`PddlTask.actions` of its name).

    Returns
    -------
    list of (Operation, float, int)
        Each operation, the sum of path lengths the planner paid for it, and
        the planner's step (1-based) it happened in.

    Raises
    ------
    PlanMappingError
        If a transfer happens without its drive, a robot drives again before
        its transfer, or a step boundary closes another step than the
        current one (not a plan of the export: a repeated action).
    """
    state = initial_state(inst)
    committed: dict[int, tuple[int, float]] = {}
    ops: list[tuple[Operation, float, int]] = []
    pddl_step = 1
    for info in infos:
        if info.is_drive:
            for r in info.robots:
                if r in committed:
                    # the export's drive needs a free robot: a repeated action
                    raise PlanMappingError(
                        f"robot {inst.robots[r].id} drives again ({info.kind}) before its transfer"
                        " (a repeated action?)"
                    )
                pos = info.pos_of(r)
                if state.robot_pos[r] != pos:
                    where = "its start" if pos is None else inst.site_ids[pos]
                    raise PlanMappingError(f"robot {inst.robots[r].id} drives from {where} but is not there")
            share = info.length / len(info.robots)
            for r in info.robots:
                committed[r] = (info.anchor, share)
            continue
        if not info.is_transfer:
            if info.kind == "next":
                if info.step is not None and info.step != pddl_step:
                    raise PlanMappingError(
                        f"a step boundary closes step {info.step} in step {pddl_step}"
                        " (a repeated or misplaced 'next')"
                    )
                pddl_step += 1
            continue
        paid = info.length
        for r in info.robots:
            got = committed.pop(r, None)
            if got is None or got[0] != info.anchor:
                raise PlanMappingError(
                    f"robot {inst.robots[r].id} transfers without driving to the anchor"
                )
            paid += got[1]
        assert info.dest is not None
        op = Operation(tuple(sorted(info.robots)), tuple(sorted(info.sources)), info.anchor, info.dest)
        ops.append((op, paid, pddl_step))
        state = apply_step(state, (op,))
    return ops


def _fits(inst: Instance, start: State, now: State, step: list[Operation], op: Operation, paid: float) -> bool:
    used = {r for o in step for r in o.robots}
    if used & set(op.robots):
        return False
    sources = {s for o in step for s in o.sources}
    dests = {o.dest for o in step}
    if op.dest in sources or any(s in sources or s in dests for s in op.sources):
        return False
    for r in op.robots:
        if start.robot_pos[r] != now.robot_pos[r]:
            return False
    if len(op.robots) == 2:
        r, q = op.robots
        docked = start.partner[r] == q
        if not docked and (start.partner[r] != r or start.partner[q] != q):
            return False
        if docked != (now.partner[r] == q):
            return False
    return abs(sum(unit_lengths(inst, start, op)) - paid) <= 1e-9 * max(1.0, paid)


def group_steps(inst: Instance, ops: Sequence[tuple[Operation, float, int]]) -> tuple[Step, ...]:
    """Group consecutive operations into steps (see the module docstring).

    Parameters
    ----------
    inst
        The instance.
    ops
        Unit operations in sequential order, each valid after the previous,
        with what the planner paid for each and the planner's step.

    Returns
    -------
    tuple of Step
        Each step's operations sorted by robots.
    """
    steps: list[Step] = []
    start = initial_state(inst)
    now = start
    current: list[Operation] = []
    for op, paid, _ in ops:
        if current and not _fits(inst, start, now, current, op, paid):
            steps.append(tuple(sorted(current)))
            start = now
            current = []
        current.append(op)
        now = apply_step(now, (op,))
    if current:
        steps.append(tuple(sorted(current)))
    by_planner: dict[int, list[Operation]] = {}
    for op, _, k in ops:
        by_planner.setdefault(k, []).append(op)
    if len(by_planner) < len(steps):
        return tuple(tuple(sorted(by_planner[k])) for k in sorted(by_planner))
    return tuple(steps)


_COST_LINE = re.compile(r"^\s*;\s*cost\s*=\s*([0-9]+(?:\.[0-9]+)?)(?![0-9.])", re.IGNORECASE)


def _cost_comment(text: str) -> tuple[int, float] | None:
    """``(line number, N)`` of the plan's ``; cost = N`` comment (Fast Downward, SymK), if any."""
    found = None
    for lineno, raw in enumerate(text.splitlines(), start=1):
        m = _COST_LINE.match(raw)
        if m is not None:
            found = (lineno, float(m.group(1)))
    return found


def _planner_cost(inst: Instance, ops: Sequence[tuple[Operation, float, int]], step_max: bool) -> float:
    """What the export charges for these operations, unscaled.

    The sum of the robots' path lengths, except when ``step_max`` (the lifted
    numeric export under ``combine: max``): each of the planner's steps then
    adds its longest path.
    """
    if not step_max:
        return sum(paid for _, paid, _ in ops)
    total, state, k_now, longest = 0.0, initial_state(inst), 0, 0.0
    start = state
    for op, _, k in ops:
        if k != k_now:
            total, longest, start, k_now = total + longest, 0.0, state, k
        longest = max(longest, *unit_lengths(inst, start, op))
        state = apply_step(state, (op,))
    return total + longest


def check_cost_comment(
    inst: Instance, text: str, source: str, ops: Sequence[tuple[Operation, float, int]], scale: int,
    step_max: bool = False,
) -> None:
    """Refuse a plan whose ``; cost = N`` comment is not what its actions cost in the export.

    Each action's cost is rounded to an integer (``round(length × scale)``),
    so ``N`` may differ from the exact cost by half a unit per action.

    Raises
    ------
    PlanError
        Naming the line, the declared and the actual cost.
    """
    found = _cost_comment(text)
    if found is None:
        return
    lineno, declared = found
    actual = _planner_cost(inst, ops, step_max) * scale
    n_actions = sum(1 for _ in _action_lines(text, source))
    if abs(declared - actual) > 0.5 * n_actions + 1e-9 * max(1.0, actual):
        raise PlanError(
            f"{source}:{lineno}: the plan says '; cost = {declared:.15g}', but its actions cost "
            f"{actual:.0f} in the export's units (path lengths × {scale})"
        )


_PLAN_LINE = re.compile(r"^(?:\d+(?:\.\d+)?\s*:\s*)?\(\s*([^()\s]+)((?:\s+[^()\s]+)*)\s*\)\s*(?:\[[^\]]*\])?$")


def looks_like_pddl_plan(text: str) -> bool:
    """Whether a plan file's text is a PDDL plan (``(action)`` lines) rather than JSON."""
    for line in text.splitlines():
        line = line.strip()
        if not line:
            continue
        return line.startswith(";") or line.startswith("(") or bool(re.match(r"\d+(\.\d+)?\s*:", line))
    return False


def _action_lines(text: str, source: str) -> Iterator[tuple[int, str, list[str]]]:
    """``(line number, action, arguments)`` of every action line, lower case, lazily.

    Raises
    ------
    PlanError
        For a line that is not an action.
    """
    for lineno, raw in enumerate(text.splitlines(), start=1):
        line = raw.split(";", 1)[0].strip()
        if not line:
            continue
        m = _PLAN_LINE.match(line)
        if m is None:
            raise PlanError(f"{source}:{lineno}: not a PDDL plan action: {line!r}")
        yield lineno, m.group(1).lower(), [a.lower() for a in m.group(2).split()]


def parse_plan_lines(text: str, source: str = "<plan>") -> list[tuple[str, list[str]]]:
    """``(action, arguments)`` of every action line of a planner's plan, lower case.

    Reads ``sas_plan`` of Fast Downward and SymK and ENHSP's and Optic-style
    ``0.000: (action args) [1]`` lines; ``;`` starts a comment.

    Raises
    ------
    PlanError
        For a line that is not an action, or a plan without actions.
    """
    out = [(name, args) for _, name, args in _action_lines(text, source)]
    if not out:
        raise PlanError(f"{source}: the PDDL plan has no actions")
    return out


def read_lifted_plan(task: LiftedTask, text: str, source: str = "<plan>") -> tuple[Step, ...]:
    """The step plan of a planner's plan for the lifted export of ``task``.

    Raises
    ------
    PlanError
        For a line that is not an action, an action or object the export
        does not have (a plan for another problem), or actions that do not
        replay.
    """
    from .lifted import lifted_plan_infos

    infos = lifted_plan_infos(task, parse_plan_lines(text, source), source)
    try:
        ops = sequential_to_ops(task.inst, infos)
    except PlanMappingError as exc:
        raise PlanError(f"{source}: the PDDL plan does not replay: {exc}") from None
    # the lifted numeric export charges the step maximum under max; every other export the sum
    step_max = task.numeric and task.inst.combine is Combine.MAX
    check_cost_comment(task.inst, text, source, ops, task.scale, step_max)
    return group_steps(task.inst, ops)


def read_plan_for_instance(inst: Instance, text: str, source: str, numeric: bool = False) -> tuple[Step, ...]:
    """The step plan of a planner's plan for either export of ``inst``.

    A plan whose actions take arguments is for the lifted export (the
    default of ``export-pddl``); one of ground actions only, for ``--ground``.
    """
    lines = parse_plan_lines(text, source)
    if any(args for _, args in lines):
        from .lifted import build_lifted

        return read_lifted_plan(build_lifted(inst, numeric=numeric), text, source)
    from .problem import build_task

    return read_pddl_plan(build_task(inst, numeric=numeric), text, source)


def read_pddl_plan(task: PddlTask, text: str, source: str = "<plan>") -> tuple[Step, ...]:
    """The step plan of a planner's plan file for the export of ``task``.

    Reads what planners write (``sas_plan`` of Fast Downward and SymK, ENHSP's
    and Optic-style ``0.000: (action) [1]`` lines): one ground action per
    line, ``;`` comments; names are matched case-insensitively, as PDDL
    does. The actions are replayed (:func:`sequential_to_ops`) and grouped
    into steps (:func:`group_steps`); the caller validates the steps.

    Parameters
    ----------
    task
        The export the plan was made for (:func:`~mocct_smt.pddl.build_task`
        of the same instance and variant: the names are deterministic).
    text
        The plan file's text.
    source
        The file name, for messages.

    Returns
    -------
    tuple of Step

    Raises
    ------
    PlanError
        For a line that is not an action, an action the export does not have,
        actions that do not replay (a transfer without its drive, a repeated
        drive or step boundary), or a ``; cost = N`` comment that is not what
        the actions cost.
    """
    by_name = {name.lower(): info for name, info in task.actions.items()}
    infos: list[ActionInfo] = []
    for lineno, name, args in _action_lines(text, source):
        info = by_name.get(name)
        if info is None:
            variant = "numeric" if task.numeric else "classical"
            other = "the classical export (drop --numeric)" if task.numeric else "the --numeric export (pass --numeric)"
            raise PlanError(
                f"{source}:{lineno}: action '{name}' is not in the {variant} PDDL export of this instance"
                f" (a plan for another instance, or for {other}?)"
            )
        if args:
            raise PlanError(f"{source}:{lineno}: action '{name}' is ground and takes no arguments")
        infos.append(info)
    if not infos:
        raise PlanError(f"{source}: the PDDL plan has no actions")
    try:
        ops = sequential_to_ops(task.inst, infos)
    except PlanMappingError as exc:
        raise PlanError(f"{source}: the PDDL plan does not replay: {exc}") from None
    check_cost_comment(task.inst, text, source, ops, task.scale)  # the ground exports charge the sum
    return group_steps(task.inst, ops)
