"""Helpers shared by the PDDL tests: a round trip through files and SymK."""

from __future__ import annotations

import contextlib
import warnings
from pathlib import Path
from typing import Any

import yaml

from mocct_smt import Instance
from mocct_smt.pddl import build_task, export_pddl, group_steps, sequential_to_ops
from mocct_smt.steps import Step

PAPER = Path(__file__).resolve().parents[2] / "domains" / "paper"

#: The paper scenarios cut to a few of their objects, for the planners' slow tests: the full
#: scenarios are past what SymK (through UP's reader: 2.3 MB of ground export for fig1) and ENHSP finish
#: in the suite's 300 s per test on a 2-core machine; bench/pddl_paper.py reports those. Each cut keeps its
#: scenario's robots, capacities, tail, overheads, horizon and mode, and the kind of goal: a count of tagged
#: objects with a site count (fig1, s2), every tagged object home (physical-*), F3's three-site counts in
#: the form that fits three objects (f3).
PAPER_CUTS: dict[str, tuple[tuple[str, ...], str | None]] = {
    "fig1": (("o1", "o4"), "count(o. pink(o) & at(o, G1)) >= 2 & num(G1) == 2"),  # fetched alone, in parallel
    "s2": (("o1", "o5"), "count(o. pink(o) & at(o, G1)) >= 1 & num(G1) == 2"),  # skimmed together by the pair
    "physical-both": (("o3", "o4"), None),
    "physical-pair-only": (("o3", "o4"), None),
    "physical-single-only": (("o3", "o4"), None),
    "f3": (("o2", "o5", "o6"), "0 < num(G2) < num(G1) & num(G3) == num(G1) - num(G2) - 1"),
}


def paper_cut(name: str) -> Instance:
    """``domains/paper/NAME.yaml`` with only the objects of PAPER_CUTS (and its goal, where given)."""
    keep, goal = PAPER_CUTS[name]
    data = yaml.safe_load((PAPER / f"{name}.yaml").read_text())
    data["objects"] = [o for o in data["objects"] if o["id"] in keep]
    assert len(data["objects"]) == len(keep), name
    if goal is not None:
        data["goal"] = goal
    data["name"] = f"{data['name']}-cut{len(keep)}"
    return Instance.from_dict(data, source=f"<{name} cut to {', '.join(keep)}>")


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
