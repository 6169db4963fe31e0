"""External planners as engines: ``pddl:symk-opt``, ``pddl:fast-downward``,
``pddl:fast-downward-opt``, ``pddl:enhsp``.

The instance is built as a sequential UP problem (:mod:`mocct_smt.pddl`),
solved by unified-planning's ``OneshotPlanner``, checked by UP's own plan
validator, mapped back to a step plan (drives commit robots, transfers become
unit operations, consecutive independent operations are grouped into steps)
and returned; :func:`mocct_smt.api.solve` then replays it in the validator.

Statuses. Every step plan serialises into a sequential plan of no greater
cost (``combine: sum``), and every sequential plan groups back into a step
plan of the same cost. So, under ``sum``, a plan proven optimal by an optimal
planner is ``optimal`` when its grouping fits in the horizon. When it needs
more steps than the horizon, the result is ``unknown`` (its cost is still a
lower bound on any step plan within the horizon, recorded in ``stats``).
Under ``max`` the planner optimises the sum of path lengths, so its plans are
``feasible``. A planner's "unsolvable" is ``infeasible`` (no sequential plan,
hence no step plan within the horizon, which the export counts); so is
"no plan" from the complete searches of ``symk-opt`` and
``fast-downward-opt`` (an exhausted search space; UP reports it as
``UNSOLVABLE_INCOMPLETELY`` because Fast Downward's exit code does not
distinguish it); a timeout is ``unknown``.

``fast-downward-opt``: UP's ``fast-downward-opt`` runs A* with LM-cut, which
does not support conditional effects, and the export needs them; this engine
runs Fast Downward with A* and h^max instead (admissible, and supported with
conditional effects), so a plan it finds is optimal.
"""

from __future__ import annotations

import contextlib
import math
import os
import tempfile
import time
from collections.abc import Iterator
from typing import Any

from ..errors import EngineUnavailableError, MocctError
from ..model import Combine, Instance
from ..plan import SolveResult, Status, plan_cost
from .base import EngineOptions

__all__ = [
    "PLANNERS",
    "run",
    "run_enhsp",
    "run_fast_downward",
    "run_fast_downward_opt",
    "run_symk_opt",
    "solve_pddl",
]

#: engine suffix -> (UP engine name, UP params, numeric variant, proves optimality)
PLANNERS: dict[str, tuple[str, dict[str, Any], bool, bool]] = {
    "symk-opt": ("symk-opt", {}, False, True),
    "fast-downward": ("fast-downward", {}, False, False),
    "fast-downward-opt": ("fast-downward", {"fast_downward_search_config": "astar(hmax())"}, False, True),
    "enhsp": ("enhsp", {}, True, False),
}


class PlannerError(MocctError):
    """The external planner failed, or returned a plan UP's validator rejects."""


