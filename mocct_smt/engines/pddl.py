"""External planners as engines: ``pddl:symk-opt``, ``pddl:fast-downward``,
``pddl:fast-downward-opt``, ``pddl:enhsp``.

The instance is written as the lifted export (:mod:`mocct_smt.pddl.lifted`:
the fixed domain, the instance in the problem file), the planner runs on the
files in its own session (process group), the plan is mapped back from the
lifted action names to a step plan, checked by unified-planning's plan
validator on the same files, and returned; :func:`mocct_smt.api.solve` then
replays it in the project's validator.

Deadline. The time limit covers everything the engine does: the export, the
planner's own translation and grounding, its search, and the checks. The
planner runs with ``start_new_session``; at the deadline (or on Ctrl-C) its
whole process group is killed, so no translator or search process outlives
the call. The export and UP's check run inside unified-planning, which asks
no deadline (the export of a 100-customer CVRP took 16 s of a 10 s limit):
both run under :func:`~mocct_smt.deadline.preempting`, in an environment of
their own that is thrown away when the deadline cuts them short.

Statuses (the planner's exit code as unified-planning names it, then ours):

============================ ==========================================
planner status               result
============================ ==========================================
``SOLVED_OPTIMALLY``         ``optimal`` (SymK, A*/h^max, ``combine: sum``)
                             ``feasible`` under ``combine: max`` (the
                             classical export optimises the sum)
``SOLVED_SATISFICING``       ``feasible`` (LAMA, ENHSP)
``UNSOLVABLE_PROVEN``        ``infeasible`` (the translator or a
                             complete search proved it)
``UNSOLVABLE_INCOMPLETELY``  ``unknown`` (no proof)
``TIMEOUT``, ``MEMOUT``      ``unknown``
``INTERNAL_ERROR``           an error (one line, exit 1)
============================ ==========================================

A goal that simplifies to ``false`` is ``infeasible`` without a planner (a
proof); a plan that groups into more steps than the horizon is ``unknown``.

``fast-downward-opt``: A* with LM-cut does not support conditional effects,
and the export needs them; this engine runs A* with h^max (admissible, and
supported with conditional effects), so a plan it finds is optimal.
"""

from __future__ import annotations

import tempfile
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any, ClassVar

# unified-planning's first import (a second or more) happens when the registry loads this engine, before its
# clock starts (api.solve times get_engine apart): the export and the plan check use it
import unified_planning.io  # noqa: F401
import unified_planning.model  # noqa: F401

from ..deadline import Deadline, preempting
from ..errors import DeadlineReached, EngineUnavailableError, MocctError
from ..model import Combine, Instance
from ..pddl import planners
from ..pddl.planners import PLANNERS
from ..plan import SolveResult, Status, plan_cost
from ..stats import PddlStats
from .base import EngineOptions
from .options import Options

__all__ = [
    "PlannerError",
    "run",
    "run_enhsp",
    "run_fast_downward",
    "run_fast_downward_opt",
    "run_planner_on_texts",
    "run_symk_opt",
    "validate_with_up",
]

class PlannerError(MocctError):
    """The external planner failed, or returned a plan UP's validator rejects."""


def run_planner_on_texts(
    planner: str, domain: str, problem: str, time_limit: float | None = None
) -> tuple[str, str, float]:
    """Run a planner on PDDL texts (either export), in its own process group.

    Returns
    -------
    tuple
        The unified-planning status name, the plan text ("" when none) and
        the planner's wall-clock seconds.
    """
    if planner not in PLANNERS:
        raise EngineUnavailableError(f"unknown planner '{planner}'")
    t = time.perf_counter()
    deadline = Deadline.after(time_limit)
    with tempfile.TemporaryDirectory(prefix="mocct-pddl-") as work:
        (Path(work) / "domain.pddl").write_text(domain)
        (Path(work) / "problem.pddl").write_text(problem)
        cmd = planners.planner_command(planner, "domain.pddl", "problem.pddl", "plan")
        code, _, plan = planners.run_planner(cmd, work, deadline)
    return planners.up_status(planner, code, bool(plan.strip()), PLANNERS[planner][1]), plan, time.perf_counter() - t


