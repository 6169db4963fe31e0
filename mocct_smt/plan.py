"""Results and plans: the JSON plan format of SPEC Section 5.

Engines return a :class:`SolveResult`; :func:`result_to_json` and
:func:`plan_from_json` turn it into, and read back, the SPEC's plan file.
"""

from __future__ import annotations

import json
import math
import sys
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from enum import Enum
from pathlib import Path
from typing import Any

from .errors import PlanError
from .model import Instance
from .stats import Stats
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
        Engine statistics (times, states expanded, ...): one of the typed
        families of :mod:`mocct_smt.stats`. The fields every engine shares
        are typed attributes (``stats.stopped``, ``stats.proof``,
        ``stats.time_s``, ``stats.proved_by``, ...), a family's own through
        :meth:`~mocct_smt.stats.Stats.of_family`; as a mapping they are the
        plan file's ``stats`` (SPEC Section 5). A plain mapping given here
        becomes a :class:`~mocct_smt.stats.Stats`.
    """

    status: Status
    steps: tuple[Step, ...] | None
    cost: float | None
    lower_bound: float | None
    engine: str
    horizon: int
    stats: Stats = field(default_factory=Stats)

    def __post_init__(self) -> None:
        if not isinstance(self.stats, Stats):  # a caller's own mapping: typed at the boundary
            object.__setattr__(self, "stats", Stats.of(self.stats))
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
        state = apply_step(state, step)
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
        state = apply_step(state, step)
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
        "stats": _finite(result.stats),
    }


def _finite(value: Any) -> Any:
    """``value`` with every non-finite float (a bound of ``inf``) as None: JSON has no Infinity or NaN."""
    if isinstance(value, float):
        return value if math.isfinite(value) else None
    if isinstance(value, Mapping):
        return {k: _finite(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [_finite(v) for v in value]
    return value


@dataclass(frozen=True, slots=True)
class PlanOp:
    """One operation as written in a plan file (ids, not indices)."""

    robots: tuple[str, ...]
    sources: tuple[str, ...]
    anchor: str
    dest: str
    dock: bool | None = None
    split: bool | None = None
    lengths: tuple[tuple[str, float], ...] | None = None  # (robot, path length) as written, in the file's order


STATUSES = tuple(s.value for s in Status)


def _number(value: Any) -> float | None:
    """A JSON number as a finite float, else ``None`` (a bool, a string, an overflowing integer)."""
    if isinstance(value, bool) or not isinstance(value, int | float):
        return None
    try:
        x = float(value)
    except OverflowError:
        return None
    return x if math.isfinite(x) else None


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
    unit = "+".join(robots) or "?"
    twice = next((r for i, r in enumerate(robots) if r in robots[:i]), None)
    if twice is not None:
        raise PlanError(f"{where}, unit {unit}: robot {twice} is listed twice (a unit is one robot or two different ones)")
    flags: dict[str, bool | None] = {}
    for key in ("dock", "split"):  # which units they apply to: the validator, after the robots
        value = item.get(key)
        if value is not None and not isinstance(value, bool):
            raise PlanError(f"{where}, unit {unit}: '{key}' must be true or false, got {_short(value)}")
        flags[key] = value
    lengths = None
    if item.get("lengths") is not None:
        raw = item["lengths"]
        if not isinstance(raw, dict):
            raise PlanError(f"{where}, unit {unit}: 'lengths' must map each of the unit's robots to its path length")
        values = {r: _number(x) for r, x in raw.items()}
        if any(x is None or x < 0 for x in values.values()):
            raise PlanError(f"{where}, unit {unit}: 'lengths' must be finite numbers >= 0")
        # which robots it names is checked by the validator, after the robots themselves
        lengths = tuple((r, float(x)) for r, x in values.items() if x is not None)
    return PlanOp(tuple(robots), tuple(sources), anchor, dest, flags["dock"], flags["split"], lengths)


@dataclass(frozen=True)
class PlanFile:
    """A plan as read from JSON: its steps and what it declares of itself."""

    steps: tuple[tuple[PlanOp, ...], ...]
    declared_cost: float | None
    status: str | None
    instance: str | None
    engine: str | None
    raw: Mapping[str, Any]
    declared_lower_bound: float | None = None
    declared_horizon: int | None = None


def plan_from_json(doc: Any, source: str = "<plan>") -> PlanFile:
    """Read a SPEC Section 5 plan document.

    Raises
    ------
    PlanError
        When the document is not a plan.
    """
    if not isinstance(doc, dict):
        raise PlanError(f"{source}: a plan must be a JSON object with 'steps'")
    # the fields of SPEC Section 5, each checked for its type and range
    for key in ("instance", "engine"):
        if doc.get(key) is not None and not isinstance(doc[key], str):
            raise PlanError(f"{source}: '{key}' must be a string, got {_short(doc[key])}")
    status = doc.get("status")
    if status is not None and status not in STATUSES:
        raise PlanError(f"{source}: 'status' must be one of {', '.join(STATUSES)}, got {_short(status)}")
    numbers: dict[str, float | None] = {}
    for key in ("cost", "lower_bound"):
        value = doc.get(key)
        x = _number(value)
        if value is not None and (x is None or x < 0):
            raise PlanError(f"{source}: '{key}' must be a finite number >= 0, got {_short(value)}")
        numbers[key] = x
    horizon = doc.get("horizon")
    if horizon is not None and (isinstance(horizon, bool) or not isinstance(horizon, int) or horizon < 1):
        raise PlanError(f"{source}: 'horizon' must be a positive integer, got {_short(horizon)}")
    if doc.get("stats") is not None and not isinstance(doc["stats"], dict):
        raise PlanError(f"{source}: 'stats' must be a mapping, got {_short(doc['stats'])}")
    steps_raw = doc.get("steps")
    if status in ("infeasible", "unknown") and steps_raw is not None:
        raise PlanError(f"{source}: 'status' is {status!r}, which has no plan, but 'steps' holds one")
    if steps_raw is None:
        raise PlanError(f"{source}: the plan has no steps (status {status!r})")
    if not isinstance(steps_raw, list):
        raise PlanError(f"{source}: 'steps' must be a list of steps")
    if horizon is not None and len(steps_raw) > horizon:
        raise PlanError(f"{source}: 'steps' has {len(steps_raw)} steps, more than the plan's 'horizon' {horizon}")
    # the lower bound is checked against the recomputed cost by the validator, after
    # the declared cost: a lowered 'cost' is a wrong cost, not a wrong lower bound
    cost, lower = numbers["cost"], numbers["lower_bound"]
    steps = []
    for i, step in enumerate(steps_raw, start=1):
        if not isinstance(step, list):
            raise PlanError(f"{source}: step {i} must be a list of operations")
        steps.append(tuple(_op_from_json(op, f"{source}: step {i}") for op in step))
    return PlanFile(
        tuple(steps),
        cost,
        status,
        doc.get("instance"),
        doc.get("engine"),
        doc,
        lower,
        horizon,
    )


def _short(value: Any) -> str:
    """A value for an error message: its repr, cut to one short line (a 5000-digit number stays readable)."""
    try:
        text = repr(value)
    except ValueError:  # an int too long for str() (sys.get_int_max_str_digits)
        return f"an integer of about {int(value.bit_length() * 0.30103)} digits"
    return text if len(text) <= 40 else text[:37] + "..."


def read_plan_text(path: str | Path) -> str:
    """A plan file's text (UTF-8, a byte-order mark allowed), within the input size limit.

    Raises
    ------
    PlanError
        The file is missing, unreadable, not UTF-8, or larger than
        :data:`~mocct_smt.limits.MAX_INPUT_BYTES`.
    """
    from .io import read_text

    return read_text(path, lambda rule: PlanError(f"{path}: {rule}"), encoding="utf-8-sig")


def plan_from_text(text: str, source: str = "<plan>") -> PlanFile:
    """A JSON plan's text as a :class:`PlanFile`; malformed JSON raises :class:`PlanError`."""
    try:
        doc = json.loads(text)
    except json.JSONDecodeError as exc:
        raise PlanError(f"{source}:{exc.lineno}: malformed JSON: {exc.msg}") from None
    except RecursionError:
        raise PlanError(f"{source}: the JSON is nested too deeply to be a plan") from None
    except ValueError:  # an integer of more digits than Python converts
        raise PlanError(
            f"{source}: malformed JSON: a number has more than {sys.get_int_max_str_digits()} digits"
        ) from None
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
