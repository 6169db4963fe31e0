"""A plan file checked against its instance, and its gap to a proven optimum: ``mocct-smt verify`` (SPEC Section 7).

:func:`verify_plan` reads a plan (a JSON plan file, or a planner's PDDL
plan), validates it with :func:`~mocct_smt.validate.validate_plan` and
recomputes its cost; :meth:`Verification.compared` solves the instance with
an engine that proves its optimum and measures the plan's gap to it.
:meth:`Verification.to_json` is the document ``verify --json`` prints,
:meth:`Verification.text` the report it prints otherwise, and
:meth:`Verification.plan_document` the checked plan ``verify -o`` writes.

Examples
--------
>>> from mocct_smt import load_instance
>>> from mocct_smt.verify import verify_plan
>>> inst = load_instance("domains/tiny/two-solos-sum.yaml")
>>> found = verify_plan(inst, "plan.json").compared("astar")
>>> found.valid, found.gap_percent
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from .errors import PlanError, UsageError
from .model import Instance
from .plan import (
    PlanFile,
    SolveResult,
    plan_from_json,
    plan_from_text,
    plan_steps_to_ids,
    read_plan_text,
)
from .validate import Validation, validate_plan

__all__ = ["Verification", "read_plan", "verify_plan"]


def read_plan(inst: Instance, path: str | Path, *, numeric: bool = False) -> tuple[PlanFile, str]:
    """A plan file as a :class:`~mocct_smt.plan.PlanFile`, and its format (``"json"`` or ``"pddl"``).

    A PDDL plan (a planner's ``sas_plan``: ``(action)`` lines, lifted or of
    the ``--ground`` export) is mapped back to steps through the export of
    ``inst``; the steps are then validated like any plan's.

    Parameters
    ----------
    inst
        The instance the plan is for.
    path
        The plan file.
    numeric
        The PDDL plan is for the ``--numeric`` export.

    Raises
    ------
    PlanError
        The file is empty, unreadable, neither JSON nor a PDDL plan, or not a plan.
    UsageError
        ``numeric`` with a JSON plan.
    """
    text = read_plan_text(path)
    head = text.lstrip()
    if not head:
        raise PlanError(f"{path}: the plan file is empty")
    if head[0] in "{[":
        if numeric:
            raise UsageError(f"--numeric applies to PDDL plans (a planner's sas_plan) only; {path} is a JSON plan")
        return plan_from_text(text, str(path)), "json"
    from .pddl import looks_like_pddl_plan, read_plan_for_instance

    if not looks_like_pddl_plan(text):
        lineno, first = next((i, ln.strip()) for i, ln in enumerate(text.splitlines(), 1) if ln.strip())
        raise PlanError(f"{path}:{lineno}: neither a JSON plan nor a PDDL plan: {first[:60]!r}")
    steps = read_plan_for_instance(inst, text, str(path), numeric=numeric)
    return plan_from_json({"steps": plan_steps_to_ids(inst, steps)}, str(path)), "pddl"


def _never_optimal(engine: str | None) -> bool:
    """``engine`` is registered and never reports ``optimal`` (its capabilities say so)."""
    from .engines import ENGINE_SPECS

    spec = ENGINE_SPECS.get(engine) if engine is not None else None
    return spec is not None and not spec.capabilities.reports_optimal


@dataclass(frozen=True)
class Verification:
    """What :func:`verify_plan` found, and the gap :meth:`compared` measured.

    Attributes
    ----------
    inst
        The instance.
    plan
        The plan as read.
    format
        ``"json"`` or ``"pddl"``.
    checked
        The validator's result (its recomputed cost and step costs), or
        ``None`` when the plan is invalid.
    error
        The rule the plan breaks (the validator's message), or ``None``.
    against
        The reference engine of :meth:`compared`, if any.
    reference
        Its result.
    """

    inst: Instance = field(repr=False)
    plan: PlanFile = field(repr=False)
    format: str
    checked: Validation | None
    error: str | None = None
    against: str | None = None
    reference: SolveResult | None = None

    @property
    def valid(self) -> bool:
        """The plan breaks no rule."""
        return self.checked is not None

    @property
    def gap_percent(self) -> float | None:
        """``100 (cost - optimum) / optimum`` against a proven optimum (0 when both are 0); ``None`` without one."""
        ref = self.reference
        if self.checked is None or ref is None or ref.status.value != "optimal" or ref.cost is None:
            return None
        return 0.0 if ref.cost == 0 else 100.0 * (self.checked.cost - ref.cost) / ref.cost

    def compared(self, engine: str, time_limit: float | None = None) -> Verification:
        """This verification with the instance solved by ``engine``, whose proven optimum gives the gap.

        Parameters
        ----------
        engine
            An engine whose capabilities guarantee a proof of optimality
            (``exact``, ``astar``, ``smt``, ...).
        time_limit
            Seconds for its solve; without a proof by then there is no gap.

        Raises
        ------
        PlanError
            The plan is invalid (there is no cost to compare).
        """
        if self.checked is None:
            raise PlanError(f"an invalid plan has no gap: {self.error}")
        from .api import solve

        ref = solve(self.inst, engine, time_limit=time_limit)
        return dataclasses.replace(self, against=engine, reference=ref)

    def to_json(self) -> dict[str, Any]:
        """The document ``verify --json`` prints: ``valid``, and the cost, steps and gap of a valid plan."""
        if self.checked is None:
            return {"valid": False, "error": self.error}
        doc: dict[str, Any] = {
            "valid": True,
            "format": self.format,
            "cost": round(self.checked.cost, 9),
            "steps": len(self.checked.steps),
            "step_costs": [round(c, 9) for c in self.checked.step_costs],
        }
        ref = self.reference
        if ref is not None:
            doc["against"] = self.against
            doc["reference_status"] = ref.status.value
            doc["reference_cost"] = None if ref.cost is None else round(ref.cost, 9)
            doc["lower_bound"] = None if ref.lower_bound is None else round(ref.lower_bound, 9)
            gap = self.gap_percent
            if gap is not None:
                doc["gap_percent"] = round(gap, 6)
        return doc

    def text(self) -> str:
        """The report ``verify`` prints of a valid plan: its cost, and the optimum and gap, or why there is none.

        Raises
        ------
        PlanError
            The plan is invalid (the command reports the rule it breaks on stderr).
        """
        if self.checked is None:
            raise PlanError(f"invalid plan: {self.error}")
        lines = [f"valid plan: cost {self.checked.cost:.3f} in {len(self.checked.steps)} step(s)"]
        if self.reference is not None:
            doc = self.to_json()
            if "gap_percent" in doc:
                lines.append(f"optimum ({self.against}): {doc['reference_cost']:.3f}; gap {doc['gap_percent']:.3f}%")
            else:
                lines.append(f"reference ({self.against}): {doc['reference_status']}, no proven optimum")
        return "\n".join(lines)

    def plan_document(self) -> dict[str, Any]:
        """The checked plan in the JSON plan format (SPEC Section 5), as ``verify -o`` writes it.

        ``feasible`` (a valid plan proves no optimum), the recomputed cost,
        the instance's horizon, and the plan's engine (``"pddl-plan"`` for a
        planner's plan, ``"unknown"`` where the file names none).

        Raises
        ------
        PlanError
            The plan is invalid.
        """
        if self.checked is None:
            raise PlanError(f"invalid plan: {self.error}")
        return {
            "instance": self.inst.name,
            "engine": (self.plan.engine or "unknown") if self.format == "json" else "pddl-plan",
            "status": "feasible",
            "cost": round(self.checked.cost, 9),
            "horizon": self.inst.horizon,
            "steps": plan_steps_to_ids(self.inst, self.checked.steps),
        }


def verify_plan(
    inst: Instance,
    path: str | Path,
    *,
    numeric: bool = False,
    warn: Callable[[str], None] | None = None,
) -> Verification:
    """Read the plan file at ``path`` and check it against ``inst``: every rule of the step model, its cost recomputed.

    Parameters
    ----------
    inst
        The instance.
    path
        A JSON plan file (SPEC Section 5) or a planner's PDDL plan.
    numeric
        The PDDL plan is for the ``--numeric`` export.
    warn
        Called with a warning that does not make the plan invalid (it names
        another instance than ``inst``).

    Returns
    -------
    Verification
        ``valid``, with the validator's cost and step costs; or, when the
        plan breaks a rule, ``error`` naming it.

    Raises
    ------
    PlanError
        The file is not a plan (:func:`read_plan`), or it claims ``optimal``
        for an engine that never proves an optimum (SPEC Section 5).
    UsageError
        ``numeric`` with a JSON plan.
    """
    plan, fmt = read_plan(inst, path, numeric=numeric)
    if plan.status == "optimal" and _never_optimal(plan.engine):
        # SPEC Section 5: 'optimal' is a proof, which these engines never give
        raise PlanError(
            f"{path}: 'status' is 'optimal', but engine '{plan.engine}' never proves an optimum "
            "(its plans are 'feasible')"
        )
    if warn is not None and isinstance(plan.instance, str) and plan.instance != inst.name:
        warn(f"{path} was written for instance {plan.instance!r}, not {inst.name!r}")
    try:
        checked = validate_plan(inst, plan)
    except PlanError as exc:
        return Verification(inst, plan, fmt, None, error=exc.message)
    return Verification(inst, plan, fmt, checked)