def validate_with_up(domain: str, problem: str, plan: str) -> bool:
    """Whether unified-planning's plan validator accepts ``plan`` for the files' texts."""
    from unified_planning.engines import ValidationResultStatus
    from unified_planning.environment import get_environment
    from unified_planning.io import PDDLReader

    env = get_environment()
    env.credits_stream = None
    reader = PDDLReader(env)
    up_problem = reader.parse_problem_string(domain, problem)
    text = "\n".join(line.split(";", 1)[0] for line in plan.splitlines() if line.split(";", 1)[0].strip())
    up_plan = reader.parse_plan_string(up_problem, text)
    with env.factory.PlanValidator(problem_kind=up_problem.kind, plan_kind=up_plan.kind) as validator:
        return validator.validate(up_problem, up_plan).status is ValidationResultStatus.VALID


def _solve(inst: Instance, planner: str, deadline: Deadline) -> SolveResult:
    """Solve ``inst`` with an external planner on the lifted export, until ``deadline``.

    Parameters
    ----------
    inst
        The instance.
    planner
        ``symk-opt``, ``fast-downward``, ``fast-downward-opt`` or ``enhsp``.
    deadline
        When to stop, for everything (export, planner, checks).

    Returns
    -------
    SolveResult

    Raises
    ------
    EngineUnavailableError
        For an unknown planner, or one that is not installed.
    PlannerError
        When the planner fails or UP's validator rejects its plan.
    GroundingCapError
        When the instance is past a size cap of the export.
    """
    if planner not in PLANNERS:
        raise EngineUnavailableError(
            f"unknown planner '{planner}' (choose from {', '.join('pddl:' + p for p in PLANNERS)})"
        )
    run = _PlannerRun(inst, planner, deadline)
    task = run.export()
    if isinstance(task, SolveResult):
        return task
    ran = run.plan(task)
    if isinstance(ran, SolveResult):
        return ran
    return run.read_back(task, *ran)


class _PlannerRun:
    """One solve by an external planner, phase by phase: the export, the planner, its plan read back."""

    def __init__(self, inst: Instance, planner: str, deadline: Deadline) -> None:
        self.inst, self.planner, self.deadline = inst, planner, deadline
        self.engine = f"pddl:{planner}"
        self.numeric, self.optimal_planner = PLANNERS[planner]
        self.stats = PddlStats()
        self.t0 = time.perf_counter()

    def done(self, status: Status, steps: Any = None, cost: float | None = None, lb: float | None = None) -> SolveResult:
        """The result, with the time since the run began."""
        self.stats.time_s = round(time.perf_counter() - self.t0, 3)
        return SolveResult(status, steps, cost, lb, self.engine, self.inst.horizon, self.stats)

    def _not_run(self, why: str, stopped: str | None = None) -> SolveResult:
        """The planner was not started: ``unknown`` at a limit, ``infeasible`` when the goal is false."""
        self.stats.planner_status = f"not run ({why})"
        if stopped is None:
            return self.done(Status.INFEASIBLE)
        self.stats.stopped = stopped
        return self.done(Status.UNKNOWN)

    def export(self) -> Any:
        """The lifted task, or the result when no planner need (or can) run."""
        from ..pddl import GoalFalseError, build_lifted

        stats = self.stats
        try:
            with preempting(self.deadline):  # unified-planning's writer asks no deadline
                task = build_lifted(self.inst, numeric=self.numeric)
        except GoalFalseError:
            # no state satisfies the goal: a proof, nothing for a planner to search
            return self._not_run("the goal simplifies to false")
        except DeadlineReached:
            stats.export_s = round(time.perf_counter() - self.t0, 3)
            return self._not_run("time limit reached during the export", "time limit")
        stats.export_s = round(time.perf_counter() - self.t0, 3)
        stats.problem_bytes = len(task.problem)
        stats.cost_scale = task.scale
        if task.warnings:
            stats.warning = task.warnings[0]
        if self.deadline.reason() == "time limit":
            return self._not_run("time limit reached during the export", "time limit")
        return task

    def plan(self, task: Any) -> tuple[int | None, str, str] | SolveResult:
        """The planner's exit code, log and plan text, or the result of a Ctrl-C."""
        with tempfile.TemporaryDirectory(prefix="mocct-pddl-") as work:
            (Path(work) / "domain.pddl").write_text(task.domain)
            (Path(work) / "problem.pddl").write_text(task.problem)
            cmd = planners.planner_command(self.planner, "domain.pddl", "problem.pddl", "plan")
            t1 = time.perf_counter()
            try:
                code, log, plan_text = planners.run_planner(cmd, work, self.deadline)
            except KeyboardInterrupt:
                # Ctrl-C behaves like the time limit (the planner's group is killed)
                self.stats.planner_status = "interrupted"
                self.stats.stopped = "interrupted"
                return self.done(Status.UNKNOWN)
            except FileNotFoundError as exc:
                raise EngineUnavailableError(f"engine '{self.engine}' cannot start its planner: {exc}") from None
        self.stats.planner_s = round(time.perf_counter() - t1, 3)
        return code, log, plan_text

    def read_back(self, task: Any, code: int | None, log: str, plan_text: str) -> SolveResult:
        """The result from the planner's answer: its status in UP's terms, its plan mapped back and checked."""
        stats, engine = self.stats, self.engine
        stats.planner_exit = code
        if code is None:
            stats.report_null("planner_exit")  # killed at the limit: no exit code (JSON null, as ever)
        up_status = planners.up_status(self.planner, code, bool(plan_text.strip()), self.optimal_planner)
        stats.planner_status = up_status
        if code is None:
            stats.stopped = "time limit"
        if up_status == "UNSOLVABLE_PROVEN":
            return self.done(Status.INFEASIBLE)
        if up_status == "INTERNAL_ERROR":
            last = " ".join(log.split())[-300:]  # one line
            raise PlannerError(f"engine '{engine}': planner exit code {code}: ...{last}")
        if up_status not in ("SOLVED_OPTIMALLY", "SOLVED_SATISFICING"):
            return self.done(Status.UNKNOWN)
        steps = self._checked_plan(task, plan_text)
        if len(steps) > self.inst.horizon:
            stats.note = f"the planner's plan groups into {len(steps)} steps, more than the horizon {self.inst.horizon}"
            return self.done(Status.UNKNOWN)
        cost = plan_cost(self.inst, steps)
        if up_status == "SOLVED_OPTIMALLY" and (self.numeric or self.inst.combine is Combine.SUM):
            # the optimum of the rounded costs: the plan is within the rounding of every plan
            return self.done(Status.OPTIMAL, steps, cost, cost)
        return self.done(Status.FEASIBLE, steps, cost)

    def _checked_plan(self, task: Any, plan_text: str) -> Any:
        """The planner's plan in index form, once UP's validator (where it ends in time) has not rejected it."""
        from ..pddl import read_lifted_plan

        engine = self.engine
        t2 = time.perf_counter()
        try:
            steps = read_lifted_plan(task, plan_text, f"{engine} plan")
        except MocctError as exc:
            raise PlannerError(f"engine '{engine}': the planner's plan does not map back: {exc}") from None
        # UP's second opinion on the PDDL files, where it ends in time (parsing a problem of megabytes takes
        # seconds); the project's validator still replays the plan in api.solve
        self.stats.up_validation = _up_check(task.domain, task.problem, plan_text, self.deadline)
        if self.stats.up_validation == "invalid":
            raise PlannerError(f"engine '{engine}': UP's plan validator rejects the planner's plan")
        self.stats.validate_s = round(time.perf_counter() - t2, 3)
        self.stats.plan_steps = len(steps)
        return steps


