"""Results and plans: the JSON plan format of SPEC Section 5.

Engines return a :class:`SolveResult`; :func:`result_to_json` and
:func:`plan_from_json` turn it into, and read back, the SPEC's plan file.
"""

from __future__ import annotations

import json
import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from enum import Enum
from pathlib import Path
from typing import Any

from .errors import PlanError
from .model import Instance
from .steps import Operation, State, Step, apply_step, initial_state, step_cost, unit_lengths

__all__ = [
    "PlanOp",
    "SolveResult",
    "Status",
    "load_plan",
    "ops_from_ids",
    "plan_from_json",
    "plan_steps_to_ids",
    "result_to_json",
]


class Status(Enum):
    """What a result proves (SPEC Section 5)."""

    OPTIMAL = "optimal"
    FEASIBLE = "feasible"
    INFEASIBLE = "infeasible"
    UNKNOWN = "unknown"

    @property
    def has_plan(self) -> bool:
        return self in (Status.OPTIMAL, Status.FEASIBLE)

    @property
    def exit_code(self) -> int:
        """The command line's exit code for this status (SPEC Section 7)."""
        return {Status.OPTIMAL: 0, Status.FEASIBLE: 0, Status.INFEASIBLE: 3, Status.UNKNOWN: 4}[self]


@dataclass(frozen=True)
class SolveResult:
    """What an engine returns.

    Attributes
    ----------
    status
        What is proven.
    steps
        The plan (index form), or ``None`` when there is none.
    cost
        The plan's cost, recomputed from the instance, or ``None``.
    lower_bound
        The best proven lower bound on the optimum within the horizon, if any.
    engine
        The engine's name.
    horizon
        The horizon the search respected.
    stats
        Engine statistics (times, states expanded, ...).
    """

    status: Status
    steps: tuple[Step, ...] | None
    cost: float | None
    lower_bound: float | None
    engine: str
    horizon: int
    stats: Mapping[str, Any] = field(default_factory=dict)

    def __post_init__(self) -> None:
        # A result must not contradict its plan (unified-planning once misspelled
        # __post_init__, and its checks never ran: tests/test_plan.py checks these).
        if self.status.has_plan:
            if self.steps is None or self.cost is None:
                raise ValueError(f"a {self.status.value} result needs a plan and its cost")
            if len(self.steps) > self.horizon:
                raise ValueError("the plan has more steps than the horizon")
        elif self.steps is not None or self.cost is not None:
            raise ValueError(f"a {self.status.value} result has no plan")
        if self.status is Status.OPTIMAL and self.lower_bound is not None:
            assert self.cost is not None
            if self.lower_bound > self.cost * (1 + 1e-9) + 1e-9:
                raise ValueError("the lower bound exceeds the cost of the plan")
        if self.status is Status.INFEASIBLE and self.lower_bound is not None:
            raise ValueError("an infeasible result has no lower bound")


def plan_cost(inst: Instance, steps: Sequence[Step]) -> float:
    """The cost of a plan, replayed from the initial state."""
    state = initial_state(inst)
    total = 0.0
    for step in steps:
        total += step_cost(inst, state, step)
        state = apply_step(inst, state, step)
    return total


def plan_steps_to_ids(inst: Instance, steps: Sequence[Step]) -> list[list[dict[str, Any]]]:
    """The plan in the SPEC's JSON form, with dock/split flags and path lengths."""
    out: list[list[dict[str, Any]]] = []
    state: State = initial_state(inst)
    for step in steps:
        ops = []
        for op in step:
            lengths = unit_lengths(inst, state, op)
            item: dict[str, Any] = {
                "robots": [inst.robots[r].id for r in op.robots],
                "from": [inst.site_ids[s] for s in op.sources],
                "anchor": inst.site_ids[op.anchor],
                "to": inst.site_ids[op.dest],
            }
            if len(op.robots) == 2:
                item["dock"] = state.partner[op.robots[0]] != op.robots[1]
            else:
                item["split"] = state.partner[op.robots[0]] != op.robots[0]
            item["lengths"] = {
                inst.robots[r].id: round(x, 9) for r, x in zip(op.robots, lengths, strict=True)
            }
            ops.append(item)
        out.append(ops)
        state = apply_step(inst, state, step)
    return out


def _num(x: float | None) -> float | None:
    if x is None or not math.isfinite(x):
        return None
    return round(x, 9)


def result_to_json(inst: Instance, result: SolveResult) -> dict[str, Any]:
    """The SPEC Section 5 document for a result."""
    return {
        "instance": inst.name,
        "engine": result.engine,
        "status": result.status.value,
        "cost": _num(result.cost),
        "lower_bound": _num(result.lower_bound),
        "horizon": result.horizon,
        "steps": plan_steps_to_ids(inst, result.steps) if result.steps is not None else None,
        "stats": dict(result.stats),
    }


