"""Tests that the planner adapter (``mocct_smt.pddl.planners``) matches the installed planner packages.

The adapter runs the planners itself (for the process group, see its
docstring) with what it copied from the unified-planning integrations: where
the driver is, the command line, the exit-code table. These tests read each
of them from the installed package and fail when the package changes.
"""

from __future__ import annotations

import functools
import importlib.util
import sys
from typing import Any

import pytest

from mocct_smt import load_instance
from mocct_smt.pddl import lifted_problem, planners

from ..conftest import DOMAINS

PACKAGES = {"symk-opt": "up_symk", "fast-downward": "up_fast_downward",
            "fast-downward-opt": "up_fast_downward", "enhsp": "up_enhsp"}


def _integration(planner: str) -> object:
    """The package's own unified-planning engine for ``planner``, configured as the adapter runs it."""
    package = PACKAGES[planner]
    if importlib.util.find_spec(package) is None:
        pytest.fail(f"the planner package {package} is not installed (the planners extra pins it: make install)")
    if planner == "symk-opt":
        from up_symk import SymKOptimalPDDLPlanner

        return SymKOptimalPDDLPlanner()
    if planner == "fast-downward":
        from up_fast_downward import FastDownwardPDDLPlanner

        return FastDownwardPDDLPlanner()
    if planner == "fast-downward-opt":
        from up_fast_downward import FastDownwardPDDLPlanner

        return FastDownwardPDDLPlanner(fast_downward_search_config="astar(hmax())")
    from up_enhsp.enhsp_planner import ENHSPEngine

    return ENHSPEngine()


def _without_log_level(cmd: list[str]) -> list[str]:
    """A command line without the integrations' ``--log-level X`` (the driver's default is kept)."""
    out, skip = [], False
    for arg in map(str, cmd):
        if skip:
            skip = False
        elif arg == "--log-level":
            skip = True
        else:
            out.append(arg)
    return out


@pytest.mark.parametrize("planner", sorted(planners.PLANNERS))
def test_the_driver_is_where_the_adapter_expects_it(planner: str) -> None:
    """Tests that the driver script (SymK, Fast Downward) or jar (ENHSP) exists at the adapter's path, the package's."""
    engine = _integration(planner)
    path = planners.driver_path(planner)
    assert path.is_file(), path
    if planner == "enhsp":
        from up_enhsp.enhsp_planner import ENHSP_JAR

        assert str(path) == ENHSP_JAR
    elif planner == "symk-opt":
        from up_symk.symk_base import get_resource_path

        assert str(path) == get_resource_path()
    assert engine is not None


@pytest.mark.parametrize("planner", sorted(planners.PLANNERS))
def test_the_command_line_is_the_integrations(planner: str) -> None:
    """Tests that the adapter's command line is the one the package's integration builds (its default search)."""
    engine = _integration(planner)
    theirs = _without_log_level(engine._get_cmd("domain.pddl", "problem.pddl", "plan"))  # type: ignore[attr-defined]
    ours = planners.planner_command(planner, "domain.pddl", "problem.pddl", "plan")
    assert ours == theirs
    assert ours[0] in (sys.executable, "java")


@functools.cache
def _problem(numeric: bool) -> Any:
    return lifted_problem(load_instance(DOMAINS / "tiny" / "one-solo.yaml"), numeric=numeric)


def _their_status(planner: str, code: int, has_plan: bool) -> str:
    from unified_planning.plans import SequentialPlan

    if planner == "fast-downward-opt":  # the optimal integration's table (its default search is LM-cut)
        from up_fast_downward import FastDownwardOptimalPDDLPlanner

        engine: object = FastDownwardOptimalPDDLPlanner()
    else:
        engine = _integration(planner)
    problem = _problem(planner == "enhsp")
    plan = SequentialPlan([], environment=problem.environment) if has_plan else None
    return str(engine._result_status(problem, plan, code).name)  # type: ignore[attr-defined]


@pytest.mark.parametrize("planner", sorted(planners.PLANNERS))
def test_the_exit_code_table_is_the_packages_but_for_the_listed_differences(planner: str) -> None:
    """Tests that every exit code 0-40 (with and without a plan) maps as in the package's own table, except the
    deliberate differences the adapter lists (which must still be what the package says)."""
    _integration(planner)
    optimal = planners.PLANNERS[planner][1]
    found = {}
    for code in range(41):
        for has_plan in (False, True):
            ours = planners.up_status(planner, code, has_plan, optimal)
            theirs = _their_status(planner, code, has_plan)
            if ours != theirs:
                found[(code, has_plan)] = (ours, theirs)
    assert found == planners.STATUS_DIFFERENCES.get(planner, {})
