"""Helpers shared by the PDDL tests: a round trip through files and SymK."""

from __future__ import annotations

import contextlib
import warnings
from pathlib import Path
from typing import Any

from mocct_smt import Instance
from mocct_smt.pddl import build_task, export_pddl, group_steps, sequential_to_ops
from mocct_smt.steps import Step


def read_back(directory: Path) -> tuple[Any, Any]:
    """Parse DIR/domain.pddl and DIR/problem.pddl with UP's PDDLReader; (problem, env)."""
    from unified_planning.environment import get_environment
    from unified_planning.io import PDDLReader

    # UP 1.3's reader mixes in the global environment whatever it is given
    env = get_environment()
    env.credits_stream = None
    problem = PDDLReader().parse_problem(
        str(directory / "domain.pddl"), str(directory / "problem.pddl")
    )
    return problem, env


def export_quietly(inst: Instance, directory: Path, numeric: bool = False, ground: bool = True) -> None:
    """Export without the max->sum warning; the ground export unless ``ground=False``."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", UserWarning)
        export_pddl(inst, directory, numeric=numeric, ground=ground)


def round_trip(inst: Instance, directory: Path, planner: str = "symk-opt") -> tuple[tuple[Step, ...], Any]:
    """Export, read back, solve the read-back problem, map the plan back to steps.

    Returns the step plan and the planner's UP status.
    """
    export_quietly(inst, directory)
    problem, env = read_back(directory)
    # the planner writes output.sas into the working directory, as the engine runs it
    with env.factory.OneshotPlanner(name=planner) as planner_obj, contextlib.chdir(directory):
        res = planner_obj.solve(problem, timeout=120)
    assert res.plan is not None, res.status
    task = build_task(inst)
    infos = [task.actions[a.action.name] for a in res.plan.actions]
    return group_steps(inst, sequential_to_ops(inst, infos)), res.status
