"""PDDL export through unified-planning, and the map from sequential plans back.

* :mod:`~mocct_smt.pddl.domains` holds the lifted domains (the same for
  every instance) as a unified-planning model, and
  :mod:`~mocct_smt.pddl.lifted` states an instance over them: the UP problem
  (:func:`lifted_problem`) and its PDDL texts (:func:`build_lifted`, the
  default export);
* :mod:`~mocct_smt.pddl.problem` builds the ground sequential UP problem
  (:func:`build_task`, ``export-pddl --ground``), classical or numeric;
* :mod:`~mocct_smt.pddl.goal` compiles the goal with a walker;
* :mod:`~mocct_smt.pddl.writer` writes a problem's PDDL texts, and
  :mod:`~mocct_smt.pddl.export` the files ``domain.pddl`` and ``problem.pddl``;
* :mod:`~mocct_smt.pddl.plans` turns a sequential plan back into a step plan;
* :mod:`~mocct_smt.pddl.planners` runs the planner packages (command lines,
  exit codes, the process group).
"""

from .errors import GoalFalseError, GroundingCapError, PddlExportError
from .export import export_pddl
from .lifted import LiftedTask, build_lifted, lifted_problem
from .names import NameMap
from .plans import (
    group_steps,
    looks_like_pddl_plan,
    parse_plan_lines,
    read_lifted_plan,
    read_pddl_plan,
    read_plan_for_instance,
    sequential_to_ops,
)
from .problem import ActionInfo, PddlTask, build_task
from .writer import pddl_texts

__all__ = [
    "ActionInfo",
    "LiftedTask",
    "build_lifted",
    "lifted_problem",
    "parse_plan_lines",
    "read_lifted_plan",
    "read_plan_for_instance",
    "GoalFalseError",
    "GroundingCapError",
    "NameMap",
    "PddlExportError",
    "PddlTask",
    "build_task",
    "export_pddl",
    "group_steps",
    "looks_like_pddl_plan",
    "pddl_texts",
    "read_pddl_plan",
    "sequential_to_ops",
]
