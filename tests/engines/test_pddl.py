"""Tests of the external-planner engines ``pddl:*`` (SymK, Fast Downward, ENHSP)."""

from __future__ import annotations

import math

import pytest

from mocct_smt import Instance, SolveResult, Status, load_instance, solve, validate_steps
from mocct_smt.engines import ENGINE_SPECS
from mocct_smt.errors import EngineUnavailableError
from mocct_smt.generate import F1, generate_instance

from ..conftest import DOMAINS
from ..pddl._helpers import paper_cut
from ._claims import assert_claims_no_more_than_proven

MODES = ("both", "single-only", "pair-only")
F2_SMALL = "count(o. pink(o) & at(o, G1)) >= 1 & num(G1) == {k}"


def cross_check_instance(i: int) -> Instance:
    """The ``i``-th seeded small ``combine: sum`` instance: 2-3 objects, 2 robots.

    Modes cycle (3 objects, or 2 in mode both, whose docking pairs ground the
    most actions); odd seeds have an F2-form goal (a count of pink objects and a
    site count), even ones F1; every fourth has hook/dock/split overheads,
    every fifth starts docked (robots at coordinates, on two start sites),
    every sixth has a binding horizon of 1 or 2, every seventh has
    heterogeneous robots (tail lengths, solo capacities).
    """
    mode = MODES[i % 3]
    n = 2 if mode == "both" else 3
    f2 = i % 2 == 1
    data = generate_instance(
        n, 2, seed=100 + i, side=200, mode=mode, combine="sum",
        goal=F2_SMALL.format(k=n - 1) if f2 else F1, tags=["pink", "yellow"] if f2 else None,
    )
    if f2:  # the count needs a pink object
        data["objects"][0]["tags"] = ["pink", "cylinder"]
    if i % 4 == 1:
        data["costs"] = {"hook": 5, "dock": 7, "split": 3}
    if i % 5 == 2 and mode == "both":
        data["pairs"] = [["r1", "r2"]]
    if i % 5 == 2 and mode == "pair-only":
        data["robots"] = [{"id": "r1", "at": [20.0, 30.0]}, {"id": "r2", "at": [20.0, 30.0]}]
    if i % 6 == 3:
        data["horizon"] = 1 + i % 2
    if i % 7 == 4:
        data["robots"][0]["tail_length"] = 60
        data["robots"][1]["solo_capacity"] = 2
    return Instance.from_dict(data, source=f"<cross-check {i}>")


def _reference_engines() -> list[str]:
    return [e for e in ("exact", "astar", "smt") if e in ENGINE_SPECS]


#: The UP status of a planner its limit cut (``pddl.planners.up_status``: killed at the deadline)
CUT = "TIMEOUT"


def _ground_symk(inst: Instance) -> tuple[str, float | None]:
    """SymK on the ground export (``--ground``): its UP status, and its plan mapped back and validated (None when no plan)."""
    import warnings

    from mocct_smt.engines.pddl import run_planner_on_texts
    from mocct_smt.pddl import build_task, pddl_texts, read_pddl_plan

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        task = build_task(inst)
    status, plan, _ = run_planner_on_texts("symk-opt", *pddl_texts(task), time_limit=120)
    if not plan.strip():
        assert status in ("UNSOLVABLE_PROVEN", "UNSOLVABLE_INCOMPLETELY", CUT), status
        return status, None
    assert status == "SOLVED_OPTIMALLY"
    return status, validate_steps(inst, read_pddl_plan(task, plan)).cost


def _cut(got: SolveResult) -> bool:
    """Whether the planner's limit cut it (about 15 s of the 120 s on an idle 2-core machine; a loaded one cut
    some): it is then held to what it claims, wherever the cut fell, not to the optimum."""
    return got.stats.get("stopped") == "time limit"