@dataclass(frozen=True, slots=True)
class PlanOp:
    """One operation as written in a plan file (ids, not indices)."""

    robots: tuple[str, ...]
    sources: tuple[str, ...]
    anchor: str
    dest: str
    dock: bool | None = None
    split: bool | None = None


def _op_from_json(item: Any, where: str) -> PlanOp:
    if not isinstance(item, dict):
        raise PlanError(f"{where}: an operation must be a mapping with robots, from, anchor, to")
    for key in ("robots", "from", "to"):
        if key not in item:
            raise PlanError(f"{where}: missing field '{key}'")
    robots = item["robots"]
    sources = item["from"]
    if not isinstance(robots, list) or not all(isinstance(r, str) for r in robots):
        raise PlanError(f"{where}: 'robots' must be a list of robot ids")
    if not isinstance(sources, list) or not all(isinstance(s, str) for s in sources):
        raise PlanError(f"{where}: 'from' must be a list of site ids")
    anchor = item.get("anchor", sources[0] if len(sources) == 1 else None)
    if not isinstance(anchor, str):
        raise PlanError(f"{where}: 'anchor' must be a site id")
    dest = item["to"]
    if not isinstance(dest, str):
        raise PlanError(f"{where}: 'to' must be a site id")
    dock = item.get("dock")
    split = item.get("split")
    return PlanOp(
        tuple(robots),
        tuple(sources),
        anchor,
        dest,
        dock if isinstance(dock, bool) else None,
        split if isinstance(split, bool) else None,
    )


@dataclass(frozen=True)
class PlanFile:
    """A plan as read from JSON: its steps and what it declares of itself."""

    steps: tuple[tuple[PlanOp, ...], ...]
    declared_cost: float | None
    status: str | None
    instance: str | None
    engine: str | None
    raw: Mapping[str, Any]


def plan_from_json(doc: Any, source: str = "<plan>") -> PlanFile:
    """Read a SPEC Section 5 plan document.

    Raises
    ------
    PlanError
        When the document is not a plan.
    """
    if not isinstance(doc, dict):
        raise PlanError(f"{source}: a plan must be a JSON object with 'steps'")
    steps_raw = doc.get("steps")
    if steps_raw is None:
        raise PlanError(f"{source}: the plan has no steps (status {doc.get('status')!r})")
    if not isinstance(steps_raw, list):
        raise PlanError(f"{source}: 'steps' must be a list of steps")
    steps = []
    for i, step in enumerate(steps_raw, start=1):
        if not isinstance(step, list):
            raise PlanError(f"{source}: step {i} must be a list of operations")
        steps.append(tuple(_op_from_json(op, f"{source}: step {i}") for op in step))
    cost = doc.get("cost")
    if cost is not None and (isinstance(cost, bool) or not isinstance(cost, int | float)):
        raise PlanError(f"{source}: 'cost' must be a number")
    return PlanFile(
        tuple(steps),
        float(cost) if cost is not None else None,
        doc.get("status"),
        doc.get("instance"),
        doc.get("engine"),
        doc,
    )


def read_plan_text(path: str | Path) -> str:
    """A plan file's text (UTF-8, a byte-order mark allowed); unreadable raises :class:`PlanError`."""
    try:
        return Path(path).read_text(encoding="utf-8-sig")
    except FileNotFoundError:
        raise PlanError(f"{path}: no such file") from None
    except UnicodeDecodeError as exc:
        raise PlanError(f"{path}: not a text file (byte {exc.start} is not UTF-8)") from None
    except OSError as exc:
        raise PlanError(f"{path}: cannot read the file ({exc.__class__.__name__})") from None


def plan_from_text(text: str, source: str = "<plan>") -> PlanFile:
    """A JSON plan's text as a :class:`PlanFile`; malformed JSON raises :class:`PlanError`."""
    try:
        doc = json.loads(text)
    except json.JSONDecodeError as exc:
        raise PlanError(f"{source}:{exc.lineno}: malformed JSON: {exc.msg}") from None
    return plan_from_json(doc, source)


def load_plan(path: str | Path) -> PlanFile:
    """Read a plan file; a malformed file raises :class:`PlanError`."""
    return plan_from_text(read_plan_text(path), str(path))


def ops_from_ids(inst: Instance, steps: Sequence[Sequence[PlanOp]]) -> tuple[Step, ...]:
    """Index form of a plan whose ids are known to exist (after validation)."""
    ri, si = inst.robot_index, inst.site_index
    out = []
    for step in steps:
        ops = []
        for op in step:
            robots = tuple(sorted(ri[r] for r in op.robots))
            ops.append(Operation(robots, tuple(sorted(si[s] for s in op.sources)), si[op.anchor], si[op.dest]))
        out.append(tuple(ops))
    return tuple(out)