def solve_pddl(inst: Instance, planner: str, time_limit: float | None = None) -> SolveResult:
    """Solve ``inst`` with an external planner through unified-planning.

    Parameters
    ----------
    inst
        The instance.
    planner
        ``symk-opt``, ``fast-downward``, ``fast-downward-opt`` or ``enhsp``.
    time_limit
        Wall-clock seconds for the planner.

    Returns
    -------
    SolveResult

    Raises
    ------
    EngineUnavailableError
        For an unknown planner, or one that is not installed.
    PlannerError
        When the planner fails or UP's validator rejects its plan.
    """
    from ..pddl import build_task, group_steps, sequential_to_ops

    engine = f"pddl:{planner}"
    if planner not in PLANNERS:
        raise EngineUnavailableError(
            f"unknown planner '{planner}' (choose from {', '.join('pddl:' + p for p in PLANNERS)})"
        )
    up_name, params, numeric, optimal_planner = PLANNERS[planner]
    t0 = time.perf_counter()
    if _goal_decided_false(inst):
        # no state satisfies the goal: nothing for a planner to search
        return SolveResult(Status.INFEASIBLE, None, None, None, engine, inst.horizon, {"time_s": 0.0})
    task = build_task(inst, numeric=numeric)
    t_build = time.perf_counter() - t0
    stats: dict[str, Any] = {
        "ground_actions": task.n_actions,
        "cost_scale": task.scale,
        "build_s": round(t_build, 3),
    }
    if task.warnings:
        stats["warning"] = task.warnings[0]
    from unified_planning.engines import PlanGenerationResultStatus as PS
    from unified_planning.engines import ValidationResultStatus

    factory = task.env.factory
    remaining = None if time_limit is None else max(1.0, time_limit - t_build)
    params = dict(params)
    if remaining is not None:
        # UP's timeout starts only once it has written the PDDL; the planner's
        # own search limit keeps the whole run nearer the time limit
        if up_name == "symk-opt":
            params["symk_search_time_limit"] = f"{int(remaining)}s"
        elif up_name == "fast-downward":
            params["fast_downward_search_time_limit"] = f"{int(remaining)}s"
    try:
        planner_obj = factory.OneshotPlanner(name=up_name, params=params)
    except Exception as exc:  # UP raises its own errors for missing engines
        raise EngineUnavailableError(
            f"engine '{engine}' needs the planner '{up_name}', which unified-planning cannot load: {exc}"
        ) from None
    t1 = time.perf_counter()
    try:
        # Fast Downward and SymK write their translation to ./output.sas: runs
        # started from the same directory (test workers, parallel jobs) would
        # overwrite each other's task, so each planner runs in its own directory
        with planner_obj, tempfile.TemporaryDirectory(prefix="mocct-pddl-") as work, _chdir(work):
            res = planner_obj.solve(task.problem, timeout=remaining)
    except KeyboardInterrupt:
        # Ctrl-C behaves like the time limit
        stats["planner_status"] = "interrupted"
        return SolveResult(Status.UNKNOWN, None, None, None, engine, inst.horizon, stats)
    stats["planner_s"] = round(time.perf_counter() - t1, 3)
    stats["planner_status"] = res.status.name
    stats["time_s"] = round(time.perf_counter() - t0, 3)
    # SymK and A* are complete: when they stop without a plan (UP's
    # UNSOLVABLE_INCOMPLETELY, Fast Downward's exit code 12), the space is exhausted
    if res.status is PS.UNSOLVABLE_PROVEN or (optimal_planner and res.status is PS.UNSOLVABLE_INCOMPLETELY):
        return SolveResult(Status.INFEASIBLE, None, None, None, engine, inst.horizon, stats)
    if res.plan is None or res.status not in (PS.SOLVED_OPTIMALLY, PS.SOLVED_SATISFICING):
        log = " ".join(m.message for m in res.log_messages or [])
        stopped_by_limit = "time limit has been reached" in log.lower() or "search exit code: 23" in log
        if res.status is PS.INTERNAL_ERROR and remaining is not None and stopped_by_limit:
            # the planner's own search limit (set above): SymK says so and
            # exits with code 23, which UP reports as an internal error
            stats["planner_status"] = "TIMEOUT (the planner's own search limit)"
            return SolveResult(Status.UNKNOWN, None, None, None, engine, inst.horizon, stats)
        if res.status in (PS.INTERNAL_ERROR, PS.UNSUPPORTED_PROBLEM):
            last = " ".join(log.split())[-300:]  # one line
            raise PlannerError(f"engine '{engine}': planner status {res.status.name}: ...{last}")
        return SolveResult(Status.UNKNOWN, None, None, None, engine, inst.horizon, stats)
    plan = res.plan
    with factory.PlanValidator(problem_kind=task.problem.kind, plan_kind=plan.kind) as validator:
        check = validator.validate(task.problem, plan)
    if check.status is not ValidationResultStatus.VALID:
        raise PlannerError(f"engine '{engine}': UP's plan validator rejects the planner's plan")
    infos = [task.actions[ai.action.name] for ai in plan.actions]
    stats["planner_steps"] = 1 + sum(1 for i in infos if i.kind == "next")
    ops = sequential_to_ops(inst, infos)
    steps = group_steps(inst, ops)
    stats["plan_actions"] = len(infos)
    stats["plan_steps"] = len(steps)
    seq_cost = sum(i.length for i in infos if i.is_drive or i.is_transfer)
    stats["sequential_cost"] = round(seq_cost, 9)
    if len(steps) > inst.horizon:
        stats["note"] = (
            f"the planner's plan groups into {len(steps)} steps, more than the horizon {inst.horizon}"
        )
        return SolveResult(Status.UNKNOWN, None, None, None, engine, inst.horizon, stats)
    cost = plan_cost(inst, steps)
    proven = (
        optimal_planner
        and inst.combine is Combine.SUM
        and (res.status is PS.SOLVED_OPTIMALLY or planner == "fast-downward-opt")
    )
    if proven:
        # the optimum of the rounded costs: the plan is within the rounding of every plan
        return SolveResult(Status.OPTIMAL, steps, cost, cost, engine, inst.horizon, stats)
    return SolveResult(Status.FEASIBLE, steps, cost, None, engine, inst.horizon, stats)


@contextlib.contextmanager
def _chdir(path: str) -> Iterator[None]:
    old = os.getcwd()
    os.chdir(path)
    try:
        yield
    finally:
        os.chdir(old)


def _goal_decided_false(inst: Instance) -> bool:
    from ..goals import Op, ground

    grounded = ground(inst.goal, [o.id for o in inst.objects], {o.id: o.tags for o in inst.objects})
    return grounded.op is Op.FALSE


def run(inst: Instance, opts: EngineOptions, planner: str = "symk-opt") -> SolveResult:
    """Registry entry shared by the planners (the registry names one per planner)."""
    limit = opts.time_limit
    if limit is not None and not math.isfinite(limit):
        limit = None
    return solve_pddl(inst, planner, limit)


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