# about 15 s each (most of it UP reading the files back to validate): the
# first 12 run by default, the rest with --runslow
@pytest.mark.parametrize("i", [i if i < 12 else pytest.param(i, marks=pytest.mark.slow) for i in range(30)])
def test_lifted_symk_equals_ground_symk_equals_astar_under_sum(i: int) -> None:
    """Tests that SymK on the lifted export, SymK on the ground export and astar prove the same optimum on a seeded small sum instance."""
    inst = cross_check_instance(i)
    got = solve(inst, "pddl:symk-opt", time_limit=120)
    ground_status, ground_cost = _ground_symk(inst)
    ref = solve(inst, "astar", time_limit=120)
    if _cut(got):
        assert_claims_no_more_than_proven(inst, got, ref)
    else:
        assert got.status is ref.status, got.stats
        assert (got.cost is None) == (ref.cost is None)
        if ref.cost is not None and got.cost is not None:
            assert math.isclose(got.cost, ref.cost, rel_tol=1e-6)
    if ground_status != CUT:
        assert (ground_cost is None) == (ref.cost is None)
        if ref.cost is not None and ground_cost is not None:
            assert math.isclose(ground_cost, ref.cost, rel_tol=1e-6)
    if got.steps is not None:
        assert math.isclose(validate_steps(inst, got.steps).cost, got.cost or 0.0, rel_tol=1e-9, abs_tol=1e-9)


@pytest.mark.slow
@pytest.mark.parametrize("i", range(30))
def test_symk_reaches_the_exact_optimum_under_sum(i: int) -> None:
    """Tests that pddl:symk-opt proves the same optimum as exact, astar and smt on a seeded small sum instance, with a valid plan."""
    inst = cross_check_instance(i)
    got = solve(inst, "pddl:symk-opt", time_limit=120)
    for ref_name in _reference_engines():
        ref = solve(inst, ref_name)
        if _cut(got):
            assert_claims_no_more_than_proven(inst, got, ref)
            continue
        assert got.status is ref.status, (ref_name, got.stats)
        if ref.cost is None:
            assert got.cost is None
            continue
        assert got.cost is not None and got.steps is not None
        assert math.isclose(got.cost, ref.cost, rel_tol=1e-6), ref_name
    if got.steps is not None:
        assert math.isclose(validate_steps(inst, got.steps).cost, got.cost or 0.0, rel_tol=1e-9, abs_tol=1e-9)
        assert len(got.steps) <= inst.horizon


TINY = sorted(p.stem for p in (DOMAINS / "tiny").glob("*.yaml"))
PAPER = sorted(p.stem for p in (DOMAINS / "paper").glob("*.yaml"))


#: The paper scenarios ENHSP solves in seconds (fig1: 10 s of CPU); on f3 and the physical ones it runs
#: past 240 s on a 2-core machine (bench/pddl_paper.py reports them), and the suite takes them cut to a few
#: objects (tests/pddl/_helpers.py, PAPER_CUTS).
ENHSP_FULL = ("fig1", "s2")


@pytest.mark.parametrize(
    "path",
    [f"tiny/{n}" for n in TINY]
    + [pytest.param(f"paper/{n}" if n in ENHSP_FULL else f"paper-cut/{n}", marks=pytest.mark.slow) for n in PAPER],
)
def test_enhsp_on_the_numeric_variant_solves_the_shipped_scenarios(path: str) -> None:
    """Tests that pddl:enhsp (numeric variant) solves each shipped scenario (f3 and the physical ones cut to a
    few objects) with a plan the validator accepts."""
    kind, name = path.split("/")
    inst = paper_cut(name) if kind == "paper-cut" else load_instance(DOMAINS / f"{path}.yaml")
    got = solve(inst, "pddl:enhsp", time_limit=240)
    assert got.status is Status.FEASIBLE, got.stats
    assert got.steps is not None and got.cost is not None
    assert math.isclose(validate_steps(inst, got.steps).cost, got.cost, rel_tol=1e-9)
    assert got.stats["planner_status"] == "SOLVED_SATISFICING"


def test_enhsp_optimises_combine_max_on_the_numeric_export() -> None:
    """Tests that ENHSP's plan for a max instance is valid and its cost is the step-model max cost (feasible: ENHSP proves nothing)."""
    inst = load_instance(DOMAINS / "tiny" / "two-solos-max.yaml")
    got = solve(inst, "pddl:enhsp", time_limit=120)
    assert got.status is Status.FEASIBLE and got.steps is not None and got.cost is not None
    ref = solve(inst, "astar")
    assert ref.cost is not None and got.cost >= ref.cost - 1e-6
    assert "warning" not in got.stats  # the numeric variant tracks max


