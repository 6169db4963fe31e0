"""Tests that the paper's Section 6.3 scenarios (domains/paper/) show the behaviour the paper reports."""

from __future__ import annotations

import pytest

from mocct_smt.api import solve
from mocct_smt.loader import load_instance
from mocct_smt.model import Instance
from mocct_smt.plan import PlanOp, Status
from mocct_smt.validate import validate_plan, validate_steps

from .conftest import DOMAINS

PAPER = DOMAINS / "paper"


def _shape(inst: Instance, steps: tuple) -> list[list[tuple[int, tuple[str, ...], str]]]:
    """Each step as (number of robots, moved objects' sites, destination), sorted."""
    return [
        sorted((len(op.robots), tuple(inst.site_ids[s] for s in op.sources), inst.site_ids[op.dest]) for op in step)
        for step in steps
    ]


def test_s1_optimum_is_the_papers_plan() -> None:
    """Tests that exact's optimum for S1 (Figure 12(a)) is: o1 and o4 fetched alone in parallel, then o2+o3 by a pair."""
    inst = load_instance(PAPER / "fig1.yaml")
    result = solve(inst, "exact")
    assert result.status is Status.OPTIMAL and result.steps is not None
    validate_steps(inst, result.steps)
    assert _shape(inst, result.steps) == [
        [(1, ("o1",), "G1"), (1, ("o4",), "G1")],
        [(2, ("o2", "o3"), "G1")],
    ]
    assert result.cost == pytest.approx(505.0)


def test_s2_optimum_is_the_papers_plan() -> None:
    """Tests that exact's optimum for S2 (Figure 12(b)) is: the pair takes o1+o5, then o2+o3 (T = 2)."""
    inst = load_instance(PAPER / "s2.yaml")
    result = solve(inst, "exact")
    assert result.status is Status.OPTIMAL and result.steps is not None
    validate_steps(inst, result.steps)
    assert _shape(inst, result.steps) == [
        [(2, ("o1", "o5"), "G1")],
        [(2, ("o2", "o3"), "G1")],
    ]
    assert result.cost == pytest.approx(495.0)


@pytest.mark.parametrize("engine", ["ons", "basic"])
@pytest.mark.parametrize(
    ("scenario", "plan"),
    [
        ("fig1", [[(1, ("o1",), "G1"), (1, ("o4",), "G1")], [(2, ("o2", "o3"), "G1")]]),
        ("s2", [[(2, ("o1", "o5"), "G1")], [(2, ("o2", "o3"), "G1")]]),
    ],
)
def test_paper_planners_find_the_papers_s1_and_s2_plans(engine: str, scenario: str, plan: list) -> None:
    """Tests that ons and basic, like the paper's planner, return the paper's plans for S1 and S2 (F2 asks for four of six objects, so the heuristic must be 0 at goal nodes, and a pair's largest prefix must leave out the goal's own bundle)."""
    inst = load_instance(PAPER / f"{scenario}.yaml")
    result = solve(inst, engine)
    assert result.status is Status.FEASIBLE and result.steps is not None
    validate_steps(inst, result.steps)
    assert _shape(inst, result.steps) == plan
    assert result.cost == pytest.approx(solve(inst, "astar").cost)


def test_s1_and_s2_differ_only_in_o4_and_o5() -> None:
    """Tests that S2 is S1 with only o4 and o5 moved, as the paper describes."""
    s1, s2 = load_instance(PAPER / "fig1.yaml"), load_instance(PAPER / "s2.yaml")
    assert s1.coords is not None and s2.coords is not None
    moved = {s1.site_ids[i] for i, (a, b) in enumerate(zip(s1.coords, s2.coords, strict=True)) if a != b}
    assert moved == {"o4", "o5"}
    o1, o4, o5, g1 = (s1.site_index[x] for x in ("o1", "o4", "o5", "G1"))
    assert s2.dist[o5][o1] < s1.dist[o5][o1]  # o5 closer to o1
    assert s2.dist[o4][g1] > s1.dist[o4][g1]  # o4 further from the goal
    for inst in (s1, s2):
        assert (inst.pair_capacity, inst.robots[0].solo_capacity, inst.robots[0].tail_length) == (5, 1, 70)


def test_s1_papers_plan_written_by_hand_is_valid_and_optimal() -> None:
    """Tests that the paper's S1 plan, written by hand, passes the validator at exact's optimum cost."""
    inst = load_instance(PAPER / "fig1.yaml")
    plan = [
        [PlanOp(("r1",), ("o1",), "o1", "G1"), PlanOp(("r2",), ("o4",), "o4", "G1")],
        [PlanOp(("r1", "r2"), ("o2", "o3"), "o2", "G1")],
    ]
    checked = validate_plan(inst, plan)
    assert checked.cost == pytest.approx(solve(inst, "exact").cost)


def test_f3_papers_plan_is_valid() -> None:
    """Tests that the paper's F3 plan (Figure 13) is a valid plan of f3.yaml reaching F3 in T = 2."""
    inst = load_instance(PAPER / "f3.yaml")
    assert (inst.n_robots, inst.n_objects, len(inst.goal_sites)) == (4, 10, 3)
    plan = [
        [
            PlanOp(("r1",), ("o2",), "o2", "G1"),
            PlanOp(("r2",), ("o5",), "o5", "G1"),
            PlanOp(("r3", "r4"), ("o3", "o9"), "o3", "G3"),
        ],
        [PlanOp(("r1", "r2"), ("o6",), "o6", "G2"), PlanOp(("r3", "r4"), ("o7",), "o7", "G3")],
    ]
    checked = validate_plan(inst, plan)
    assert len(checked.steps) == 2
    # the optimum astar proves (tests/test_paper_scenarios.py::test_f3_optimum_is_the_papers_plan), and smt (bench/paper.py)
    assert checked.cost == pytest.approx(335.322258, abs=1e-5)


@pytest.mark.slow
def test_f3_optimum_is_the_papers_plan() -> None:
    """Tests that astar proves the paper's F3 plan optimal (same cost and shape): 35 s of CPU. smt's proof of
    it takes minutes (352 s in bench/README's Section 6.3 table), past the suite's 300 s per test on a
    2-core machine: bench/paper.py runs it."""
    inst = load_instance(PAPER / "f3.yaml")
    result = solve(inst, "astar")
    assert result.status is Status.OPTIMAL and result.steps is not None
    validate_steps(inst, result.steps)
    assert _shape(inst, result.steps) == [
        [(1, ("o2",), "G1"), (1, ("o5",), "G1"), (2, ("o3", "o9"), "G3")],
        [(2, ("o6",), "G2"), (2, ("o7",), "G3")],
    ]
    assert result.cost == pytest.approx(335.322258, abs=1e-5)


def test_what_f3s_comment_and_the_bench_readme_say_of_astar() -> None:
    """Tests that f3.yaml's comment and bench/README no longer say astar does not finish F3 in minutes: it proves
    335.322 (measured, cited with its time); only exact does not finish (issue 34, item 13)."""
    comment = " ".join(line.lstrip("# ") for line in (PAPER / "f3.yaml").read_text().splitlines() if line.startswith("#"))
    assert "`astar` proves it too" in comment and "do not finish in minutes" not in comment
    assert "`exact` does not finish in 5 minutes" in comment
    bench = " ".join((DOMAINS.parent / "bench" / "README.md").read_text().split())
    assert "astar proves 335.322 in 82 s" in bench