def _up_check(domain: str, problem: str, plan: str, deadline: Deadline) -> str:
    """UP's verdict on the plan (``"valid"``, ``"invalid"``), or why there is none before ``deadline``."""
    if deadline.reason() == "time limit":
        return "skipped (time limit reached)"
    try:
        with preempting(deadline):
            return "valid" if validate_with_up(domain, problem, plan) else "invalid"
    except DeadlineReached:
        return "skipped (time limit reached during the check)"


@dataclass(frozen=True)
class PddlOptions(Options):
    """The options of the ``pddl:*`` engines: none (the planner's own configuration is fixed)."""

    engine: ClassVar[str] = "pddl:PLANNER"


def run(inst: Instance, opts: EngineOptions, planner: str = "symk-opt") -> SolveResult:
    """The engine ``pddl:PLANNER`` (the registry names one per planner), under ``opts.deadline``."""
    opts.of(PddlOptions)  # none to read: only that they are this engine's
    return _solve(inst, planner, opts.deadline)


def run_symk_opt(inst: Instance, opts: EngineOptions) -> SolveResult:
    """Registry entry of ``pddl:symk-opt``."""
    return run(inst, opts, "symk-opt")


def run_fast_downward(inst: Instance, opts: EngineOptions) -> SolveResult:
    """Registry entry of ``pddl:fast-downward``."""
    return run(inst, opts, "fast-downward")


def run_fast_downward_opt(inst: Instance, opts: EngineOptions) -> SolveResult:
    """Registry entry of ``pddl:fast-downward-opt``."""
    return run(inst, opts, "fast-downward-opt")


def run_enhsp(inst: Instance, opts: EngineOptions) -> SolveResult:
    """Registry entry of ``pddl:enhsp``."""
    return run(inst, opts, "enhsp")