def test_max_instances_get_feasible_not_optimal() -> None:
    """Tests that an optimal planner's plan for a combine: max instance is only feasible, and says why."""
    inst = load_instance(DOMAINS / "tiny" / "two-solos-max.yaml")
    got = solve(inst, "pddl:symk-opt", time_limit=120)
    assert got.status is Status.FEASIBLE
    assert got.stats["planner_status"] == "SOLVED_OPTIMALLY"
    assert "sequential PDDL optimises the sum" in got.stats["warning"]
    assert got.steps is not None
    validate_steps(inst, got.steps)


@pytest.mark.parametrize("engine", ["pddl:fast-downward", "pddl:fast-downward-opt"])
def test_fast_downward_engines(engine: str) -> None:
    """Tests that Fast Downward's plans validate, and that its optimal configuration matches exact under sum."""
    inst = load_instance(DOMAINS / "tiny" / "two-solos-sum.yaml")
    got = solve(inst, engine, time_limit=120)
    assert got.steps is not None and got.cost is not None
    validate_steps(inst, got.steps)
    ref = solve(inst, "exact")
    assert ref.cost is not None
    if engine.endswith("-opt"):
        assert got.status is Status.OPTIMAL
        assert math.isclose(got.cost, ref.cost, rel_tol=1e-6)
    else:
        assert got.status is Status.FEASIBLE
        assert got.cost >= ref.cost * (1 - 1e-9)


def test_unsatisfiable_goal_is_infeasible() -> None:
    """Tests that a goal false in every state (decided by tags) is reported infeasible, as exact does."""
    data = generate_instance(2, 2, seed=1, combine="sum", goal="exists o. yellow(o)", tags=["pink"])
    data["tags"] = ["cylinder", "pink", "yellow"]
    inst = Instance.from_dict(data)
    assert solve(inst, "pddl:symk-opt").status is Status.INFEASIBLE
    assert solve(inst, "exact").status is Status.INFEASIBLE


def test_planner_proven_unsolvable_is_infeasible_and_incomplete_no_plan_unknown() -> None:
    """Tests that Fast Downward's proof (mass above every capacity: exit 11) is infeasible, and SymK's exhausted search (exit 12, UNSOLVABLE_INCOMPLETELY) only unknown."""
    data = generate_instance(1, 2, seed=2, combine="sum")
    data["objects"][0]["mass"] = 9
    inst = Instance.from_dict(data)
    got = solve(inst, "pddl:fast-downward-opt", time_limit=60)
    assert got.status is Status.INFEASIBLE
    assert got.stats["planner_status"] == "UNSOLVABLE_PROVEN"
    got = solve(inst, "pddl:symk-opt", time_limit=60)
    assert got.status is Status.UNKNOWN
    assert got.stats["planner_status"] == "UNSOLVABLE_INCOMPLETELY"


def test_registry_names_the_planners() -> None:
    """Tests that the four planner engines are registered and that another planner's name is unknown."""
    for name in ("pddl:symk-opt", "pddl:fast-downward", "pddl:fast-downward-opt", "pddl:enhsp"):
        assert name in ENGINE_SPECS
    with pytest.raises(EngineUnavailableError, match="unknown engine 'pddl:lama'"):
        solve(load_instance(DOMAINS / "tiny" / "one-solo.yaml"), "pddl:lama")


def test_a_planner_killed_at_the_limit_reports_a_null_exit_code() -> None:
    """Tests that SymK stopped by the time limit (n = 6 takes it far longer than 8 s) gives ``unknown`` with
    ``stopped: time limit`` and ``planner_exit`` null in the JSON, as before the typed statistics."""
    import json

    from mocct_smt.plan import result_to_json

    inst = Instance.from_dict(generate_instance(6, 2, 0, combine="sum"))
    got = solve(inst, "pddl:symk-opt", time_limit=8)
    assert got.status is Status.UNKNOWN and got.stats["stopped"] == "time limit"
    stats = json.loads(json.dumps(result_to_json(inst, got)))["stats"]
    assert "planner_exit" in stats and stats["planner_exit"] is None


def test_the_registry_imports_unified_planning_before_the_clock() -> None:
    """Tests that loading a pddl engine from the registry imports unified-planning (a second or more, which api.solve
    keeps out of the time limit), so the export inside the limit does not pay for it (in a fresh interpreter)."""
    import subprocess
    import sys

    code = (
        "import sys; from mocct_smt.engines import get_engine; assert 'unified_planning.model' not in sys.modules; "
        "get_engine('pddl:symk-opt'); print('unified_planning.model' in sys.modules, 'unified_planning.io' in sys.modules)"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.split() == ["True", "True"]
